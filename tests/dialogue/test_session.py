"""The dialogue session: every map-matching outcome, corrections, learning, bad input."""

from __future__ import annotations

import json
from pathlib import Path
from typing import get_args

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sortbot.dialogue.reply import Act, Reply
from sortbot.dialogue.session import Session
from sortbot.language.base import Language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene import SceneObject, SemanticMap
from tests.dialogue.conftest import SessionFactory


def test_no_such_object_names_the_wrong_attribute(session_en: SessionFactory) -> None:
    s = session_en()
    r = s.step("put the yellow apple into the left basket")
    assert r.act == "mismatch" and r.slots[0] == "Obj_color"
    assert "There is no yellow apple" in r.text
    r = s.step("the green one")
    assert r.act == "mismatch" and "Obj_location" in r.slots  # two green apples: which?
    r = s.step("the one on the left")
    assert r.act == "confirm" and r.intention is not None
    assert r.intention.objects == (5,) and r.intention.to == 6


def test_unknown_fruit_is_reported_not_guessed(session_en: SessionFactory) -> None:
    r = session_en().step("grab the kiwi and put it in the right basket")
    assert r.act == "mismatch" and r.slots == ("Obj_name",)
    assert "kiwi" in r.text


def test_more_than_asked_then_any(session_en: SessionFactory) -> None:
    s = session_en()
    r = s.step("put the small red apple into the right basket")
    assert r.act == "mismatch" and r.slots[-1] == "Obj_location"
    assert "which one" in r.text
    r = s.step("any of them")
    assert r.act == "confirm" and r.intention is not None
    assert len(r.intention.objects) == 1 and r.intention.objects[0] in (2, 3)


def test_all_of_a_kind(session_en: SessionFactory) -> None:
    r = session_en().step("put all the red apples in the left basket")
    assert r.act == "confirm" and r.intention is not None
    assert sorted(r.intention.objects) == [1, 2, 3] and r.intention.to == 6


def test_destination_that_is_not_there(session_en: SessionFactory) -> None:
    s = session_en()
    r = s.step("put the big red apple into the middle basket")
    assert r.act == "mismatch" and r.slots == ("Des_location",)
    r = s.step("the right one")
    assert r.act == "confirm" and r.intention is not None and r.intention.to == 7


def test_contradictions_replace_and_are_reported(session_en: SessionFactory) -> None:
    s = session_en()
    r = s.step("put two small green apples into the right basket")
    assert r.act == "confirm"
    r = s.step("no, the left basket")
    assert r.act == "confirm" and r.intention is not None and r.intention.to == 6
    assert "left instead of right" in r.text
    s2 = session_en()
    s2.step("put the small green apples into the left basket")  # asks how many
    r = s2.step("two")
    assert r.act == "confirm"
    r = s2.step("I said one")
    assert "one instead of two" in r.text


def test_no_at_confirmation_asks_what_to_change(session_en: SessionFactory) -> None:
    s = session_en()
    s.step("put the big red apple into the left basket")
    r = s.step("no")
    assert r.act == "ask" and r.slots
    r = s.step("the right basket")
    assert r.act == "confirm" and r.intention is not None and r.intention.to == 7


def test_questions_in_the_middle_keep_the_pending_desire(session_en: SessionFactory) -> None:
    s = session_en()
    assert s.step("I want the small red apples").act == "ask"
    r = s.step("how many small red apples are there?")
    assert r.act == "inform" and r.answer == {"count": 2}
    r = s.step("both")
    assert r.act == "ask" and r.slots[0].startswith("Des_")
    r = s.step("into the left basket")
    assert r.act == "confirm" and r.intention is not None
    assert sorted(r.intention.objects) == [2, 3]


def test_two_sessions_do_not_interfere(session_en: SessionFactory) -> None:
    a, b = session_en(), session_en()
    assert a.step("I want small green apples").act == "ask"
    r = b.step("yes")
    assert r.act == "ask"  # nothing to confirm in b
    assert b.step("what is that on the platform?").act == "inform"
    assert a.step("two").act == "ask"  # a still remembers its apples


