"""A count said per kind in one request or one answer (issue 9 §1, heldout13): 苹果两个，梨一个,
两个苹果一个梨, 梨要最近那个，橙子一个 give each kind its own number (a part of the request
each), and a number for all of them together (两个，…; 一共三个：…) is checked against the
parts: never read as that many more of the first kind, said back when the parts do not add up
to it. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# Three apples (1 big red, 2 small red, 3 small green), two yellow pears (4 near the robot,
# 5 far), an orange (6); a brown basket on the left (7), a white box on the right (8).
_FRUIT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="苹果" color="红色" shape="sphere" x="0.30" y="0.25" z="0.67" size="0.09"/>
  <object id="2" name="苹果" color="红色" shape="sphere" x="0.30" y="0.10" z="0.66" size="0.07"/>
  <object id="3" name="苹果" color="绿色" shape="sphere" x="0.45" y="0.25" z="0.66" size="0.07"/>
  <object id="4" name="梨" color="黄色" shape="sphere" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="5" name="梨" color="黄色" shape="sphere" x="0.55" y="-0.10" z="0.66" size="0.08"/>
  <object id="6" name="橙子" color="橙色" shape="sphere" x="0.45" y="0.00" z="0.66" size="0.08"/>
  <object id="7" name="篮子" color="棕色" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="8" name="盒子" color="白色" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BASKET, BOX = 7, 8


@pytest.fixture(scope="module")
def fruit() -> SemanticMap:
    return parse_map(_FRUIT)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        # the kinds listed with commas, the number after the noun, the place last
        (("橙子一个，梨两个，放进盒子",), {4, 5, 6}, BOX),
        # side by side with no break, the number before the noun
        (("一个橙子两个梨放进盒子",), {4, 5, 6}, BOX),
        (("把橙子一个梨两个放到篮子里",), {4, 5, 6}, BASKET),
        # a total that the parts add up to, before or after them
        (("三个，一个橙子两个梨放进盒子",), {4, 5, 6}, BOX),
        (("一共三个：橙子一个，梨两个，放进盒子",), {4, 5, 6}, BOX),
        (("橙子一个，梨两个，总共三个，放进盒子",), {4, 5, 6}, BOX),
        # the answer to "how many pears?" gives the number of each kind of the request
        (("梨同橙子", "两个，梨要离你最近那个，橙子一个", "盒子"), {4, 6}, BOX),
        (("把苹果和梨放到篮子里", "苹果两个，梨一个", "红的", "近的"), {1, 2, 4}, BASKET),
        (("把苹果和橙子放到篮子里", "两个红苹果一个橙子"), {1, 2, 6}, BASKET),
    ],
)
def test_each_kind_takes_its_own_count(
    session_zh: SessionFactory,
    fruit: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=fruit), moved, to)


def test_the_count_asked_for_one_kind_is_not_spread_over_the_other(
    session_zh: SessionFactory, fruit: SemanticMap
) -> None:
    # "two apples, one pear": the robot asks which apples, never about two of all five
    reply = talk(session_zh, "把苹果和梨放到篮子里", "苹果两个，梨一个", scene=fruit)[-1]
    assert reply.act == "mismatch" and "苹果" in reply.text and "梨" not in reply.text, reply.text


@pytest.mark.parametrize(
    "say", ["四个，一个橙子两个梨放进盒子", "一共两个：橙子一个，梨两个，放进盒子"]
)
def test_a_total_the_parts_do_not_add_up_to_is_said_back(
    session_zh: SessionFactory, fruit: SemanticMap, say: str
) -> None:
    reply = talk(session_zh, say, scene=fruit)[-1]
    assert reply.act == "ask" and reply.slots == ("Obj_qty",), reply.text
    assert "加起来是3个" in reply.text and not reply.intentions, reply.text
    # the user then says it again, and it is understood
    s = session_zh(scene=fruit)
    s.step(say)
    confirmed([s.step("一个橙子两个梨放进盒子")], {4, 5, 6}, BOX)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        # one kind with its number beside a description of it is no list of kinds
        ("两个红苹果放进篮子", {1, 2}, BASKET),
        # "and" between the kinds is read as before (each with its number)
        ("两个梨和一个橙子放进盒子", {4, 5, 6}, BOX),
    ],
)
def test_what_is_no_list_of_counts_reads_as_before(
    session_zh: SessionFactory, fruit: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=fruit), moved, to)
