"""The kinds of failure heldout9 showed (issue 9 §1), each with sentences of our own on a scene
of our own, then the heldout9 episode itself.

Chinese names of an English-valued scene: every kind the English side names through WordNet
needs its Chinese words in the bilingual lexicon (hand tools, a razor, dates), or a Chinese
user naming a screwdriver on the table is told there is none. "Middle" said with a colour
("the middle blue toothbrush", 中间那个红汽车) is the middle of the things of that colour: two
have none and the robot asks, whatever the middle of all of that kind is. A Chinese word for a
kind that is also a size and that kind's word (小汽车 = 小 + 汽车) says the size where the scene
has that kind in two sizes, and is just the name where it has not. English "pliers" (and the
other nouns with no singular) is understood and said as "a pair of pliers", not "a pliers".
After "no" and "what should I change?", a bare place that leaves the only such object as it is
names another container, even one of another kind ("the one on the right": the bucket there).
"The dates except the one on the left", with no destination said, leaves out the left one.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot.eval.episodes import Episode, read_episodes
from sortbot.eval.runner import Resources, make_robot
from sortbot.eval.user import play
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

_HELDOUT9 = Path(__file__).resolve().parents[2] / "data" / "heldout9"

#: A shed shelf (English names): 1 saw, 2 hammer, 3 green pliers, 4 red pliers, 5 drill,
#: 6 razor, 7 date; a grey box (8, left) and a black bucket (9, right).
_SHED = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="saw" color="silver" shape="box" x="0.30" y="0.25" z="0.66" size="0.25"/>
  <object id="2" name="hammer" color="brown" shape="box" x="0.30" y="0.05" z="0.66" size="0.22"/>
  <object id="3" name="pliers" color="green" shape="box" x="0.30" y="-0.15" z="0.65" size="0.15"/>
  <object id="4" name="pliers" color="red" shape="box" x="0.50" y="0.20" z="0.65" size="0.15"/>
  <object id="5" name="drill" color="yellow" shape="box" x="0.50" y="0.00" z="0.68" size="0.20"/>
  <object id="6" name="razor" color="white" shape="box" x="0.50" y="-0.20" z="0.64" size="0.10"/>
  <object id="7" name="date" color="brown" shape="sphere" x="0.65" y="0.00" z="0.64" size="0.04"/>
  <object id="8" name="box" color="grey" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="9" name="bucket" color="black" shape="cylinder" x="0.40" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX, BUCKET = 8, 9


@pytest.fixture(scope="module")
def shed() -> SemanticMap:
    return parse_map(_SHED)


@pytest.fixture(scope="module")
def resources() -> Resources:
    return Resources()


def _episode(lang: str, ident: str) -> Episode:
    episodes, bad = read_episodes(_HELDOUT9 / f"{lang}.jsonl")
    assert not bad
    return next(e for e in episodes if e.id == ident)


# -- zh: Chinese names of the kinds of an English-valued scene ---------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把锤子放进盒子里", {2}, BOX),
        ("把那把锯子放到桶里", {1}, BUCKET),
        ("把红色的钳子放到盒子里", {4}, BOX),
        ("把剃须刀放到桶里", {6}, BUCKET),
        ("把那个枣放进盒子里", {7}, BOX),
        ("把电钻放到右边的桶里", {5}, BUCKET),
    ],
)
def test_chinese_names_a_tool_on_an_english_valued_table(
    session_zh: SessionFactory, shed: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=shed), moved, to)


def test_the_robot_says_tools_in_chinese(session_zh: SessionFactory, shed: SemanticMap) -> None:
    """Asked how many, or told of a thing missing, the robot names the kinds in Chinese."""
    (count,) = talk(session_zh, "桌上有几把钳子？", scene=shed)
    assert count.act == "inform" and count.answer == {"count": 2}, count.text
    (missing,) = talk(session_zh, "把扳手放进盒子里", scene=shed)
    assert missing.act == "mismatch", missing.text
    assert "hammer" not in missing.text and "锤子" in missing.text, missing.text


def test_tools_as_a_category(session_zh: SessionFactory, shed: SemanticMap) -> None:
    confirmed(talk(session_zh, "把工具都放到盒子里", scene=shed), {1, 2, 3, 4, 5}, BOX)


#: Balls left to right: 1 red, 2 blue, 3 red, 4 red (the red ones' middle is 3, the four have
#: none); cubes left to right: 5 green, 6 green, 7 yellow (all three: 6; the green ones: none).
_TOYS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="ball" color="red" shape="sphere" x="0.30" y="0.30" z="0.66" size="0.07"/>
  <object id="2" name="ball" color="blue" shape="sphere" x="0.30" y="0.15" z="0.66" size="0.07"/>
  <object id="3" name="ball" color="red" shape="sphere" x="0.30" y="0.00" z="0.66" size="0.07"/>
  <object id="4" name="ball" color="red" shape="sphere" x="0.30" y="-0.15" z="0.66" size="0.07"/>
  <object id="5" name="cube" color="green" shape="box" x="0.55" y="0.20" z="0.66" size="0.06"/>
  <object id="6" name="cube" color="green" shape="box" x="0.55" y="0.00" z="0.66" size="0.06"/>
  <object id="7" name="cube" color="yellow" shape="box" x="0.55" y="-0.20" z="0.66" size="0.06"/>
  <object id="8" name="box" color="grey" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    ("lang", "say"),
    [
        ("en", "put the middle red ball in the box"),
        ("en", "the middle red ball goes in the box"),
        ("zh", "把中间那个红球放到盒子里"),
        ("zh", "中间的红色的球放进盒子"),
    ],
)
def test_middle_with_a_colour_is_the_middle_of_that_colour(
    session_en: SessionFactory, session_zh: SessionFactory, lang: str, say: str
) -> None:
    make = session_en if lang == "en" else session_zh
    confirmed(talk(make, say, scene=parse_map(_TOYS)), {3}, 8)


@pytest.mark.parametrize(
    ("lang", "say"),
    [
        ("en", "put the middle green cube in the box"),
        ("zh", "把中间那个绿色的方块放到盒子里"),
    ],
)
def test_an_even_group_of_that_colour_has_no_middle(
    session_en: SessionFactory, session_zh: SessionFactory, lang: str, say: str
) -> None:
    make = session_en if lang == "en" else session_zh
    (reply,) = talk(make, say, scene=parse_map(_TOYS), learn=False)
    assert reply.intention is None and reply.act in ("mismatch", "ask"), reply.text


#: A big red car (1), a small red car (2), one train (3, the only one), a grey box (4).
_CARS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="car" color="red" shape="box" x="0.35" y="0.20" z="0.70" size="0.15"/>
  <object id="2" name="car" color="red" shape="box" x="0.35" y="0.00" z="0.67" size="0.09"/>
  <object id="3" name="train" color="blue" shape="box" x="0.35" y="-0.20" z="0.67" size="0.09"/>
  <object id="4" name="box" color="grey" shape="box" x="0.50" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把小汽车放到盒子里", {2}),
        ("把那个红色的小汽车放到盒子里", {2}),
        ("小车放盒子里，就一个", {2}),
        ("把小火车放到盒子里", {3}),
    ],
)
def test_a_size_inside_a_word_for_the_kind(
    session_zh: SessionFactory, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=parse_map(_CARS)), moved, 4)


# -- en: a noun with no singular ---------------------------------------------------------------
def test_pliers_are_understood_and_counted_in_pairs(
    session_en: SessionFactory, shed: SemanticMap
) -> None:
    confirmed(talk(session_en, "put the red pliers in the bucket", scene=shed), {4}, BUCKET)
    (count,) = talk(session_en, "how many pliers are there?", scene=shed)
    assert count.act == "inform" and count.answer == {"count": 2}, count.text
    assert "two pairs of pliers" in count.text, count.text
    # a definite plural is every one that fits, said in pairs
    (both,) = talk(session_en, "move the pliers to the box", scene=shed)
    assert both.act == "confirm" and "two pairs of pliers" in both.text, both.text
    confirmed([both], {3, 4}, BOX)


# -- a change after "no": the container said by its place -------------------------------------
@pytest.mark.parametrize(
    ("lang", "lines", "moved", "to"),
    [
        ("en", ("put the hammer in the box", "no", "the one on the right"), {2}, BUCKET),
        ("zh", ("把锤子放进盒子里", "不对", "右边那个"), {2}, BUCKET),
        ("zh", ("把那个枣放到桶里", "不是", "左边的那个"), {7}, BOX),
        # the object reading still wins where it changes the object
        ("en", ("put the green pliers in the box", "no", "the red one"), {4}, BOX),
    ],
)
def test_a_place_after_no_names_the_other_container(
    session_en: SessionFactory,
    session_zh: SessionFactory,
    shed: SemanticMap,
    lang: str,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    make = session_en if lang == "en" else session_zh
    replies = talk(make, *lines, scene=shed, learn=False)
    assert replies[-2].act == "ask", replies[-2].text
    confirmed(replies, moved, to)


# -- an exclusion by place, no destination said --------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("the red balls except the one on the left", "the box"), {3, 4}),
        (("the green cubes except the one on the right", "into the box"), {5}),
        (("all the red balls but the one on the right", "the box"), {1, 3}),
    ],
)
def test_except_the_one_at_a_place(
    session_en: SessionFactory, lines: tuple[str, ...], moved: set[int]
) -> None:
    confirmed(talk(session_en, *lines, scene=parse_map(_TOYS), learn=False), moved, 8)


# -- the heldout9 episodes -------------------------------------------------------------------
@pytest.mark.parametrize(
    ("lang", "ident"),
    [
        ("en", "h9-en-2-009"),
        ("zh", "h9-zh-2-008"),
        ("zh", "h9-zh-2-021"),
        ("en", "h9-en-2-018"),
        ("en", "h9-en-2-038"),
        ("en", "h9-en-4-022"),
        ("zh", "h9-zh-1-012"),
        ("zh", "h9-zh-1-026"),
        ("zh", "h9-zh-1-015"),
        ("zh", "h9-zh-3-005"),
        ("zh", "h9-zh-1-033"),
        ("zh", "h9-zh-1-034"),
        ("zh", "h9-zh-1-035"),
        ("zh", "h9-zh-2-031"),
        ("zh", "h9-zh-2-032"),
        ("zh", "h9-zh-3-035"),
        ("zh", "h9-zh-4-024"),
        ("zh", "h9-zh-4-031"),
        ("zh", "h9-zh-4-033"),
    ],
)
def test_heldout9_episode(resources: Resources, lang: str, ident: str) -> None:
    episode = _episode(lang, ident)
    result = play(episode, make_robot("proposed", episode, resources))
    assert result.correct, result.reason
