"""A Chinese noun said with its nominal suffix names the scene's compounds headed by its stem
(杯子 the map's 陶杯, 瓶子 its 玻璃瓶): a pottery cup is a cup, as 钥匙 names a 车钥匙. Only
where the lexicon gives the stem the word's meaning (杯 and 杯子 are both cups)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A tea table of our own, named in Chinese: 1 a green and 2 a brown 玻璃瓶, 3 a white 瓷杯;
#: a 竹篮 (4) on the left, a 纸箱 (5) on the right.
_TEA = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="玻璃瓶" color="green" shape="cylinder" x="0.35" y="0.15" z="0.68" size="0.14"/>
  <object id="2" name="玻璃瓶" color="brown" shape="cylinder" x="0.35" y="-0.15" z="0.68" size="0.14"/>
  <object id="3" name="瓷杯" color="white" shape="cylinder" x="0.55" y="0.00" z="0.66" size="0.08"/>
  <object id="4" name="竹篮" color="brown" shape="box" x="0.45" y="0.45" z="0.65" size="0.24"/>
  <object id="5" name="纸箱" color="yellow" shape="box" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
LEFT, RIGHT = 4, 5


@pytest.fixture(scope="module")
def tea() -> SemanticMap:
    return parse_map(_TEA)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把那个棕色的瓶子放进右边的纸箱", {2}, RIGHT),
        ("白色的杯子放左边的竹篮里", {3}, LEFT),
        ("两个瓶子都放到竹篮里", {1, 2}, LEFT),
    ],
)
def test_the_stem_names_the_compound(
    session_zh: SessionFactory, tea: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=tea), moved, to)
