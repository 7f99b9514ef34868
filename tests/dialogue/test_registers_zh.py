"""Registers of Chinese the robot had not met (issue 9 §1): Cantonese words written in a
Mandarin sentence (咩/乜嘢 什么, 边个 哪个, 边度 哪里, 喺 在, 唔好 不要, 唔该 请, 冇 没有,
嘅 的, 嗰 那), Beijing 一块儿 "together" (but 一块儿巧克力 "a piece of") and 搁…上头 "on top
of". A Cantonese negation is never dropped: 唔好放梨 takes the pear out of the request.
Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A snack table: two buns (1 big, 2 small), a pear (3), two red cups (4 near, 5 far), a
# piece of chocolate (6); a bowl on the left (7) with a sweet (8) in it, a tray at the back
# (9) with two sweets (10, 11) on it, a basket on the right (12); a red die (13), which a
# 块 (a piece, a block) was once read as.
_SNACKS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="包子" color="白色" shape="sphere" x="0.30" y="0.20" z="0.67" size="0.10"/>
  <object id="2" name="包子" color="白色" shape="sphere" x="0.30" y="0.05" z="0.66" size="0.06"/>
  <object id="3" name="梨" color="黄色" shape="sphere" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="4" name="杯子" color="红色" shape="cylinder" x="0.35" y="-0.25" z="0.67" size="0.09"/>
  <object id="5" name="杯子" color="红色" shape="cylinder" x="0.55" y="-0.25" z="0.67" size="0.09"/>
  <object id="6" name="巧克力" color="棕色" shape="box" x="0.50" y="0.05" z="0.64" size="0.07"/>
  <object id="7" name="碗" color="蓝色" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
  <object id="8" name="糖" color="红色" shape="box" x="0.40" y="0.55" z="0.66" size="0.03"/>
  <object id="9" name="托盘" color="白色" shape="box" x="0.80" y="0.00" z="0.65" size="0.30"/>
  <object id="10" name="糖" color="绿色" shape="box" x="0.80" y="0.02" z="0.66" size="0.03"/>
  <object id="11" name="糖" color="绿色" shape="box" x="0.82" y="-0.04" z="0.66" size="0.03"/>
  <object id="12" name="篮子" color="棕色" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
  <object id="13" name="骰子" color="红色" shape="box" x="0.55" y="0.20" z="0.64" size="0.03"/>
</semantic_map>
"""
BOWL, TRAY, BASKET = 7, 9, 12


@pytest.fixture(scope="module")
def snacks() -> SemanticMap:
    return parse_map(_SNACKS)


@pytest.mark.parametrize(
    ("say", "answer"),
    [
        ("碗里有咩？", {"objects": [8]}),
        ("托盘上面有乜嘢？", {"objects": [10, 11]}),
        ("碗里面有咩嘢？", {"objects": [8]}),
        ("梨喺边度？", {"objects": [3]}),
        ("梨在边度？", {"objects": [3]}),
        ("边个包子最大？", {"objects": [1]}),
        ("托盘上头有几粒糖？", {"count": 2}),
    ],
)
def test_cantonese_questions(
    session_zh: SessionFactory, snacks: SemanticMap, say: str, answer: dict[str, object]
) -> None:
    reply = talk(session_zh, say, scene=snacks)[-1]
    assert reply.act == "inform" and reply.answer == answer, reply.text


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        # 唔好: "don't" - the pear is taken out, never put in the basket
        ("唔好放梨，放巧克力入篮子", {6}, BASKET),
        ("唔该将大嘅包子放入篮子", {1}, BASKET),
        ("将嗰个梨放入碗", {3}, BOWL),
        # Beijing 一块儿: together (both cups), and 一块儿 before a noun: a piece of it
        ("把俩红杯子一块儿搁篮子里头", {4, 5}, BASKET),
        ("两个红杯子一块儿搁到篮子里", {4, 5}, BASKET),
        ("劳驾，拿一块儿巧克力搁碗里头", {6}, BOWL),
        # 搁…上头: on top of the tray
        ("把梨搁托盘上头", {3}, TRAY),
        ("把那个大个儿的包子搁到托盘上头", {1}, TRAY),
    ],
)
def test_registers_in_requests(
    session_zh: SessionFactory, snacks: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=snacks), moved, to)
