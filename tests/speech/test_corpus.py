"""The recogniser's domain corpus: what the robot can understand, as sentences (issue 12)."""

from __future__ import annotations

import json

import pytest

from sortbot import data_dir
from sortbot.language.lexicon import Lexicon
from sortbot.language.registry import load_language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.model import SemanticMap
from sortbot.scene.xml_io import read_map
from sortbot.speech.corpus import CorpusBuilder, SceneWords

SCENE = data_dir() / "scenes" / "platform.xml"


@pytest.fixture(scope="module")
def builder() -> CorpusBuilder:
    lexicon = Lexicon.load()
    return CorpusBuilder("en", lexicon, CaseBase.load(load_language("en", lexicon)))


def test_a_description_with_one_for_the_name_is_a_noun_phrase(builder: CorpusBuilder) -> None:
    # "the small red ones" was heard "the small red one ends": the corpus had "ones" after
    # almost nothing, since the scene's noun phrases all said the name
    corpus = set(builder.build(read_map(SCENE)))
    for phrase in ("the small red ones", "the big green one", "the one on the left"):
        assert tuple(phrase.split()) in corpus
    assert ("two", "green", "ones") in corpus
    assert ("two", "ones", "on", "the", "left") not in corpus  # a count needs a description
    assert not any(t[-2:] == ("blue", "one") for t in corpus)  # nothing blue on the table


def test_a_table_fills_a_slot_with_its_phrases_not_their_meanings(builder: CorpusBuilder) -> None:
    # the interrogatives' values (what, how_many, where) were drawn as phrases too, each as
    # often as the phrases that mean it: "what" began a quarter of the questions' fills
    table = json.loads((data_dir() / "lexicon" / "en.json").read_text(encoding="utf-8"))
    said = [k for k in table["interrogatives"] if not k.startswith("_")]
    assert builder.lists["interrogatives"] == tuple(said)
    assert "how_many" not in builder.lists["interrogatives"]
    assert builder.lists["location_phrases"].count("left") <= 1


def test_a_wish_without_a_place_is_a_sentence(builder: CorpusBuilder) -> None:
    # "I want small green apples" (the paper's first request) was heard "what small green
    # apples": the patterns had a wish only with its destination, so after "i want" a noun
    # phrase that ends the sentence was rare
    scene = read_map(SCENE)
    corpus = set(builder.build(scene))
    subjects = set(builder.lists["subject_pronouns"])
    phrases = {tuple(p.split()) for p in builder.noun_phrases(_scene_words(builder, scene))}
    for verb in builder.lists["desire_verbs.words"]:
        assert any(t[0] in subjects and t[1] == verb and t[2:] in phrases for t in corpus), verb


def _scene_words(builder: CorpusBuilder, scene: SemanticMap) -> SceneWords:
    return SceneWords.of(scene, builder.lexicon, builder.cases.destination_names(builder.lexicon))


def test_a_phrase_added_to_one_table_leaves_the_other_patterns_sampled_alike(
    builder: CorpusBuilder,
) -> None:
    """Each pattern draws its fills on its own: one more colour changes the sentences of the
    patterns with a colour slot, not those sampled after them (a lexicon edit elsewhere had
    reshuffled the whole corpus, and with it what the recogniser heard)."""
    templates = ["put the {color} one in the {container}", "grab {num} of them"]
    fill = {"color": ["red", "green"], "container": ["box", "tray"], "num": ["two", "three"]}
    before = builder._sample(templates, fill, samples=8)
    after = builder._sample(templates, {**fill, "color": ["red", "green", "blue"]}, samples=8)
    assert before[8:] == after[8:]
    assert before[:8] != after[:8]
