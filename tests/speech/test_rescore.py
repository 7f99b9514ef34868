"""Choosing among the recogniser's hypotheses with what the dialogue reads in them."""

from __future__ import annotations

from dataclasses import replace

from sortbot import data_dir
from sortbot.language.lexicon import Lexicon
from sortbot.language.registry import load_language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.xml_io import read_map
from sortbot.speech.recognizer import Recognition
from sortbot.speech.rescore import SceneReader

SCENE = data_dir() / "scenes" / "platform.xml"


def _reader() -> SceneReader:
    lexicon = Lexicon.load()
    cases = CaseBase.load(load_language("en", lexicon))
    return SceneReader(cases.language, lexicon, cases.destination_names(lexicon), read_map(SCENE))


def _rec(text: str, *alternatives: str) -> Recognition:
    return Recognition(text, tuple(text.split()), 0.9, alternatives, (), 1.0, 0.1)


def test_a_hypothesis_the_scene_contradicts_loses_to_one_that_fits() -> None:
    reader = _reader()
    colours = {t.color for t in reader.belief.things if not t.container}
    absent = next(c for c in ("purple", "blue", "pink", "black") if c not in colours)
    present = sorted(colours)[0]
    said = f"put the {absent} apple into the left basket"
    other = f"put the {present} apple into the left basket"
    chosen = reader.choose(_rec(said, other))
    assert chosen.text == other and chosen.alternatives == (said,)
    assert chosen.words == tuple(other.split())
    # a question may ask about what is not there: it keeps the decoder's first hypothesis
    asked = reader.choose(_rec(f"how many {absent} apples are there", "how many apples are there"))
    assert asked.text == f"how many {absent} apples are there"


def test_an_answer_that_answers_the_question_beats_one_that_does_not() -> None:
    reader = _reader()
    rec = _rec("what", "left")
    assert reader.choose(rec, ("Des_location",)).text == "left"
    assert reader.choose(rec).text == "what"  # nothing asked: the decoder's order stands


def test_equally_good_hypotheses_keep_the_decoders_order() -> None:
    reader = _reader()
    rec = _rec("put the apples into the left basket", "put the apples in the left basket")
    assert reader.choose(rec) == rec
    assert reader.choose(replace(rec, alternatives=())) == replace(rec, alternatives=())
