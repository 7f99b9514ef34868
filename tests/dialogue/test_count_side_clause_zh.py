"""The side a count goes from, said in a clause of its own after the ordinal (第二个杯子，从右边
数，放篮子里), is that ordinal's place, never a story clause left out: 数 is no noun of a thing
the table lacks (test_heldout24_kinds_zh had counted from the left since 5d1c617). Scene and
sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# Cups (杯子) in a row, left to right 1, 2, 3, 4; a box (盒子, 5) and a basket (篮子, 6).
_ROW = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.24" z="0.61" size="0.07"/>
  <object id="2" name="杯子" color="蓝色" shape="圆柱" x="0.35" y="0.08" z="0.61" size="0.07"/>
  <object id="3" name="杯子" color="绿色" shape="圆柱" x="0.35" y="-0.08" z="0.61" size="0.07"/>
  <object id="4" name="杯子" color="黄色" shape="圆柱" x="0.35" y="-0.24" z="0.61" size="0.07"/>
  <object id="5" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="6" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, BASKET = 5, 6


@pytest.fixture(scope="module")
def row() -> SemanticMap:
    return parse_map(_ROW)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("第二个杯子，从右边数，放篮子里", {3}, BASKET),
        ("倒数第一个杯子，从右边数，放进盒子", {1}, BOX),
    ],
)
def test_the_side_counted_from_is_the_ordinals_place(
    session_zh: SessionFactory, row: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=row), objects, to)