def test_case_learning_is_atomic_and_used_next_turn(english: Language, tmp_path: Path) -> None:
    learned = tmp_path / "learned-en.json"
    scene = SemanticMap(
        (
            SceneObject(1, "lemon", "yellow", "ellipsoid", 0.4, 0.1, 0.66, 0.07),
            SceneObject(2, "lemon", "yellow", "ellipsoid", 0.45, -0.1, 0.66, 0.07),
            SceneObject(3, "box", "brown", "box", 0.4, 0.4, 0.65, 0.3),
            SceneObject(4, "box", "brown", "box", 0.4, -0.4, 0.65, 0.3),
        )
    )
    cases = CaseBase.load(english, learned_path=learned)
    s = Session(scene, english, cases)
    utterance = "chuck every lemon over into the box on the right side"
    r = s.step(utterance)
    assert r.act == "confirm", r
    before = len(cases.index)
    assert s.step("yes").act == "execute"
    assert len(cases.index) == before + 1
    doc = json.loads(learned.read_text(encoding="utf-8"))
    assert doc["cases"][0]["problem"] == utterance
    assert not list(tmp_path.glob(".*tmp"))  # no temporary file left behind
    # From the next turn on, the same words retrieve the learned case.
    s.step(utterance)
    best = cases.index.best(english.analyse(utterance), {}, ("sort",))
    assert best is not None and best.case.learned
    # A fresh session reads it back.
    again = CaseBase.load(english, learned_path=learned)
    assert any(c.learned for c in again.index.cases)


def _lemon_scene() -> SemanticMap:
    return SemanticMap(
        (
            SceneObject(1, "lemon", "yellow", "ellipsoid", 0.4, 0.1, 0.66, 0.07),
            SceneObject(2, "lemon", "yellow", "ellipsoid", 0.45, -0.1, 0.66, 0.07),
            SceneObject(3, "box", "brown", "box", 0.4, 0.4, 0.65, 0.3),
            SceneObject(4, "box", "brown", "box", 0.4, -0.4, 0.65, 0.3),
        )
    )


def test_learning_after_execution_waits_for_the_worlds_verdict(
    english: Language, tmp_path: Path
) -> None:
    learned = tmp_path / "learned-en.json"
    cases = CaseBase.load(english, learned_path=learned)
    s = Session(_lemon_scene(), english, cases, retain_after_execution=True)
    before = len(cases.index)
    utterance = "chuck every lemon over into the box on the right side"
    assert s.step(utterance).act == "confirm"
    assert s.step("yes").act == "execute"
    assert len(cases.index) == before and not learned.exists()  # not before the outcome
    assert s.report_outcome(False) is None  # a failed execution stores nothing
    assert len(cases.index) == before and not learned.exists()
    assert s.report_outcome(True) is None  # nothing is waiting any more
    # The same request again, and this time the world says it worked.
    assert s.step(utterance).act == "confirm"
    assert s.step("yes").act == "execute"
    case = s.report_outcome(True)
    assert case is not None and case.learned and case.problem == utterance
    assert case.final_state == {"objects": [1, 2], "to": 4}
    assert len(cases.index) == before + 1
    again = CaseBase.load(english, learned_path=learned)  # the file is valid
    assert [c.problem for c in again.index.cases if c.learned] == [utterance]


def test_empty_and_hostile_lines(session_en: SessionFactory) -> None:
    s = session_en()
    for text in [
        "",
        "   ",
        "\x00\x1b[31m",
        "🍎🍎🍎",
        "<semantic_map/>",
        "'; DROP TABLE cases;--",
        "a" * 50_000,
        "put put put put",
        "into into the the",
        "何か",
    ]:
        r = s.step(text)
        assert r.act in {"ask", "mismatch", "inform", "confirm", "greet"}
        assert r.text


