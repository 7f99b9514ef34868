"""A marker said after what it leaves out (留着, 不要动: 中间那个不要) leaves out only what it
closes: after a clause that puts a thing somewhere (放去右边的篮子给她留着) it says what the
thing is put there for, no place left out (h45-zh-1-017); said again with what the thing is kept
for (蓝的那个我留着自己用) it restates the exclusion said first (h45-zh-1-013); and an "and"
before it joins what it leaves out (勺子跟叉子都不要动: both stay, h45-zh-2-017), no two
commands. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A kitchen counter, Chinese-valued: cups (杯子) left to right red 1, blue 2, red 3; a spoon (勺
# 子, 4); a fork (叉子, 5); a box (盒子, 6) on the left, a basket (篮子, 7) on the right.
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.30" y="0.20" z="0.64" size="0.07"/>
  <object id="2" name="杯子" color="蓝色" shape="圆柱" x="0.30" y="0.05" z="0.64" size="0.07"/>
  <object id="3" name="杯子" color="红色" shape="圆柱" x="0.30" y="-0.10" z="0.64" size="0.07"/>
  <object id="4" name="勺子" color="银色" shape="箱形" x="0.45" y="0.10" z="0.61" size="0.03"/>
  <object id="5" name="叉子" color="银色" shape="箱形" x="0.45" y="-0.15" z="0.61" size="0.03"/>
  <object id="6" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="7" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, BASKET = 6, 7


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        # what the thing is put there for: no right basket left out
        ("那把叉子是我同事的，放去右边的篮子给她留着", {5}, BASKET),
        ("最右边那个杯子，放进左边的盒子给我留着", {3}, BOX),
        # the exclusion said again, with what for
        ("除了蓝的那个，杯子都放进盒子，蓝的那个我留着自己用", {1, 3}, BOX),
        # both left where they are
        ("勺子跟叉子都不要动，蓝杯子放进篮子", {2}, BASKET),
        ("勺子和叉子都别动，红杯子都放进盒子", {1, 3}, BOX),
    ],
)
def test_what_a_marker_after_it_leaves_out(
    session_zh: SessionFactory, counter: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=counter), objects, to)


def test_what_is_left_out_stays_out_after_an_answer(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    """Asked which red cup, the answer picks one; the spoon and the plate still stay."""
    replies = talk(session_zh, "勺子跟叉子都不要动，那个红杯子放进篮子", "右边那个", scene=counter)
    confirmed(replies, {3}, BASKET)
