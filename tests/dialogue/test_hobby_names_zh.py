"""English-valued things a Chinese user names with the common word (issue 9): CC-CEDICT's
words for them are not the ones people say (wagon 勒勒车 "ox-cart", figurine 人儿, mister
先生 "Mr.", sanitizer only as 消毒洗手液), so concepts.json ties 车厢, 信号灯, 人偶, 喷壶 and
洗手液 to them; before, each was "no such thing on the platform" (车厢 even the box, 厢).
A table without a plant mister still reads 喷壶 as its sprayer (it names one by its parts).
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a hobby shelf: a red and a blue wagon, a signal, a green and a white figurine, a plant
#: mister, a bottle of hand sanitizer; a box on the right.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="wagon" color="red" shape="box" x="0.32" y="0.20" z="0.66" size="0.09"/>
  <object id="2" name="wagon" color="blue" shape="box" x="0.32" y="0.05" z="0.66" size="0.09"/>
  <object id="3" name="signal" color="black" shape="cylinder" x="0.45" y="0.20" z="0.68" size="0.10"/>
  <object id="4" name="figurine" color="green" shape="cylinder" x="0.45" y="0.05" z="0.67" size="0.06"/>
  <object id="5" name="figurine" color="white" shape="cylinder" x="0.45" y="-0.10" z="0.67" size="0.06"/>
  <object id="6" name="mister" color="white" shape="cylinder" x="0.58" y="0.15" z="0.70" size="0.16"/>
  <object id="7" name="sanitizer" color="blue" shape="cylinder" x="0.58" y="-0.05" z="0.69" size="0.14"/>
  <object id="20" name="box" color="brown" shape="box" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX = 20


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "objects"),
    [
        ("把蓝色的车厢放进盒子", {2}),
        ("信号灯放到盒子里", {3}),
        ("把白色的人偶放进盒子里", {5}),
        ("喷壶帮我放盒子里", {6}),
        ("把那瓶洗手液放进盒子", {7}),
    ],
)
def test_the_common_word_names_the_thing(
    session_zh: SessionFactory, shelf: SemanticMap, say: str, objects: set[int]
) -> None:
    (reply,) = talk(session_zh, say, scene=shelf)
    assert reply.act == "confirm" and moves(reply) == (objects, {BOX}), reply.text
    assert "先生" not in reply.text and "勒勒车" not in reply.text, reply.text


def test_wagons_are_counted_with_jie(session_zh: SessionFactory, shelf: SemanticMap) -> None:
    (reply,) = talk(session_zh, "车厢都放进盒子", scene=shelf)
    assert moves(reply) == ({1, 2}, {BOX}), reply.text
    assert "两节" in reply.text, reply.text
