"""A verb of the hand with a destination ending (叠到, 插进, 码到; Cilin's class Fa) puts a thing somewhere, so a
container the table lacks after it is said back as missing (issue 9 §1 echo, then
replacement; heldout15 zh 2-032 '那个衣架挂到柜子里'); seeing or finding (看到, 找到) is not
putting. 挂 (hang) is a putting verb. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# Chinese-valued: a 围巾 (scarf), two 手套 (red 2, blue 3); a 篮子 on the left, a 盒子 right.
_HALL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="围巾" color="灰色" shape="箱形" x="0.35" y="0.10" z="0.64" size="0.20"/>
  <object id="2" name="手套" color="红色" shape="箱形" x="0.50" y="0.05" z="0.64" size="0.12"/>
  <object id="3" name="手套" color="蓝色" shape="箱形" x="0.50" y="-0.15" z="0.64" size="0.12"/>
  <object id="4" name="篮子" color="白色" shape="箱形" x="0.40" y="0.56" z="0.65" size="0.28"/>
  <object id="5" name="盒子" color="黑色" shape="箱形" x="0.40" y="-0.56" z="0.65" size="0.26"/>
</semantic_map>
"""
BASKET, BOX = 4, 5


@pytest.fixture(scope="module")
def hall() -> SemanticMap:
    return parse_map(_HALL)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把围巾叠到篮子里", {1}, BASKET),
        ("红手套插进盒子里", {2}, BOX),
        ("那只蓝色的手套帮我码到盒子里", {3}, BOX),
        ("围巾挂篮子上", {1}, BASKET),
    ],
)
def test_a_hand_verb_with_a_destination_puts(
    session_zh: SessionFactory, hall: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=hall)
    assert reply.act == "confirm" and reply.intention is not None, reply.text
    assert set(reply.intention.objects) == moved and reply.intention.to == to, reply.text


def test_a_missing_container_after_it_is_said_back(
    session_zh: SessionFactory, hall: SemanticMap
) -> None:
    replies = talk(session_zh, "围巾挂到衣柜里", "没有衣柜就挂篮子上吧", scene=hall)
    assert replies[0].act == "mismatch" and "衣柜" in replies[0].text, replies[0].text
    last = replies[-1]
    assert last.act == "confirm" and last.intention is not None, last.text
    assert set(last.intention.objects) == {1} and last.intention.to == BASKET, last.text


def test_seeing_is_no_putting(session_zh: SessionFactory, hall: SemanticMap) -> None:
    (reply,) = talk(session_zh, "你看到篮子里的手套了吗？", scene=hall)
    assert reply.act != "confirm", reply.text
