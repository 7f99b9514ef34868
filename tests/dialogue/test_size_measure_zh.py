"""A size said with a measure word is that size (issue 9 §1, heldout17): 大颗的, 小块的那个,
大根的 name the big or small one as 大的 does. Sentences of our own, on the paper's platform (1
a big red apple, 2-3 small red ones, 4-5 small green ones, baskets 6 left and 7 right) and on a
Chinese-valued table of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: 1 a big and 2 a small green cucumber, 3 a big and 4 a small yellow cake of soap; a red
#: bucket (5, left) and a blue box (6, right).
_SHED = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="黄瓜" color="绿色" shape="圆柱" x="0.30" y="0.20" z="0.67" size="0.22"/>
  <object id="2" name="黄瓜" color="绿色" shape="圆柱" x="0.30" y="0.00" z="0.66" size="0.12"/>
  <object id="3" name="肥皂" color="黄色" shape="箱形" x="0.50" y="0.15" z="0.65" size="0.11"/>
  <object id="4" name="肥皂" color="黄色" shape="箱形" x="0.50" y="-0.10" z="0.64" size="0.06"/>
  <object id="5" name="水桶" color="红色" shape="圆柱" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="6" name="盒子" color="蓝色" shape="箱形" x="0.45" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def shed() -> SemanticMap:
    return parse_map(_SHED)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("把大颗的红苹果放左边篮子",), {1}, 6),
        (("小颗的青苹果两颗都放到右边的篮子",), {4, 5}, 7),
        (("红苹果放左边篮子", "大颗的那个。"), {1}, 6),
        (("红苹果放右边篮子", "要小颗的，两颗都要"), {2, 3}, 7),
    ],
)
def test_a_size_with_a_measure_word_on_the_platform(
    session_zh: SessionFactory, lines: tuple[str, ...], moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, *lines), moved, to)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("大根的黄瓜放水桶里",), {1}, 5),
        (("黄瓜放盒子里", "小条的那根"), {2}, 6),
        (("肥皂放到水桶", "大块的。"), {3}, 5),
        (("把小块的肥皂收进蓝盒子",), {4}, 6),
    ],
)
def test_a_size_with_a_measure_word_of_its_shape(
    session_zh: SessionFactory,
    shed: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=shed), moved, to)
