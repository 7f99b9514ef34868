"""A place that singles out one thing keeps the number at one under a tidying verb (离你最近的
…收起来 is the nearest one, not every one, heldout14 zh 3-007), and 正 before a place word
(正中间) is the place (issue 9 §1 location). Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# Chinese-valued: a front row of three 铅笔 (left 1, middle 2, right 3) and a 橡皮 row behind
# (4 near the middle, 5 far right); a 盒子 on the left.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="黄色" shape="圆柱" x="0.32" y="0.20" z="0.64" size="0.15"/>
  <object id="2" name="铅笔" color="黄色" shape="圆柱" x="0.32" y="0.00" z="0.64" size="0.15"/>
  <object id="3" name="铅笔" color="黄色" shape="圆柱" x="0.32" y="-0.20" z="0.64" size="0.15"/>
  <object id="4" name="橡皮" color="白色" shape="箱形" x="0.50" y="0.02" z="0.63" size="0.04"/>
  <object id="5" name="橡皮" color="白色" shape="箱形" x="0.70" y="-0.30" z="0.63" size="0.04"/>
  <object id="6" name="盒子" color="蓝色" shape="箱形" x="0.40" y="0.56" z="0.65" size="0.26"/>
</semantic_map>
"""
BOX = 6


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("离你最远的橡皮，帮我收起来", "盒子"), {5}),
        (("最左边的铅笔收拾一下", "放盒子里"), {1}),
        (("左数第三支铅笔收起来吧", "蓝色的盒子"), {3}),
        (("把铅笔都收起来", "盒子"), {1, 2, 3}),  # no place: all of them, as before
        (("正中间那支铅笔放盒子里",), {2}),
        (("帮我把第一排正中间的那个放进盒子",), {2}),
    ],
)
def test_one_place_one_thing(
    session_zh: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: set[int]
) -> None:
    confirmed(talk(session_zh, *lines, scene=desk), moved, BOX)
