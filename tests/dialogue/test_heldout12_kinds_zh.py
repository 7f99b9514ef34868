"""Chinese kinds of failure heldout12 showed (issue 9 §1), each with a scene and sentences of
our own, then the heldout12 episodes themselves.

A phrase with no noun said after the destination (银色的小口琴搁篮子里……红色那个) is about the
nearest noun it can be about, the container, when the table has several of those and one can
be what it says, or when it tells a kind of attribute the object was told by already; one no
container can be (小钢笔放篮子里，银色的那个 with no silver basket) stays the object's. A Chinese word names the scene's kind of the thing it glosses (铲子
"shovel" on a table whose scoop is "a shovel-like tool" in WordNet), and a word the lexicon
ties to a thing not on the table means the thing CC-CEDICT gives as its main sense (勺子,
the lexicon's spoon, is "scoop": the word the robot itself calls the scoop by); a rarer
sense never (桶 "bucket; can; barrel" is no can).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot.eval.episodes import read_episodes
from sortbot.eval.runner import Resources, make_robot
from sortbot.eval.user import play
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

_HELDOUT12 = Path(__file__).resolve().parents[2] / "data" / "heldout12"

#: A desk: pens 1 silver big, 2 silver small, 3 blue small; a red cup 4; a red basket (5,
#: front right), a blue basket (6, back right), a black box (7, left).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="钢笔" color="银色" shape="圆柱形" x="0.30" y="0.20" z="0.64" size="0.16"/>
  <object id="2" name="钢笔" color="银色" shape="圆柱形" x="0.30" y="0.05" z="0.64" size="0.10"/>
  <object id="3" name="钢笔" color="蓝色" shape="圆柱形" x="0.30" y="-0.10" z="0.64" size="0.10"/>
  <object id="4" name="杯子" color="红色" shape="圆柱形" x="0.50" y="0.10" z="0.66" size="0.09"/>
  <object id="5" name="篮子" color="红色" shape="箱形" x="0.35" y="-0.55" z="0.65" size="0.28"/>
  <object id="6" name="篮子" color="蓝色" shape="箱形" x="0.80" y="-0.45" z="0.65" size="0.28"/>
  <object id="7" name="盒子" color="黑色" shape="箱形" x="0.37" y="0.60" z="0.65" size="0.26"/>
</semantic_map>
"""
RED_BASKET, BLUE_BASKET, BOX = 5, 6, 7

#: A pet shelf named in English: 1 yellow scoop, 2 white bone, 3 red can; a purple basket (4).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="scoop" color="yellow" shape="box" x="0.35" y="0.10" z="0.70" size="0.15"/>
  <object id="2" name="bone" color="white" shape="box" x="0.45" y="-0.10" z="0.67" size="0.10"/>
  <object id="3" name="can" color="red" shape="cylinder" x="0.60" y="0.05" z="0.69" size="0.10"/>
  <object id="4" name="basket" color="purple" shape="box" x="0.40" y="0.55" z="0.65" size="0.28"/>
</semantic_map>
"""
SCOOP, CAN, BASKET = 1, 3, 4


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


# -- an afterthought after the destination ------------------------------------------------------
@pytest.mark.parametrize(
    ("line", "to"),
    [
        ("银色的小钢笔给我搁篮子里……红色那个。", RED_BASKET),
        ("银色的小钢笔放篮子里，蓝色的那个", BLUE_BASKET),
        ("把那支银色的小钢笔放到篮子里——蓝的那个", BLUE_BASKET),
        ("小的银钢笔放进篮子，红的那个", RED_BASKET),
    ],
)
def test_a_colour_after_the_destination_is_the_containers(
    session_zh: SessionFactory, desk: SemanticMap, line: str, to: int
) -> None:
    confirmed(talk(session_zh, line, scene=desk), {2}, to)


def test_a_colour_no_container_has_stays_the_objects(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    replies = talk(session_zh, "小钢笔放篮子里，银色的那个", "前面的那个", scene=desk)
    assert replies[0].act == "ask" and "Des_location" in replies[0].slots, replies[0].text
    confirmed(replies, {2}, RED_BASKET)


@pytest.mark.parametrize(
    ("line", "to"),
    [
        ("小的银钢笔放篮子里，前面那个", RED_BASKET),
        ("把银色的小钢笔放进篮子，后面的那个", BLUE_BASKET),
    ],
)
def test_a_place_after_the_destination_is_the_containers(
    session_zh: SessionFactory, desk: SemanticMap, line: str, to: int
) -> None:
    confirmed(talk(session_zh, line, scene=desk), {2}, to)


def test_with_one_container_a_place_after_it_is_the_objects(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    # one box: 左边那个 tells no box apart, so it is the left one of the silver pens
    confirmed(talk(session_zh, "银钢笔放盒子里，左边那个", scene=desk), {1}, BOX)


# -- a kind of the thing said, and the main sense of a lexicon word ------------------------------
@pytest.mark.parametrize("line", ["把铲子放进篮子里", "那个黄色的铲子放篮子里", "把勺子放到篮子里"])
def test_the_scoop_by_its_chinese_words(
    session_zh: SessionFactory, shelf: SemanticMap, line: str
) -> None:
    replies = talk(session_zh, line, scene=shelf)
    confirmed(replies, {SCOOP}, BASKET)
    assert "scoop" not in replies[-1].text


def test_a_rarer_sense_names_nothing(session_zh: SessionFactory, shelf: SemanticMap) -> None:
    (reply,) = talk(session_zh, "把桶放进篮子里", scene=shelf)
    assert reply.act == "mismatch" and "Obj_name" in reply.slots, reply.text
    assert reply.intention is None


# -- the heldout12 episodes -----------------------------------------------------------------------
@pytest.mark.parametrize("ident", ["h12-zh-2-041", "h12-zh-3-012"])
def test_heldout12_episodes(ident: str) -> None:
    episodes, bad = read_episodes(_HELDOUT12 / "zh.jsonl")
    assert not bad
    episode = next(e for e in episodes if e.id == ident)
    result = play(episode, make_robot("proposed", episode, Resources()))
    assert result.correct, result.reason
