"""Shanxi (Jin, Taiyuan) flavoured Mandarin of an impatient, commanding user (issue 9;
heldout41): the Jin words read as the standard words they stand for (zh.json ``regional``),
never left unread or taken for a thing's name:

- 甚 什么, 咋 怎么, 哩 the particle 呢, 咧 the particle 了 (算咧 算了), 不咧 "no" correcting
  what was just said (不对);
- 夜来 "yesterday", 一满 "all", 兀个 那个, 圪瘩 a lump, a patch (兀一圪瘩 "that lot");
- 快些儿 "be quick" (courtesy of a hurried speaker), 改主意(了) "I changed my mind";
- the everyday Chinese words for the things an English-valued map names (电机 motor, 开关
  switch, 软糖 gummy, not the marshmallow, 华夫饼 waffle and 威化饼 wafer apart, 花泥 foam).

Scenes and sentences of our own.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, moves, talk

#: a noodle shop's prep table, Chinese-valued. Front row (x 0.35), left to right: steamed
#: buns big white 1 / small white 2, brown vinegar bottles 3, 4. Second row (x 0.50): jujubes
#: red 5 / red 6 / green 7, a silver spoon 8. Back: an orange tangerine 9. A basket on the
#: left (20) holding a white bun 10, a white box on the right (21), a yellow bowl at the back
#: (22).
_NOODLE_SHOP = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="馒头" color="白色" shape="球形" x="0.35" y="0.25" z="0.675" size="0.10"/>
  <object id="2" name="馒头" color="白色" shape="球形" x="0.35" y="0.10" z="0.66" size="0.07"/>
  <object id="3" name="醋瓶" color="棕色" shape="圆柱体" x="0.35" y="-0.05" z="0.685" size="0.12"/>
  <object id="4" name="醋瓶" color="棕色" shape="圆柱体" x="0.35" y="-0.20" z="0.685" size="0.12"/>
  <object id="5" name="枣" color="红色" shape="球形" x="0.50" y="0.20" z="0.645" size="0.04"/>
  <object id="6" name="枣" color="红色" shape="球形" x="0.50" y="0.05" z="0.645" size="0.04"/>
  <object id="7" name="枣" color="绿色" shape="球形" x="0.50" y="-0.10" z="0.645" size="0.04"/>
  <object id="8" name="勺子" color="银色" shape="长方体" x="0.50" y="-0.25" z="0.64" size="0.09"/>
  <object id="9" name="橘子" color="橙色" shape="球形" x="0.68" y="0.00" z="0.66" size="0.07"/>
  <object id="10" name="馒头" color="白色" shape="球形" x="0.42" y="0.48" z="0.66" size="0.07"/>
  <object id="20" name="篮子" color="棕色" shape="长方体" x="0.42" y="0.48" z="0.65" size="0.22"/>
  <object id="21" name="盒子" color="白色" shape="长方体" x="0.42" y="-0.48" z="0.65" size="0.22"/>
  <object id="22" name="碗" color="黄色" shape="圆柱体" x="0.82" y="0.00" z="0.65" size="0.20"/>
</semantic_map>
"""  # fmt: skip
BASKET, BOX, BOWL = 20, 21, 22


@pytest.fixture(scope="module")
def noodle_shop() -> SemanticMap:
    return parse_map(_NOODLE_SHOP)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("那个勺子放篮子里，快些儿。", {8}, BASKET),
        ("夜来剩的那个小馒头，搁碗里。", {2}, BOWL),
        ("第二排兀一圪瘩一满放碗里。", {5, 6, 7, 8}, BOWL),
        ("那个青枣撂篮子里。算咧，搁盒子里。", {7}, BOX),
    ],
)
def test_a_shanxi_request_is_read(
    session_zh: SessionFactory, noodle_shop: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=noodle_shop)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("say", "says"),
    [
        ("篮子里头有甚哩？", "馒头"),
        ("盒子里头有甚？", "没有"),
    ],
)
def test_a_shanxi_question_is_answered(
    session_zh: SessionFactory, noodle_shop: SemanticMap, say: str, says: str
) -> None:
    (reply,) = talk(session_zh, say, scene=noodle_shop)
    assert reply.act == "inform", reply.text
    assert says in reply.text, reply.text


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("枣，红的。", "一满。", "盒子。"), {5, 6}, BOX),
        (("醋瓶。", "俩都要。", "篮子。不咧，碗。"), {3, 4}, BOWL),
        (("那个大馒头放盒子里。", "不对", "不咧，额改主意咧，放碗里。"), {1}, BOWL),
    ],
)
def test_a_shanxi_answer_is_read(
    session_zh: SessionFactory,
    noodle_shop: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=noodle_shop), objects, to)