@settings(
    max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(st.lists(st.text(max_size=60), min_size=1, max_size=5))
def test_random_conversations_never_crash(session_en: SessionFactory, lines: list[str]) -> None:
    s = session_en()
    for line in lines:
        reply = s.step(line)
        json.dumps(reply.to_json())
        _assert_sound(reply, s.scene)


def _assert_sound(reply: Reply, scene: SemanticMap) -> None:
    """What every reply keeps to: a known act, words, and an intention only about the scene."""
    assert reply.act in get_args(Act) and reply.text.strip()
    if reply.intention is not None:
        ids = {o.id for o in scene}
        assert reply.act in ("confirm", "execute")
        assert reply.intention.objects and set(reply.intention.objects) <= ids
        assert reply.intention.to in ids and reply.intention.to not in reply.intention.objects


# Pieces of real requests, so that random conversations also reach confirmations and intentions.
_PIECES = {
    "en": ["put", "grab", "the", "two", "all", "a", "big", "small", "red", "green", "apples",
           "apple", "basket", "left", "right", "into", "not", "except", "and", "yes", "no",
           "the other one", "how many", "what is on the table", "undo that", "instead"],
    "zh": ["把", "两个", "所有", "大", "小", "红", "青", "苹果", "篮子", "左边", "右边", "放到",
           "里", "不", "除了", "和", "是的", "不是", "平台上有什么", "几个"],
}  # fmt: skip


@settings(
    max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(st.data())
def test_random_requests_keep_to_the_scene(
    session_en: SessionFactory, session_zh: SessionFactory, data: st.DataObject
) -> None:
    lang = data.draw(st.sampled_from(sorted(_PIECES)))
    s = (session_en if lang == "en" else session_zh)()
    sep = " " if lang == "en" else ""
    words = st.lists(st.sampled_from(_PIECES[lang]), min_size=1, max_size=9).map(sep.join)
    for line in data.draw(st.lists(words, min_size=1, max_size=6)):
        _assert_sound(s.step(line), s.scene)


def _orchard() -> SemanticMap:
    return SemanticMap(
        (
            SceneObject(1, "peach", "pink", "sphere", 0.40, 0.05, 0.665, 0.08),
            SceneObject(2, "plum", "purple", "sphere", 0.45, -0.05, 0.655, 0.05),
            SceneObject(3, "can", "silver", "cylinder", 0.50, 0.00, 0.685, 0.12),
            SceneObject(4, "mango", "yellow", "ellipsoid", 0.40, 0.40, 0.70, 0.1),
            SceneObject(5, "bowl", "white", "bowl", 0.40, 0.40, 0.66, 0.25),
            SceneObject(6, "tray", "brown", "box", 0.40, -0.40, 0.64, 0.3),
        )
    )


def test_question_about_an_unnamed_container_asks_which(session_en: SessionFactory) -> None:
    s = session_en(_orchard())
    r = s.step("what's in it?")
    assert r.act == "ask" and "location" in r.slots
    assert "the bowl" in r.text and "the tray" in r.text
    r = s.step("the bowl")
    assert r.act == "inform" and r.answer == {"objects": [4]}


def test_a_container_word_of_another_kind_is_not_mapped(session_en: SessionFactory) -> None:
    s = session_en(_orchard())
    r = s.step("what's in the bucket?")
    assert r.act == "mismatch" and "bucket" in r.text
    r = session_en().step("put the big red apple in the bin")  # one kind of container: fine
    assert r.act == "ask" and r.slots == ("Des_location",)


def test_colours_the_map_uses(session_en: SessionFactory, session_zh: SessionFactory) -> None:
    r = session_en(_orchard()).step("where is the silver can?")
    assert r.act == "inform" and r.answer == {"objects": [3]}
    r = session_zh(_orchard()).step("银色的罐子在哪里？")
    assert r.act == "inform" and r.answer == {"objects": [3]}


def test_fewer_then_a_restricted_answer(
    session_en: SessionFactory, session_zh: SessionFactory
) -> None:
    s = session_en()
    assert s.step("move two big red apples to the right basket").act == "mismatch"
    r = s.step("just the big one then")
    assert r.act == "confirm" and r.intention is not None and r.intention.objects == (1,)
    z = session_zh()
    assert z.step("我要四个小红苹果").act == "mismatch"
    r = z.step("那就全部")
    assert r.act == "ask" and r.slots[0].startswith("Des_")


def test_one_fitting_object_needs_no_quantity(session_en: SessionFactory) -> None:
    r = session_en().step("put the big red apple away in the left basket")
    assert r.act == "confirm" and r.intention is not None and r.intention.objects == (1,)


def test_how_many_of_what(session_en: SessionFactory) -> None:
    s = session_en()
    r = s.step("how many are there?")
    assert r.act == "ask" and r.slots == ("Obj_name",)
    r = s.step("apples")
    assert r.act == "inform" and r.answer == {"count": 5}


def test_insisting_on_one_attribute_drops_the_other(session_en: SessionFactory) -> None:
    s = session_en()
    r = s.step("I want the big green apple")
    assert r.act == "mismatch" and set(r.slots) == {"Obj_color", "Obj_size"}
    r = s.step("the green one")
    assert r.act == "mismatch" and "Obj_location" in r.slots  # two small green apples now fit


def test_destination_with_the_wrong_colour(session_en: SessionFactory) -> None:
    scene = SemanticMap(
        (
            SceneObject(1, "cup", "white", "cylinder", 0.45, 0.0, 0.67, 0.09),
            SceneObject(2, "tray", "black", "box", 0.35, 0.5, 0.64, 0.3),
            SceneObject(3, "crate", "brown", "box", 0.35, -0.5, 0.68, 0.3),
        )
    )
    s = session_en(scene)
    r = s.step("put the cup on the white tray")
    assert (
        r.act == "mismatch" and r.text == "There is no white tray here, but there is a black tray."
    )
    r = s.step("the tray on the left then")
    assert r.act == "confirm" and r.intention is not None and r.intention.to == 2
    r = session_en(scene).step("put the cup in the crate")
    assert r.act == "confirm" and "the crate" in r.text  # the map's own word, not "box"
    r = session_en(scene).step("put the cup in the container on the right")
    assert r.act == "confirm" and r.intention is not None and r.intention.to == 3
