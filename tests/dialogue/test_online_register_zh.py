"""Putonghua typed on a phone in young people's online register (issue 9): its words read as
the standard words they stand for (zh.json ``online``), never dropped and never said back:

- 滴 (and 哒) for 的 right after a colour, size or place, glued to it by jieba or not
  (大滴红橡皮, 小滴, 绿滴, 右边滴盒子, 离你最近滴), but not where it starts a word (红滴管 is
  the red dropper);
- 木有 没有, 肿么 怎么, 酱紫 这样 ("then"), 东东 东西, 好滴 好的: an echo of the robot's "there
  is none" and a substitute (木有紫的？那就绿滴吧) take the substitute;
- an exclusion said with 滴 (除了红滴 其他橡皮) leaves out what it names;
- laughter and praise (hhh, 哈哈哈, nb, yyds) are fillers, never said back.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a stationery desk (Chinese-valued): 橡皮 big red 1 (left), small red 2, small blue 3 and
#: big green 4 (right) in a row at the front; 铅笔 yellow 5 and green 6 behind them; a red 滴管
#: 7; a 盒子 on the left (8) and one on the right (9), a grey 托盘 at the back (10) holding a
#: yellow 铅笔 (11).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="橡皮" color="红色" shape="长方体" x="0.32" y="0.22" z="0.66" size="0.08"/>
  <object id="2" name="橡皮" color="红色" shape="长方体" x="0.32" y="0.08" z="0.66" size="0.04"/>
  <object id="3" name="橡皮" color="蓝色" shape="长方体" x="0.32" y="-0.06" z="0.66" size="0.04"/>
  <object id="4" name="橡皮" color="绿色" shape="长方体" x="0.32" y="-0.20" z="0.66" size="0.08"/>
  <object id="5" name="铅笔" color="黄色" shape="圆柱体" x="0.48" y="0.15" z="0.66" size="0.16"/>
  <object id="6" name="铅笔" color="绿色" shape="圆柱体" x="0.48" y="-0.10" z="0.66" size="0.16"/>
  <object id="7" name="滴管" color="红色" shape="圆柱体" x="0.55" y="0.02" z="0.66" size="0.10"/>
  <object id="8" name="盒子" color="白色" shape="长方体" x="0.40" y="0.50" z="0.65" size="0.24"/>
  <object id="9" name="盒子" color="白色" shape="长方体" x="0.40" y="-0.50" z="0.65" size="0.24"/>
  <object id="10" name="托盘" color="灰色" shape="长方体" x="0.75" y="0.00" z="0.65" size="0.28"/>
  <object id="11" name="铅笔" color="黄色" shape="圆柱体" x="0.75" y="0.02" z="0.66" size="0.16"/>
</semantic_map>
"""
LEFT, RIGHT, TRAY = 8, 9, 10


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("把那个大滴红橡皮放右边滴盒子里", {1}, RIGHT),
        ("那个小滴蓝橡皮放托盘哈", {3}, TRAY),
        ("绿色滴铅笔放左边滴盒子 谢啦", {6}, LEFT),
        ("离你最近滴那个绿橡皮放托盘", {4}, TRAY),
        ("把红滴管放左边盒子", {7}, LEFT),  # 滴管 is the dropper, not 红的管
        ("除了红滴 其他橡皮都放托盘里", {3, 4}, TRAY),
        ("除了绿滴，别的橡皮都放右边盒子", {1, 2, 3}, RIGHT),
    ],
)
def test_di_after_an_attribute_is_de(
    session_zh: SessionFactory, desk: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=desk)
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(("answer", "chosen"), [("小滴", 2), ("大滴那个", 1), ("左边滴", 1)])
def test_an_answer_with_di_chooses(
    session_zh: SessionFactory, desk: SemanticMap, answer: str, chosen: int
) -> None:
    asked, answered = talk(session_zh, "那个红橡皮放托盘", answer, scene=desk)
    assert asked.act == "mismatch", asked.text
    assert moves(answered) == ({chosen}, {TRAY}), answered.text


@pytest.mark.parametrize(
    "answer", ["木有紫的啊？那就绿滴吧", "木有紫滴 那绿滴", "肿么木有紫的 那绿滴吧"]
)
def test_none_of_that_then_the_substitute(
    session_zh: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    """木有 is 没有: the robot's "there is no purple pencil" said back, then the green one."""
    absent, answered = talk(session_zh, "那个紫色滴铅笔放托盘", answer, scene=desk)
    assert absent.act == "mismatch" and "Obj_color" in absent.slots, absent.text
    assert moves(answered) == ({6}, {TRAY}), answered.text


@pytest.mark.parametrize("answer", ["木有碗啊 酱紫 放托盘吧", "木有碗 那放托盘"])
def test_no_such_container_then_another(
    session_zh: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    absent, answered = talk(session_zh, "那个蓝橡皮放碗里", answer, scene=desk)
    assert absent.act == "mismatch" and "Des_name" in absent.slots, absent.text
    assert moves(answered) == ({3}, {TRAY}), answered.text


def test_haodi_confirms(session_zh: SessionFactory, desk: SemanticMap) -> None:
    asked, done = talk(session_zh, "那个蓝橡皮放托盘", "好滴", scene=desk)
    assert asked.act == "confirm", asked.text
    assert done.act == "execute", done.text


def test_dongdong_asks_what(session_zh: SessionFactory, desk: SemanticMap) -> None:
    (reply,) = talk(session_zh, "托盘里有啥东东", scene=desk)
    assert reply.act == "inform" and reply.answer == {"objects": [11]}, reply.text


@pytest.mark.parametrize("answer", ["hhh 好滴", "哈哈哈 好的", "嘻嘻 是滴 么么哒", "好 yyds"])
def test_laughter_and_praise_are_fillers(
    session_zh: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    """hhh / 哈哈哈 said with a yes: the yes confirms, the laughter is no word to say back."""
    asked, done = talk(session_zh, "那个蓝橡皮放托盘", answer, scene=desk)
    assert asked.act == "confirm", asked.text
    assert done.act == "execute", done.text
