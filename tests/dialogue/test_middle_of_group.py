"""'Middle' within the group the user named (issue 9 §1), English and Chinese: a group said
with the place ("the middle one of the red cups", 红杯子里中间那个) keeps its colour, so two red
cups have no middle and the robot asks; a word that narrows the group ("the small one, the
middle one of the red ones") is dropped when the narrowed group has none. Scenes and
sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# five cups in a row, left to right: 1 red, 2 pink, 3 red, 4 white, 5 blue; a basket left,
# a box right. The red cups (1, 3) have no middle; the middle of all five is the red cup 3.
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.35" y="0.30" z="0.66" size="0.07"/>
  <object id="2" name="cup" color="pink" shape="cylinder" x="0.35" y="0.15" z="0.66" size="0.07"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.35" y="0.00" z="0.66" size="0.07"/>
  <object id="4" name="cup" color="white" shape="cylinder" x="0.35" y="-0.15" z="0.66" size="0.07"/>
  <object id="5" name="cup" color="blue" shape="cylinder" x="0.35" y="-0.30" z="0.66" size="0.07"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="7" name="box" color="white" shape="box" x="0.45" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""

BASKET, BOX = 6, 7


@pytest.fixture(scope="module")
def cups() -> SemanticMap:
    return parse_map(_CUPS)


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.intention is not None, last.text
    return sorted(last.intention.objects), last.intention.to


@pytest.mark.parametrize(
    "say",
    [
        "put the middle one of the red cups in the box",
        "put the one in the middle of the red cups into the box",
        "move the middle one among the red cups to the box",
    ],
)
def test_a_named_group_keeps_its_colour_en(
    session_en: SessionFactory, cups: SemanticMap, say: str
) -> None:
    (r,) = talk(session_en, say, scene=cups, learn=False)
    assert r.intention is None and r.act in ("mismatch", "ask"), r.text


@pytest.mark.parametrize(
    "say", ["把红杯子里中间那个放到盒子里", "把红杯子当中中间的那个放到盒子里"]
)
def test_a_named_group_keeps_its_colour_zh(
    session_zh: SessionFactory, cups: SemanticMap, say: str
) -> None:
    (r,) = talk(session_zh, say, scene=cups, learn=False)
    assert r.intention is None and r.act in ("mismatch", "ask"), r.text


def test_a_colour_said_with_the_place_is_of_the_one_in_the_middle(
    session_en: SessionFactory, cups: SemanticMap
) -> None:
    # no group named: "the red cup in the middle" is the cup in the middle, which is red
    assert _moved(talk(session_en, "put the red cup in the middle in the box", scene=cups)) == (
        [3],
        BOX,
    )


def test_the_place_said_anew_is_judged_with_its_own_words(
    session_en: SessionFactory, cups: SemanticMap
) -> None:
    # the robot offers "the red cup in the middle" as a choice: taking it by those words works
    first, second = talk(
        session_en,
        "put the middle one of the red cups in the box",
        "the red cup in the middle",
        scene=cups,
        learn=False,
    )
    assert first.intention is None, first.text
    assert _moved([second]) == ([3], BOX)


@pytest.mark.parametrize(
    ("lang", "lines"),
    [
        (
            "en",
            ("put the red apple in the basket", "the small one, the middle one of the red ones"),
        ),
        ("en", ("put the small one in the middle of the red apples into the basket",)),
        ("zh", ("把红苹果放到篮子里", "小的那个，红苹果里中间的那个")),
        ("zh", ("把红苹果里中间的小苹果放到篮子里",)),
    ],
)
def test_a_word_narrowing_the_group_named_is_dropped(
    session_en: SessionFactory,
    session_zh: SessionFactory,
    line: SemanticMap,
    lang: str,
    lines: tuple[str, ...],
) -> None:
    make = session_en if lang == "en" else session_zh
    assert _moved(talk(make, *lines, scene=line, learn=False)) == ([3], BASKET)


def test_the_middle_one_said_without_a_measure_word_is_one_zh(
    session_zh: SessionFactory, cups: SemanticMap
) -> None:
    """中间的杯子 (no 那个): the middle one is one cup, not a question of how many."""
    r = talk(session_zh, "把中间的杯子放到盒子里", scene=cups, learn=False)[0]
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [3]
    (r,) = talk(session_zh, "红杯子里中间的", scene=cups, learn=False)
    assert r.act == "mismatch", r.text  # two red cups have no middle: the robot asks which
