"""Kinds of heldout29's Chinese failures (Beijing colloquial Mandarin, children and fragments),
on a bead table of our own:

- a place word said with Beijing's 儿 (最左边儿, 左前边儿, 最前头儿, 右边儿前头) is the same place;
  the 儿 was left behind as a word of its own and said back (对不起，我不明白“儿”).
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a front row of four beads (red 1 leftmost, white 2, red 3, white 4) and a back row of two
#: blocks (blue 5 left, yellow 6 right); a tray on the left, a bowl on the right.
_BEADS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="珠子" color="红色" shape="球" x="0.32" y="0.24" z="0.64" size="0.03"/>
  <object id="2" name="珠子" color="白色" shape="球" x="0.32" y="0.08" z="0.64" size="0.03"/>
  <object id="3" name="珠子" color="红色" shape="球" x="0.32" y="-0.08" z="0.64" size="0.03"/>
  <object id="4" name="珠子" color="白色" shape="球" x="0.32" y="-0.24" z="0.64" size="0.03"/>
  <object id="5" name="积木" color="蓝色" shape="方块" x="0.62" y="0.15" z="0.65" size="0.05"/>
  <object id="6" name="积木" color="黄色" shape="方块" x="0.62" y="-0.15" z="0.65" size="0.05"/>
  <object id="20" name="托盘" color="白色" shape="箱形" x="0.45" y="0.48" z="0.65" size="0.20"/>
  <object id="21" name="碗" color="白色" shape="圆柱" x="0.45" y="-0.48" z="0.65" size="0.16"/>
</semantic_map>
"""
TRAY, BOWL = 20, 21


@pytest.fixture(scope="module")
def beads() -> SemanticMap:
    return parse_map(_BEADS)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("最左边儿那颗珠子搁碗里", {1}, BOWL),
        ("最右边儿那颗珠子搁托盘里", {4}, TRAY),
        ("左前边儿那颗珠子给我搁碗里", {1}, BOWL),
        ("右后边儿那块积木搁托盘里", {6}, TRAY),
    ],
)
def test_a_place_said_with_er_is_the_place(
    session_zh: SessionFactory, beads: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=beads)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text
