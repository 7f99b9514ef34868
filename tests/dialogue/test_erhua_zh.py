"""Beijing erhua (issue 9, heldout23): the 儿 said after a word the robot knows is that word
(左边儿 is 左边, 中间儿 中间, 小的儿 小的, 一下儿 一下, 那块儿's 块儿 the measure word 块), never
an object of its own; 这儿 "here" stays 这儿. Sentences and scene of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A tea corner: cups in a row 1 red (left), 2 blue, 3 red (right); towels 4 big yellow and
#: 5 small yellow; a sponge 6 (green); two white baskets, 7 left and 8 right.
_TEA = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.30" z="0.67" size="0.08"/>
  <object id="2" name="杯子" color="蓝色" shape="圆柱" x="0.35" y="0.10" z="0.67" size="0.08"/>
  <object id="3" name="杯子" color="红色" shape="圆柱" x="0.35" y="-0.10" z="0.67" size="0.08"/>
  <object id="4" name="毛巾" color="黄色" shape="箱形" x="0.55" y="0.20" z="0.64" size="0.20"/>
  <object id="5" name="毛巾" color="黄色" shape="箱形" x="0.55" y="-0.10" z="0.64" size="0.12"/>
  <object id="6" name="海绵" color="绿色" shape="箱形" x="0.70" y="0.05" z="0.64" size="0.10"/>
  <object id="7" name="篮子" color="白色" shape="箱形" x="0.45" y="0.60" z="0.65" size="0.24"/>
  <object id="8" name="篮子" color="白色" shape="箱形" x="0.45" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""
LEFT, RIGHT = 7, 8


@pytest.fixture(scope="module")
def tea() -> SemanticMap:
    return parse_map(_TEA)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("把最右边儿那个杯子放到左边儿的篮子里",), {3}, LEFT),
        (("把杯子放进左边的篮子", "中间儿那个。"), {2}, LEFT),
        (("把蓝杯子挪一下儿，放到左边儿的篮子里",), {2}, LEFT),
        (("把海绵放篮子里", "右边儿那个。"), {6}, RIGHT),
        (("把毛巾放到左边的篮子里", "小的儿那条。"), {5}, LEFT),
        (("红杯子放进右边的篮子", "左边儿那个。"), {1}, RIGHT),
        (("把毛巾放到右边的篮子里", "大的那块儿。"), {4}, RIGHT),
    ],
)
def test_erhua_is_the_word_it_follows(
    session_zh: SessionFactory,
    tea: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=tea), moved, to)


def test_here_keeps_its_erhua(session_zh: SessionFactory, tea: SemanticMap) -> None:
    reply = talk(session_zh, "这儿有几个杯子？", scene=tea)[-1]
    assert "3" in reply.text or "三" in reply.text, reply.text
