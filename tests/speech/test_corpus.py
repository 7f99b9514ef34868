"""The recogniser's domain corpus: what the robot can understand, as sentences (issue 12)."""

from __future__ import annotations

import json
import math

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
    corpus = builder.build(read_map(SCENE))
    for phrase in ("the small red ones", "the big green one", "the one on the left"):
        assert tuple(phrase.split()) in corpus
    assert ("two", "green", "ones") in corpus
    assert ("two", "ones", "on", "the", "left") not in corpus  # a count needs a description
    assert ("the", "blue", "one") not in corpus  # nothing blue on the table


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
    corpus = builder.build(scene)
    assert "i" in builder.lists["subject_pronouns"]
    phrases = sorted(tuple(p.split()) for p in builder.noun_phrases(_scene_words(builder, scene)))
    for verb in builder.lists["desire_verbs.words"]:
        for np in (phrases[0], phrases[-1], ("small", "green", "apples")):
            assert ("i", verb, *np) in corpus, (verb, np)


def _scene_words(builder: CorpusBuilder, scene: SemanticMap) -> SceneWords:
    return SceneWords.of(scene, builder.lexicon, builder.cases.destination_names(builder.lexicon))


def test_a_phrase_added_to_one_table_leaves_the_other_patterns_alike(
    builder: CorpusBuilder,
) -> None:
    """One more colour changes the patterns with a colour slot, not the others (a lexicon
    edit elsewhere had reshuffled the whole corpus, and with it what the recogniser heard)."""
    templates = ["put the {color} one in the {container}", "grab {num} of them"]
    fill = {"color": ["red", "green"], "container": ["box", "tray"], "num": ["two", "three"]}
    before = builder._patterns(templates, fill, samples=8)
    after = builder._patterns(templates, {**fill, "color": ["red", "green", "blue"]}, samples=8)
    assert before[1] == after[1]
    assert before[0] != after[0]


def test_every_pair_of_a_patterns_slots_is_in_the_counts(builder: CorpusBuilder) -> None:
    """A class-based corpus: after "could you" (one of the leads) every sort verb is as
    likely as every other, whichever the patterns' random fills drew (150 fills of 45 leads
    x 54 verbs had left p(verb | could you) between 10^-5.3 and 10^-1.3, and "could you move
    all ..." heard "could you all ...")."""
    from sortbot.speech.ngram import estimate

    corpus = builder.build(read_map(SCENE))
    model = estimate(corpus.counts())
    verbs = [v for v in builder.lists["sort_verbs"] if " " not in v]
    assert "could you" in builder.lists["qualifiers.lead"] and len(verbs) > 20
    p = [model.p(v, ["could", "you"]) for v in verbs]
    assert min(p) > max(p) / 10  # (a verb may also be in a case sentence after "could you")
    said = "could you move the small red apples into the left basket"
    assert tuple(said.split()) in corpus


def test_a_pattern_mass_is_its_number_of_distinct_sentences(builder: CorpusBuilder) -> None:
    # the patterns weigh what their deduplicated random fills did: a slot of two phrases
    # is two sentences, not 150, and a pattern of millions is as many as it was filled
    few, many = builder._patterns(
        ["{affirm}", "{sort_verbs} {np} {directional_prepositions} {dest}"],
        builder._fill(_scene_words(builder, read_map(SCENE))),
    )
    affirm = len(set(builder.lists["affirm"]))
    assert 0.9 * affirm < few.mass <= affirm
    assert many.mass == pytest.approx(builder.samples, rel=0.01)


def test_a_count_above_two_is_in_the_noun_phrases(builder: CorpusBuilder) -> None:
    """The noun phrases' counts were none, one, two and all, so "put the four lemons into
    the left box" read p(four | put the) = 10^-6.3 and was heard "put the floor lemons ...":
    the numbers above them are one count choice more, shared among them."""
    from sortbot.speech.ngram import estimate

    corpus = builder.build(read_map(SCENE))
    for said in ("put the four small green apples into the left basket", "take three apples"):
        assert tuple(said.split()) in corpus
    model = estimate(corpus.counts())
    two, four = (model.p(n, ["put", "the"]) for n in ("two", "four"))
    assert two / 100 < four < two  # one choice, shared among the numbers above two


def test_a_request_lead_asks_for_its_verb(builder: CorpusBuilder) -> None:
    """ "could you", "i want you to" lead a request's verb, never a noun phrase: after an
    affirmation the answer patterns put the leads before a noun phrase ("yes could you the
    small red apples"), and "could you move all the oranges ..." was heard "could you all
    the oranges ..."; a conjunction leads it there ("okay so the small red apples")."""
    corpus = builder.build(read_map(SCENE))
    assert ("yes", "could", "you", "the", "small", "red", "apples") not in corpus
    assert ("okay", "so", "the", "small", "red", "apples") in corpus
    answers = builder.answers_to(read_map(SCENE), ["Obj_color"])
    assert ("yes", "could", "you", "red") not in answers
    assert ("yes", "then", "red") in answers


def test_a_question_word_takes_a_noun_phrase_without_its_article(builder: CorpusBuilder) -> None:
    """A question word is its noun phrase's determiner ("how many red apples", "which green
    ones"): the question patterns took every noun phrase, "what the red apple" among them, so
    a request's start was as likely a question's ("put the big yellow apple into ..." heard
    "what the big yellow apple into ...", Piper, 3 of 48 development utterances)."""
    from sortbot.speech.ngram import estimate

    corpus = builder.build(read_map(SCENE))
    assert ("how", "many", "red", "apples", "are", "in", "the", "basket") in corpus
    assert ("what", "the", "red", "apple") not in corpus
    model = estimate(corpus.counts())

    def logp(said: str) -> float:
        words = ["<s>", *said.split(), "</s>"]
        return sum(
            math.log10(model.p(w, words[max(0, i - 2) : i])) for i, w in enumerate(words) if i
        )

    assert logp("what the red apple") < logp("put the red apple") - 0.3


def test_a_destination_is_one_container_told_by_any_word_of_its_place(
    builder: CorpusBuilder,
) -> None:
    """A request has one destination: "the baskets on the left" was half the destinations'
    phrases, and "the basket on the left then" was heard "the baskets ..."; a place's other
    words modify the container too ("in the far box" was heard "in the four box": only the
    place's first word, "back", was a modifier)."""
    from sortbot.speech.ngram import estimate

    words = SceneWords.of(read_map(SCENE), builder.lexicon, ["basket"])
    dests = builder.weighted_noun_phrases(words)
    assert "the basket on the left" in dests and "the far basket" in dests
    assert not any("baskets" in p for p in dests)
    model = estimate(builder.build(read_map(SCENE)).counts())

    def logp(said: str) -> float:
        words = ["<s>", *said.split(), "</s>"]
        return sum(
            math.log10(model.p(w, words[max(0, i - 2) : i])) for i, w in enumerate(words) if i
        )

    assert logp("into the far basket") > logp("into the four basket") + 1
    assert logp("the basket on the left") > logp("the baskets on the left") + 1
