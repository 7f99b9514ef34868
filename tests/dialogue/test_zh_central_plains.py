"""Putonghua typed with Central Plains words (issue 9): the register of Henan and Shandong,
read as the standard words it stands for (zh.json ``regional``), never dropped:

- 恁 (you; also "so" before an adjective, which the stopword 你 drops as 那么 would be):
  离恁最近的 is the one nearest the robot, 恁把… / 恁给…搁到… is a request to it;
- 当间 (中间): the middle one of the group named;
- 拾掇 (收拾): tidying a thing away is a request to move it, so the robot asks where.

A thing that is a kind of another the lexicon names (a skein is yarn, 线团) is named as it is.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a bakery counter: three white buns in a row (left to right), a big and a small yellow
#: flatbread, a red date cake; a brown basket on the left (large y), one on the right and a
#: white box at the back.
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="馒头" color="white" shape="sphere" x="0.45" y="0.18" z="0.66" size="0.07"/>
  <object id="2" name="馒头" color="white" shape="sphere" x="0.45" y="0.04" z="0.66" size="0.07"/>
  <object id="3" name="馒头" color="white" shape="sphere" x="0.45" y="-0.14" z="0.66" size="0.07"/>
  <object id="4" name="烧饼" color="yellow" shape="box" x="0.30" y="0.12" z="0.64" size="0.12"/>
  <object id="5" name="烧饼" color="yellow" shape="box" x="0.62" y="-0.05" z="0.64" size="0.08"/>
  <object id="6" name="枣糕" color="red" shape="box" x="0.60" y="0.15" z="0.65" size="0.06"/>
  <object id="21" name="篮子" color="brown" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="22" name="篮子" color="brown" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
  <object id="23" name="盒子" color="white" shape="box" x="0.78" y="0.00" z="0.65" size="0.20"/>
</semantic_map>
"""
LEFT, RIGHT, BOX = 21, 22, 23


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("恁把那个枣糕搁到盒子里", {6}, BOX),
        ("那个枣糕 恁给俺搁盒子里就中", {6}, BOX),
        ("离恁最近的那个馒头搁到右边篮子里", {2}, RIGHT),
        ("当间那个馒头放左边篮子里", {2}, LEFT),
        ("恁把当间儿的馒头搁盒子里", {2}, BOX),
        ("恁大的烧饼搁到盒子里", {4}, BOX),
    ],
)
def test_a_central_plains_request_is_read(
    session_zh: SessionFactory, counter: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text
    assert "恁" not in reply.text, reply.text


def test_nearest_to_you_answers_which(session_zh: SessionFactory, counter: SemanticMap) -> None:
    asked, chosen = talk(session_zh, "把馒头搁盒子里", "离恁最近那个", scene=counter)
    assert asked.act == "ask", asked.text
    assert chosen.act == "confirm" and moves(chosen) == ({2}, {BOX}), chosen.text


@pytest.mark.parametrize("say", ["恁把枣糕拾掇一下", "把枣糕拾掇拾掇"])
def test_tidying_away_asks_where(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "ask" and "Des_name" in reply.slots, reply.text
    assert "拾掇" not in reply.text, reply.text


#: a sewing table: a white spool and a green skein of yarn; a black tray on the right.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spool" color="white" shape="cylinder" x="0.50" y="0.10" z="0.65" size="0.05"/>
  <object id="2" name="skein" color="green" shape="sphere" x="0.40" y="-0.10" z="0.67" size="0.09"/>
  <object id="21" name="tray" color="black" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""


@pytest.mark.parametrize(("say", "objects"), [("那个线轴放托盘里", {1}), ("把线团放托盘里", {2})])
def test_table_things_are_named_in_chinese(
    session_zh: SessionFactory, say: str, objects: set[int]
) -> None:
    (reply,) = talk(session_zh, say, scene=parse_map(_BENCH))
    assert reply.act == "confirm" and moves(reply) == (objects, {21}), reply.text
