"""A counted noun phrase said as a clause of its own (三个绿球，…; 两个红球，…) is the group the
next clause picks from: a description there with no noun of its own (中间那个, 比较小的那个,
大一点那个) is one of them, and the count is the group's, not the pick's (h45-zh-1-024: 三粒
绿纽扣，中间那粒帮我放进碗里 had moved all three; h45-zh-1-035, 1-049: 'not enough small red
balls of wool'). Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A toy shelf, Chinese-valued: balls (球) — a small red one (1), a big red one (2), three green
# ones in a row left to right (3, 4, 5); a box (盒子, 6) on the left, a basket (篮子, 7) on the
# right.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="球" color="红色" shape="球形" x="0.45" y="0.15" z="0.63" size="0.04"/>
  <object id="2" name="球" color="红色" shape="球形" x="0.45" y="-0.05" z="0.65" size="0.09"/>
  <object id="3" name="球" color="绿色" shape="球形" x="0.30" y="0.20" z="0.64" size="0.06"/>
  <object id="4" name="球" color="绿色" shape="球形" x="0.30" y="0.05" z="0.64" size="0.06"/>
  <object id="5" name="球" color="绿色" shape="球形" x="0.30" y="-0.10" z="0.64" size="0.06"/>
  <object id="6" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="7" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, BASKET = 6, 7


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("三个绿球，中间那个帮我放进盒子", {4}, BOX),
        ("两个红球，比较小的那个放进篮子里，大的留着", {1}, BASKET),
        ("两个红球，大一点那个放进盒子，我孙子要玩", {2}, BOX),
        # the group's count, with no pick after it: both
        ("两个红球，都放进篮子", {1, 2}, BASKET),
    ],
)
def test_a_counted_clause_is_the_group_picked_from(
    session_zh: SessionFactory, shelf: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=shelf), objects, to)
