"""A thing told twice (issue 9, heldout39 zh): by a place and a landmark (右边那节，挨着黑电池的
answering which of two yellow batteries: the place is judged among those asked about, and the
landmark must hold for the one it picks), and by a landmark described by a size alone (小的黑
计算器，挨着大的那个: the big one is where the small one stands, no second thing to move)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: two yellow cups on the left half, a small black cup right of them and a big black one
#: further right; a bowl on the left, a basket on the right.
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="yellow" shape="cylinder" x="0.45" y="0.22" z="0.655" size="0.06"/>
  <object id="2" name="cup" color="yellow" shape="cylinder" x="0.45" y="0.10" z="0.655" size="0.06"/>
  <object id="3" name="cup" color="black" shape="cylinder" x="0.45" y="-0.02" z="0.655" size="0.06"/>
  <object id="4" name="cup" color="black" shape="cylinder" x="0.45" y="-0.20" z="0.675" size="0.10"/>
  <object id="10" name="bowl" color="white" shape="cylinder" x="0.45" y="0.45" z="0.65" size="0.20"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.45" y="-0.45" z="0.65" size="0.20"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def cups() -> SemanticMap:
    return parse_map(_CUPS)


def test_a_place_and_a_landmark_tell_one_thing(
    session_zh: SessionFactory, cups: SemanticMap
) -> None:
    """右边那节，挨着黑电池的: the right one of the two asked about, which is also by the black
    one; the place is not judged of the one the landmark leaves (on the left of the table)."""
    which, told = talk(session_zh, "那个黄杯子放进碗里", "右边那个，挨着黑杯子的", scene=cups)
    assert which.act == "mismatch", which.text
    assert told.act == "confirm" and moves(told) == ({2}, {10}), told.text


def test_a_landmark_told_by_its_size_alone_is_no_second_thing(
    session_zh: SessionFactory, cups: SemanticMap
) -> None:
    """小的黑计算器，挨着大的那个: the big one is where the small one stands."""
    (reply,) = talk(session_zh, "小的黑杯子，挨着大的那个，放到碗里", scene=cups)
    assert reply.act == "confirm" and moves(reply) == ({3}, {10}), reply.text
