"""Kinds of Chinese misreading found by probing (issue 9), each read as a kind:

- Cantonese 细 "small" (细嘅, 细个, 细啲: smaller) is read as 小, not dropped.
- 啥色 / 啥色儿 / 颜色儿 ask for the colour, as 什么颜色 does; with erhua nouns and 里头 a
  question about a thing inside a container is answered from inside it.
- "A和B，两个都…": the count of the two joined things is one of each, not "both" of the first.
- A place right after a placing verb or marker (放左前方那个盒子, 拿去…, 摆…) is where things
  go, not the object's place.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a big and a small red apple, a big and a small orange; two yellow ducks, a green pear, a white
#: egg in a white bowl; four brown boxes at the corners (front = small x, left = large y).
_CORNERS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.40" y="0.20" z="0.67" size="0.09"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.40" y="0.05" z="0.66" size="0.06"/>
  <object id="3" name="orange" color="orange" shape="sphere" x="0.52" y="0.22" z="0.67" size="0.09"/>
  <object id="4" name="orange" color="orange" shape="sphere" x="0.52" y="0.08" z="0.66" size="0.06"/>
  <object id="5" name="duck" color="yellow" shape="box" x="0.45" y="-0.05" z="0.66" size="0.06"/>
  <object id="6" name="duck" color="yellow" shape="box" x="0.55" y="-0.08" z="0.66" size="0.06"/>
  <object id="7" name="pear" color="green" shape="sphere" x="0.36" y="-0.12" z="0.66" size="0.07"/>
  <object id="8" name="egg" color="white" shape="sphere" x="0.47" y="-0.22" z="0.67" size="0.05"/>
  <object id="20" name="bowl" color="white" shape="cylinder" x="0.47" y="-0.22" z="0.65" size="0.14"/>
  <object id="21" name="box" color="brown" shape="box" x="0.26" y="0.44" z="0.65" size="0.18"/>
  <object id="22" name="box" color="brown" shape="box" x="0.26" y="-0.44" z="0.65" size="0.18"/>
  <object id="23" name="box" color="brown" shape="box" x="0.68" y="0.44" z="0.65" size="0.18"/>
  <object id="24" name="box" color="brown" shape="box" x="0.68" y="-0.44" z="0.65" size="0.18"/>
</semantic_map>
"""
FRONT_LEFT, FRONT_RIGHT, BACK_LEFT = 21, 22, 23


@pytest.fixture(scope="module")
def corners() -> SemanticMap:
    return parse_map(_CORNERS)


@pytest.mark.parametrize(
    ("say", "apple"),
    [
        ("将细嘅苹果放入左前方嘅盒", 2),
        ("细个苹果放左前方盒子", 2),
        ("将细啲嘅橙放入左前方嘅盒", 4),
        ("将大啲嘅橙放入左前方嘅盒", 3),
    ],
)
def test_cantonese_small_is_read(
    session_zh: SessionFactory, corners: SemanticMap, say: str, apple: int
) -> None:
    (reply,) = talk(session_zh, say, scene=corners)
    assert moves(reply) == ({apple}, {FRONT_LEFT}), reply.text


@pytest.mark.parametrize(
    "say",
    ["碗里头那鸡蛋儿是啥色儿的", "碗里那鸡蛋是啥色的？", "碗里头的蛋是什么颜色儿的"],
)
def test_a_colour_question_about_what_is_inside(
    session_zh: SessionFactory, corners: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=corners)
    assert reply.act == "inform", reply.text
    assert "白" in reply.text and "没有" not in reply.text, reply.text


def test_a_colour_asked_with_se_er_of_a_thing_on_the_table(
    session_zh: SessionFactory, corners: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "梨儿是啥色儿", scene=corners)
    assert "绿" in reply.text, reply.text


@pytest.mark.parametrize(
    "say", ["鸭子和梨，两个都放进左前方的盒子", "把鸭子和梨两个都放到左前方的盒子里"]
)
def test_two_said_of_two_joined_things_is_one_of_each(
    session_zh: SessionFactory, corners: SemanticMap, say: str
) -> None:
    first, second = talk(session_zh, say, "前面那个", scene=corners)
    assert not first.intentions, first.text  # which duck?
    assert moves(second) == ({5, 7}, {FRONT_LEFT}), second.text


def test_both_of_one_kind_is_still_both(session_zh: SessionFactory, corners: SemanticMap) -> None:
    (reply,) = talk(session_zh, "鸭子，两个都放进左前方的盒子", scene=corners)
    assert moves(reply) == ({5, 6}, {FRONT_LEFT}), reply.text


@pytest.mark.parametrize(
    ("say", "box"),
    [
        ("把梨摆去左前方那个盒子", FRONT_LEFT),
        ("把梨放左前方那个盒子", FRONT_LEFT),
        ("把梨拿去右前方那个盒子", FRONT_RIGHT),
        ("梨摆左后方那个盒子里", BACK_LEFT),
    ],
)
def test_a_place_after_a_placing_verb_is_the_destination(
    session_zh: SessionFactory, corners: SemanticMap, say: str, box: int
) -> None:
    (reply,) = talk(session_zh, say, scene=corners)
    assert moves(reply) == ({7}, {box}), reply.text


def test_a_place_after_a_taking_verb_is_the_object(
    session_zh: SessionFactory, corners: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "拿左边那个苹果放进右前方的盒子", scene=corners)
    assert moves(reply) == ({1}, {FRONT_RIGHT}), reply.text
