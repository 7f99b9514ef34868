"""Northern colloquial requests (issue 9 §1; heldout16 showed 那啥, 麻溜儿的, 那旮旯, 放篮子 with
no basket): a filler is no question, a word of place is no missing thing, and a missing
container put to is the destination said back. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A desk, Chinese-valued: a stapler (订书机, 1) and two rolls of tape (胶带: yellow 2, clear 3);
# a box (盒子, 4) on the left and a tray (托盘, 5) on the right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="订书机" color="黑色" shape="箱形" x="0.30" y="0.25" z="0.63" size="0.15"/>
  <object id="2" name="胶带" color="黄色" shape="圆柱" x="0.45" y="0.00" z="0.62" size="0.08"/>
  <object id="3" name="胶带" color="白色" shape="圆柱" x="0.55" y="-0.20" z="0.62" size="0.08"/>
  <object id="4" name="盒子" color="棕色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="5" name="托盘" color="灰色" shape="箱形" x="0.40" y="-0.50" z="0.62" size="0.30"/>
</semantic_map>
"""
BOX, TRAY = 4, 5


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    "say",
    [
        "那啥，把订书机放盒子里",
        "麻溜的，订书机放到盒子里",
        "那个啥，订书机给我放盒子里呗",
    ],
)
def test_a_filler_is_no_question(session_zh: SessionFactory, desk: SemanticMap, say: str) -> None:
    confirmed(talk(session_zh, say, scene=desk), {1}, BOX)


@pytest.mark.parametrize(
    "say",
    ["墙角那个订书机放托盘上", "角落里那个订书机，放到托盘上", "那旮旯的订书机放托盘上"],
)
def test_a_word_of_place_is_no_missing_thing(
    session_zh: SessionFactory, desk: SemanticMap, say: str
) -> None:
    confirmed(talk(session_zh, say, scene=desk), {1}, TRAY)


def test_a_missing_container_put_to_is_said_back_as_the_destination(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    first, last = talk(session_zh, "订书机放篮子", "没篮子？那就托盘吧", scene=desk)
    assert first.act == "mismatch" and "篮子" in first.text, first.text
    assert "胶带" not in first.text, first.text  # the containers are offered, not the things
    confirmed([last], {1}, TRAY)
