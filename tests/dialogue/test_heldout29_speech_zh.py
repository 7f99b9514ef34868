"""More kinds of heldout29's Chinese failures (Beijing colloquial Mandarin, children and
fragments), on a hobby table of our own:

- 面 is the measure word of flat things (一面镜子, 几面, 那面): 有几面镜子 is a count question and
  一面 the answer to how many, never 一面 "one side";
- 金 alone is gold, as 银 is silver (那金的吧);
- 甭管啥颜色 / 不管什么颜色 is "whatever colour" (as 颜色无所谓), no question about what is there;
- a 'put it where' that trails off (搁……搁哪儿呢……) is the speaker wondering: a request whose
  destination is still open;
- a self-repair after a noun with 儿 (黄的大球儿……哎不对，红的大球儿) repairs the one thing;
- 麻利儿的 ("be quick") is a word of manner, no thing asked for.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: two silver mirrors (1 left, 2 right) and a gold one in the white tray; earrings gold 3 /
#: silver 4; balls big red 5, big yellow 6, small red 7; a brown bear 8, black pliers 9; a
#: white tray (20, left, holding the gold mirror 10) and a white bowl (21, right).
_HOBBY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="镜子" color="银色" shape="圆盘" x="0.32" y="0.20" z="0.64" size="0.10"/>
  <object id="2" name="镜子" color="银色" shape="圆盘" x="0.32" y="-0.20" z="0.64" size="0.10"/>
  <object id="3" name="耳环" color="金色" shape="圆环" x="0.45" y="0.15" z="0.64" size="0.03"/>
  <object id="4" name="耳环" color="银色" shape="圆环" x="0.45" y="-0.05" z="0.64" size="0.03"/>
  <object id="5" name="球" color="红色" shape="球体" x="0.58" y="0.20" z="0.68" size="0.12"/>
  <object id="6" name="球" color="黄色" shape="球体" x="0.58" y="0.00" z="0.68" size="0.12"/>
  <object id="7" name="球" color="红色" shape="球体" x="0.58" y="-0.20" z="0.66" size="0.07"/>
  <object id="8" name="小熊" color="棕色" shape="长方体" x="0.72" y="0.10" z="0.70" size="0.16"/>
  <object id="9" name="钳子" color="黑色" shape="长方体" x="0.72" y="-0.10" z="0.64" size="0.15"/>
  <object id="20" name="托盘" color="白色" shape="箱形" x="0.45" y="0.48" z="0.65" size="0.22"/>
  <object id="10" name="镜子" color="金色" shape="圆盘" x="0.45" y="0.48" z="0.67" size="0.08"/>
  <object id="21" name="碗" color="白色" shape="圆柱" x="0.45" y="-0.48" z="0.65" size="0.16"/>
</semantic_map>
"""
TRAY, BOWL = 20, 21


@pytest.fixture(scope="module")
def hobby() -> SemanticMap:
    return parse_map(_HOBBY)


@pytest.mark.parametrize(("ask", "count"), [("桌上有几面镜子？", 2), ("托盘里有几面镜子？", 1)])
def test_mian_counts_flat_things(
    session_zh: SessionFactory, hobby: SemanticMap, ask: str, count: int
) -> None:
    (reply,) = talk(session_zh, ask, scene=hobby)
    assert reply.act == "inform" and reply.answer == {"count": count}, reply.text


def test_yi_mian_answers_how_many(session_zh: SessionFactory, hobby: SemanticMap) -> None:
    *_, told = talk(session_zh, "镜子放到碗里", "两面。", scene=hobby)
    assert told.act == "confirm" and moves(told) == ({1, 2}, {BOWL}), told.text


def test_that_mirror_is_one(session_zh: SessionFactory, hobby: SemanticMap) -> None:
    *_, told = talk(session_zh, "那面镜子放到碗里", "最左边那面。", scene=hobby)
    assert told.act == "confirm" and moves(told) == ({1}, {BOWL}), told.text


def test_jin_alone_is_gold(session_zh: SessionFactory, hobby: SemanticMap) -> None:
    missing, told = talk(session_zh, "蓝耳环放到碗里。", "没蓝的？那金的吧。", scene=hobby)
    assert missing.act == "mismatch", missing.text
    assert told.act == "confirm" and moves(told) == ({3}, {BOWL}), told.text


@pytest.mark.parametrize(
    ("say", "answer", "objects", "to"),
    [
        ("那把钳子搁黑碗里。", "甭管啥颜色，就那个碗。", {9}, BOWL),
        ("那把钳子放到黑色的碗里。", "不管什么颜色，就那个碗。", {9}, BOWL),
        ("那个红的小熊搁托盘里。", "甭管啥颜色了，就那个小熊。", {8}, TRAY),
    ],
)
def test_whatever_colour_drops_the_colour(
    session_zh: SessionFactory,
    hobby: SemanticMap,
    say: str,
    answer: str,
    objects: set[int],
    to: int,
) -> None:
    missing, told = talk(session_zh, say, answer, scene=hobby)
    assert missing.act == "mismatch", missing.text
    assert told.act == "confirm" and moves(told) == (objects, {to}), told.text


def test_wondering_where_leaves_the_destination_open(
    session_zh: SessionFactory, hobby: SemanticMap
) -> None:
    asked, told = talk(session_zh, "那把钳子，搁……搁哪儿呢……", "搁碗里吧。", scene=hobby)
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert told.act == "confirm" and moves(told) == ({9}, {BOWL}), told.text


def test_asking_where_it_is_is_still_a_question(
    session_zh: SessionFactory, hobby: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "钳子搁哪儿呢？", scene=hobby)
    assert reply.act == "inform" and reply.answer == {"objects": [9]}, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "那个黄的大球儿……哎不对，红的大球儿，搁碗里。",
        "那个黄的大球儿，不对，红的大球儿，搁碗里。",
        "黄的大球儿，不对，红的大球，搁碗里。",
    ],
)
def test_a_repair_after_er_repairs_the_one_thing(
    session_zh: SessionFactory, hobby: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=hobby)
    assert reply.act == "confirm" and moves(reply) == ({5}, {BOWL}), reply.text


@pytest.mark.parametrize(
    "say", ["那个红的小球儿搁托盘里，麻利儿的。", "麻利的，把红的小球儿搁托盘里"]
)
def test_be_quick_is_no_thing(session_zh: SessionFactory, hobby: SemanticMap, say: str) -> None:
    (reply,) = talk(session_zh, say, scene=hobby)
    assert reply.act == "confirm" and moves(reply) == ({7}, {TRAY}), reply.text