#: a repair bench beside a sweets tray, English-valued: silver motors big 1 / small 2,
#: switches red 3 / black 4, gummies green 5 / red 6, a white marshmallow 7, a brown waffle 8,
#: a pink wafer 9, green foam 10, an orange 11, a tangerine 12; a white box on the left (20),
#: a blue tray on the right (21).
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="motor" color="silver" shape="cylinder" x="0.35" y="0.25" z="0.67" size="0.09"/>
  <object id="2" name="motor" color="silver" shape="cylinder" x="0.35" y="0.10" z="0.655" size="0.06"/>
  <object id="3" name="switch" color="red" shape="box" x="0.35" y="-0.05" z="0.645" size="0.04"/>
  <object id="4" name="switch" color="black" shape="box" x="0.35" y="-0.20" z="0.645" size="0.04"/>
  <object id="5" name="gummy" color="green" shape="sphere" x="0.50" y="0.25" z="0.64" size="0.03"/>
  <object id="6" name="gummy" color="red" shape="sphere" x="0.50" y="0.10" z="0.64" size="0.03"/>
  <object id="7" name="marshmallow" color="white" shape="cylinder" x="0.50" y="-0.05" z="0.645" size="0.04"/>
  <object id="8" name="waffle" color="brown" shape="box" x="0.50" y="-0.20" z="0.64" size="0.10"/>
  <object id="9" name="wafer" color="pink" shape="box" x="0.65" y="0.20" z="0.64" size="0.08"/>
  <object id="10" name="foam" color="green" shape="box" x="0.65" y="0.05" z="0.66" size="0.10"/>
  <object id="11" name="orange" color="orange" shape="sphere" x="0.65" y="-0.10" z="0.665" size="0.08"/>
  <object id="12" name="tangerine" color="orange" shape="sphere" x="0.65" y="-0.25" z="0.66" size="0.06"/>
  <object id="20" name="box" color="white" shape="box" x="0.45" y="0.48" z="0.65" size="0.22"/>
  <object id="21" name="tray" color="blue" shape="box" x="0.45" y="-0.48" z="0.65" size="0.22"/>
</semantic_map>
"""  # fmt: skip
BENCH_BOX, BENCH_TRAY = 20, 21


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("那个小电机放托盘里", {2}, BENCH_TRAY),
        ("红色的软糖放盒子里", {6}, BENCH_BOX),
        ("华夫饼放托盘里", {8}, BENCH_TRAY),
        ("威化饼放盒子里", {9}, BENCH_BOX),
        ("那块花泥放盒子里", {10}, BENCH_BOX),
    ],
)
def test_everyday_chinese_names_find_english_valued_things(
    session_zh: SessionFactory, bench: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """电机 and 花泥 had been 'no such thing on the platform', 软糖 the marshmallow (a silent
    wrong action), 华夫饼 both the waffle and the wafer."""
    (reply,) = talk(session_zh, say, scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("say", "count", "says"),
    [("桌上有几个电机？", 2, "电机"), ("开关有几个？", 2, "开关"), ("软糖有几颗？", 2, "软糖")],
)
def test_replies_name_english_valued_things_as_chinese_does(
    session_zh: SessionFactory, bench: SemanticMap, say: str, count: int, says: str
) -> None:
    """Replies had said 发动机 'engine' for a motor and 交换机 'network switch' for a switch."""
    (reply,) = talk(session_zh, say, scene=bench)
    assert reply.answer == {"count": count}, reply.text
    assert says in reply.text and "交换机" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("那个红色的枣。", "咋还问？右边兀个！", "碗。"), {6}, BOWL),
        (("那个红色的枣。", "怎么又问呢？右边那个！", "碗。"), {6}, BOWL),
        (("甚也甭问，醋瓶一满撂到盒子里。",), {3, 4}, BOX),
    ],
)
def test_a_complaint_of_being_asked_asks_nothing(
    session_zh: SessionFactory,
    noodle_shop: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    """咋还问 'still asking?' and 甚也甭问 'ask nothing' are no questions about the table:
    read as 还问 and 什么也别问, they had been answered (盒子里什么也没有, the red ones listed)."""
    confirmed(talk(session_zh, *lines, scene=noodle_shop), objects, to)
