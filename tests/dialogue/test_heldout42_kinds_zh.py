"""Kinds of heldout42's Chinese failures (a very polite, Fujian-flavoured speaker at a gift-shop
counter and a tea tray), on tables of our own:

- gift-shop things on an English-valued map found and named by their common Chinese words
  (钥匙扣 keychain, 雪花球 snowglobe, 纪念章 medallion, 雕像 statuette), never left in English;
- 不知道 before what the sentence asks (不知道桌上有几个杯子咧？) is "I wonder", no "no";
- 几个 in a request asked with 吗 (可以帮我拿几个杯子放进碗里吗？) is "a few", no question;
- Minnan 卡 before a size or place is 较 (卡大的那个: the bigger one); 卡车 stays a truck;
- an A-not-A frame (会不会太麻烦你…, 方不方便…) asks whether, and negates nothing after it.
"""

from __future__ import annotations

import re

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A gift counter of our own, English-valued: keychains red 1, silver 2, blue 3 (left to
#: right); a white snowglobe 4, a yellow medallion 5, a grey statuette 6; a brown basket (20)
#: and a black tray (21).
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="keychain" color="red" shape="box" x="0.30" y="0.20" z="0.66" size="0.07"/>
  <object id="2" name="keychain" color="silver" shape="box" x="0.30" y="0.05" z="0.66" size="0.07"/>
  <object id="3" name="keychain" color="blue" shape="box" x="0.30" y="-0.10" z="0.66" size="0.07"/>
  <object id="4" name="snowglobe" color="white" shape="sphere" x="0.50" y="0.15" z="0.68" size="0.10"/>
  <object id="5" name="medallion" color="yellow" shape="cylinder" x="0.50" y="-0.05" z="0.65" size="0.06"/>
  <object id="6" name="statuette" color="grey" shape="cylinder" x="0.50" y="-0.25" z="0.72" size="0.18"/>
  <object id="20" name="basket" color="brown" shape="box" x="0.35" y="-0.50" z="0.65" size="0.26"/>
  <object id="21" name="tray" color="black" shape="box" x="0.75" y="0.50" z="0.65" size="0.30"/>
</semantic_map>
"""  # fmt: skip
BASKET, TRAY = 20, 21

#: A Chinese-valued tea table: white cups 1, 2 and a red cup 3; a big green jar 4 and a small
#: green jar 5; a yellow toy truck 6; a white bowl (20, front right) and a brown box (21, back
#: left).
_TEA = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="白色" shape="圆柱体" x="0.30" y="0.25" z="0.67" size="0.08"/>
  <object id="2" name="杯子" color="白色" shape="圆柱体" x="0.30" y="0.05" z="0.67" size="0.08"/>
  <object id="3" name="杯子" color="红色" shape="圆柱体" x="0.30" y="-0.15" z="0.67" size="0.08"/>
  <object id="4" name="罐子" color="绿色" shape="圆柱体" x="0.50" y="0.20" z="0.70" size="0.12"/>
  <object id="5" name="罐子" color="绿色" shape="圆柱体" x="0.50" y="0.00" z="0.68" size="0.07"/>
  <object id="6" name="卡车" color="黄色" shape="长方体" x="0.50" y="-0.20" z="0.67" size="0.15"/>
  <object id="20" name="碗" color="白色" shape="圆柱体" x="0.35" y="-0.50" z="0.65" size="0.20"/>
  <object id="21" name="盒子" color="棕色" shape="长方体" x="0.75" y="0.50" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
BOWL, BOX = 20, 21


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.fixture(scope="module")
def tea() -> SemanticMap:
    return parse_map(_TEA)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("那个蓝色的钥匙扣，可以麻烦你放进篮子里吗？", {3}, BASKET),
        ("银色的钥匙圈放到托盘里", {2}, TRAY),
        ("雪花球放进篮子里", {4}, BASKET),
        ("把纪念章放到托盘里", {5}, TRAY),
        ("灰色的雕像放进篮子里", {6}, BASKET),
    ],
)
def test_gift_words_find_the_things(
    session_zh: SessionFactory, counter: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=counter), moved, to)


def test_the_robot_names_gift_things_in_chinese(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    (listing,) = talk(session_zh, "桌上有什么？", scene=counter)
    assert listing.act == "inform", listing.text
    for word in ("钥匙扣", "雪花球", "纪念章", "雕像"):
        assert word in listing.text, listing.text
    assert not re.search("[a-z]", listing.text), listing.text  # no English name left


@pytest.mark.parametrize(
    ("say", "answer"),
    [
        ("不知道桌上现在有几个杯子咧？", {"count": 3}),
        ("不知道绿色的罐子有几个咧？", {"count": 2}),
        ("不晓得桌上有什么红色的东西？", {"objects": [3]}),
    ],
)
def test_wondering_asks(
    session_zh: SessionFactory, tea: SemanticMap, say: str, answer: dict[str, object]
) -> None:
    (reply,) = talk(session_zh, say, scene=tea)
    assert reply.act == "inform", reply.text
    assert reply.answer == answer, reply.text


def test_wondering_before_a_request_asks_it(session_zh: SessionFactory, tea: SemanticMap) -> None:
    said = "不知道能不能帮我把红色的杯子放到碗里？"
    confirmed(talk(session_zh, said, scene=tea), {3}, BOWL)


def test_not_knowing_alone_asks_nothing(session_zh: SessionFactory, tea: SemanticMap) -> None:
    (reply,) = talk(session_zh, "我不知道。", scene=tea)
    assert reply.act not in ("inform", "confirm"), reply.text


def test_a_few_in_a_request_asked_with_ma(session_zh: SessionFactory, tea: SemanticMap) -> None:
    replies = talk(session_zh, "歹势，可以帮我拿几个杯子放进碗里吗？", "两个白色的", scene=tea)
    assert replies[0].act == "ask" and "Obj_qty" in replies[0].slots, replies[0].text
    confirmed(replies, {1, 2}, BOWL)


def test_how_many_still_asked_with_you(session_zh: SessionFactory, tea: SemanticMap) -> None:
    (reply,) = talk(session_zh, "碗里有几个杯子吗？", scene=tea)
    assert reply.act == "inform" and reply.answer == {"count": 0}, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("那个卡大的罐子，就是绿色那两个里面卡大的，麻烦你放到盒子里。", {4}),
        ("卡小的罐子放进盒子里", {5}),
        ("卡车放进盒子里", {6}),
    ],
)
def test_minnan_ka_is_comparative(
    session_zh: SessionFactory, tea: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=tea), moved, BOX)


@pytest.mark.parametrize(
    "say",
    [
        "不好意思啦，那个大的罐子，会不会太麻烦你帮我放进盒子里？",
        "方不方便帮我把大的罐子放进盒子里？",
        "要不要把大的罐子放进盒子里？",
    ],
)
def test_a_not_a_negates_nothing(session_zh: SessionFactory, tea: SemanticMap, say: str) -> None:
    confirmed(talk(session_zh, say, scene=tea), {4}, BOX)


def test_a_denied_destination_stays_denied(session_zh: SessionFactory, tea: SemanticMap) -> None:
    (reply,) = talk(session_zh, "大的罐子不要放进盒子里，放到碗里", scene=tea)
    confirmed([reply], {4}, BOWL)
