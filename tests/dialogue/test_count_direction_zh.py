"""A count said with its direction (从左往右数第二个, 从右到左数第一个: issue 9 §1, location that
combines) starts from the side it names, never taken for a destination 往右. Scene and
sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# Four tea cups (茶杯) in a row from left (1, y 0.30) to right (4, y -0.30); a tray (托盘, 5).
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="茶杯" color="白色" shape="圆柱" x="0.40" y="0.30" z="0.63" size="0.07"/>
  <object id="2" name="茶杯" color="白色" shape="圆柱" x="0.40" y="0.10" z="0.63" size="0.07"/>
  <object id="3" name="茶杯" color="白色" shape="圆柱" x="0.40" y="-0.10" z="0.63" size="0.07"/>
  <object id="4" name="茶杯" color="白色" shape="圆柱" x="0.40" y="-0.30" z="0.63" size="0.07"/>
  <object id="5" name="托盘" color="灰色" shape="箱形" x="0.25" y="-0.55" z="0.62" size="0.30"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def cups() -> SemanticMap:
    return parse_map(_CUPS)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("从左往右数第二个茶杯放托盘里", {2}),
        ("茶杯从右到左数第一个，放到托盘上", {4}),
        ("从右向左数第三个茶杯放托盘里", {2}),
    ],
)
def test_a_count_goes_from_the_side_it_names(
    session_zh: SessionFactory, cups: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=cups), moved, 5)
