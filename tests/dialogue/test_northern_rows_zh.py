"""Northern 前头/后头 are 前面/后面 in a row too (issue 9, heldout23: 把前头那一排罐子都…): 前头那一排
is the front row, 后头那排 the back one. Sentences and
scene of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: Three rows of cups, front to back: 1 2 3 (x 0.30), 4 5 (x 0.45), 6 7 (x 0.60), the back
#: row's 6 standing in front of the middle row's line by y; a box (8) on the left.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.30" y="0.20" z="0.67" size="0.08"/>
  <object id="2" name="杯子" color="蓝色" shape="圆柱" x="0.30" y="0.05" z="0.67" size="0.08"/>
  <object id="3" name="杯子" color="红色" shape="圆柱" x="0.30" y="-0.10" z="0.67" size="0.08"/>
  <object id="4" name="杯子" color="绿色" shape="圆柱" x="0.45" y="0.12" z="0.67" size="0.08"/>
  <object id="5" name="杯子" color="绿色" shape="圆柱" x="0.45" y="-0.03" z="0.67" size="0.08"/>
  <object id="6" name="杯子" color="白色" shape="圆柱" x="0.60" y="0.20" z="0.67" size="0.08"/>
  <object id="7" name="杯子" color="白色" shape="圆柱" x="0.60" y="0.00" z="0.67" size="0.08"/>
  <object id="8" name="盒子" color="棕色" shape="箱形" x="0.45" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BOX = 8


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把前头那一排杯子都搁盒子里头", {1, 2, 3}),
        ("把后头那排杯子都放进盒子里", {6, 7}),
        ("前头一排的杯子都放盒子里", {1, 2, 3}),
    ],
)
def test_qiantou_houtou_rows(
    session_zh: SessionFactory, shelf: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=shelf), moved, BOX)
