"""Putonghua typed with Shanghainese (Wu) words (issue 9): the register of Shanghai and the
Yangtze delta, read as the standard words it stands for (zh.json ``regional``, concepts.json's
names), in the dialogue's markers too (``Language.standard``: 除脱 excludes as 除了 does, 搭
joins as 和 does, 覅了 calls a task off as 不要了 does), never dropped:

- people and pointing: 侬 (you), 阿拉 (we), 伊 (it), 搿只 / 迭只 / 哀只 (this), 伊只 / 埃只
  (that), 阿里 (which, where);
- particles: 伐 (吗), 额 / 个 (的), 哉 (了);
- negation and answers: 勿 / 弗 (不), 覅 (不要), 呒没 (没有), 好个 / 对个 / 是个 (yes),
  勿对 / 弗对 (no), 覅了 (no more);
- places and sizes: 辣 / 辣辣 (在), 里厢 / 里向 (里面), 高头, 当中 (the middle one), 老大 /
  交关 (very), 篮头 (a basket);
- all: 侪 (都), 统统; a verb: 掼 (扔);
- questions: 啥 / 啥个 / 啥物事 (what), 啥地方 (where), 几化 (how many), 看到…伐 (is there);
- exclusion said before or after (除脱大个, 大个覅拿) leaves out what it names.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a kitchen table: a big and a small red apple, a small green apple (left to right), two
#: oranges, a banana, a white cup at the back and a blue one at the front; a lemon in a white
#: bowl; a basket on the left (large y), one on the right and a red box at the back.
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.40" y="0.15" z="0.67" size="0.09"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.40" y="0.05" z="0.66" size="0.06"/>
  <object id="3" name="apple" color="green" shape="sphere" x="0.40" y="-0.05" z="0.66" size="0.06"/>
  <object id="4" name="orange" color="orange" shape="sphere" x="0.50" y="0.15" z="0.66" size="0.07"/>
  <object id="5" name="orange" color="orange" shape="sphere" x="0.50" y="0.05" z="0.66" size="0.07"/>
  <object id="6" name="banana" color="yellow" shape="box" x="0.35" y="-0.15" z="0.66" size="0.12"/>
  <object id="7" name="cup" color="white" shape="cylinder" x="0.60" y="0.20" z="0.67" size="0.08"/>
  <object id="8" name="cup" color="blue" shape="cylinder" x="0.30" y="-0.20" z="0.67" size="0.08"/>
  <object id="9" name="lemon" color="yellow" shape="sphere" x="0.60" y="0.00" z="0.67" size="0.05"/>
  <object id="20" name="bowl" color="white" shape="cylinder" x="0.60" y="0.00" z="0.65" size="0.14"/>
  <object id="21" name="basket" color="brown" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="22" name="basket" color="brown" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
  <object id="23" name="box" color="red" shape="box" x="0.75" y="0.00" z="0.65" size="0.22"/>
</semantic_map>
"""
LEFT, RIGHT, BOX = 21, 22, 23


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("侬帮我拿两只橘子摆到右手边篮头里，谢谢侬", {4, 5}, RIGHT),
        ("拿大个红苹果摆辣左边个篮头里", {1}, LEFT),
        ("迭只香蕉摆辣盒子里", {6}, BOX),
        ("哀只香蕉摆到盒子里厢", {6}, BOX),
        ("阿拉要大个红额苹果，摆到盒子里", {1}, BOX),
        ("拿当中个苹果摆到盒子里", {2}, BOX),
        ("拿当中只苹果摆到盒子里", {2}, BOX),
        ("拿老大个苹果摆到盒子里", {1}, BOX),
        ("大个红苹果搭香蕉统统摆到盒子里", {1, 6}, BOX),
        ("拿大个红苹果搭蓝个杯子摆到右边篮头里", {1, 8}, RIGHT),
        ("红苹果侪摆到盒子里", {1, 2}, BOX),
        ("把香蕉掼到盒子里", {6}, BOX),
    ],
)
def test_a_wu_request_is_read(
    session_zh: SessionFactory, table: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=table)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text
    assert "厢" not in reply.text, reply.text  # 里厢 is 里面, no container named 厢


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("苹果统统摆到右边篮头里，除脱绿个", {1, 2}, RIGHT),
        ("除脱大个苹果，其他苹果摆到左边篮头里", {2, 3}, LEFT),
        ("拿苹果摆到盒子里，大个覅拿", {2, 3}, BOX),
        ("苹果统统摆到盒子里，绿个勿要摆", {1, 2}, BOX),
        ("覅拿大个，拿小个红苹果摆到盒子里", {2}, BOX),
        ("除脱香蕉，其他物事统统摆到盒子里", {1, 2, 3, 4, 5, 7, 8}, BOX),
        ("苹果侪摆到左边篮头里，除脱绿个", {1, 2}, LEFT),
    ],
)
def test_what_wu_leaves_out_is_not_moved(
    session_zh: SessionFactory, table: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=table)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("ask", "count"),
    [("侬看到红苹果伐？", 2), ("侬看得到西瓜伐？", 0), ("有几化苹果？", 3), ("苹果有几化？", 3)],
)
def test_a_wu_question_is_counted(
    session_zh: SessionFactory, table: SemanticMap, ask: str, count: int
) -> None:
    (reply,) = talk(session_zh, ask, scene=table)
    assert reply.act == "inform" and reply.answer == {"count": count}, reply.text


def test_what_is_inside_is_asked_with_lixiang(
    session_zh: SessionFactory, table: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "碗里厢有啥物事？", scene=table)
    assert reply.answer == {"objects": [9]}, reply.text


def test_where_is_asked_with_la(session_zh: SessionFactory, table: SemanticMap) -> None:
    (reply,) = talk(session_zh, "香蕉辣辣啥地方？", scene=table)
    assert reply.act == "inform" and "0.35" in reply.text, reply.text


@pytest.mark.parametrize("answer", ["好个", "对个", "是个", "可以个"])
def test_ok_in_wu_confirms(session_zh: SessionFactory, table: SemanticMap, answer: str) -> None:
    asked, done = talk(session_zh, "拿香蕉摆到盒子里", answer, scene=table)
    assert asked.act == "confirm", asked.text
    assert done.act == "execute", done.text


@pytest.mark.parametrize("answer", ["勿对", "弗对", "勿要"])
def test_no_in_wu_asks_what_to_change(
    session_zh: SessionFactory, table: SemanticMap, answer: str
) -> None:
    asked, answered = talk(session_zh, "拿香蕉摆到盒子里", answer, scene=table)
    assert asked.act == "confirm", asked.text
    assert answered.act == "ask" and not answered.intentions, answered.text


@pytest.mark.parametrize("request_", ["拿香蕉摆到盒子里", "拿红苹果摆到盒子里"])
def test_no_more_calls_the_task_off(
    session_zh: SessionFactory, table: SemanticMap, request_: str
) -> None:
    """覅了 (不要了) while the robot confirms, or asks how many, calls the task off."""
    _, answered, after = talk(session_zh, request_, "覅了", "是个", scene=table)
    assert not answered.intentions and answered.act == "ask", answered.text
    assert "Obj_qty" not in answered.slots, answered.text  # not asked again how many
    assert after.act != "execute", after.text


def test_a_wu_correction_replaces(session_zh: SessionFactory, table: SemanticMap) -> None:
    _, fixed = talk(session_zh, "拿大个红苹果摆到左边篮头里", "勿是搿只，要小个", scene=table)
    assert fixed.act == "confirm" and moves(fixed) == ({2}, {LEFT}), fixed.text


def test_that_big_one_answers_which(session_zh: SessionFactory, table: SemanticMap) -> None:
    _, chosen = talk(session_zh, "拿红苹果摆到左边篮头", "伊只大个", scene=table)
    assert chosen.act == "confirm" and moves(chosen) == ({1}, {LEFT}), chosen.text


@pytest.mark.parametrize("ask", ["伊摆到阿里搭了？", "侬摆辣啥地方了？", "侬刚刚做了啥？"])
def test_what_was_done_is_asked_in_wu(
    session_zh: SessionFactory, table: SemanticMap, ask: str
) -> None:
    *_, told = talk(session_zh, "拿香蕉摆到盒子里", "是个", ask, scene=table)
    assert told.act == "inform" and told.answer == {"objects": [6]}, told.text


def test_put_back_in_wu(session_zh: SessionFactory, table: SemanticMap) -> None:
    *_, back = talk(session_zh, "拿香蕉摆到盒子里", "是个", "摆转去", scene=table)
    assert back.act == "confirm", back.text
    assert [(i.act, i.objects) for i in back.intentions] == [("return", (6,))], back.text


@pytest.mark.parametrize(
    ("say", "word"),
    [("要末拿香蕉要末拿苹果", "要么"), ("有几只苹果勿辣左边？", "不")],
)
def test_a_meaning_word_not_acted_on_is_said_back(
    session_zh: SessionFactory, table: SemanticMap, say: str, word: str
) -> None:
    (reply,) = talk(session_zh, say, scene=table)
    assert f"“{word}”" in reply.text and not reply.intentions, reply.text


#: a vegetable stall: a pear, a potato, an eggplant, a peanut and a tomato; a brown basket on
#: the left, a white box on the right.
_STALL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pear" color="yellow" shape="sphere" x="0.40" y="0.15" z="0.67" size="0.09"/>
  <object id="2" name="potato" color="brown" shape="sphere" x="0.40" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="eggplant" color="purple" shape="box" x="0.40" y="-0.15" z="0.66" size="0.15"/>
  <object id="4" name="peanut" color="beige" shape="sphere" x="0.55" y="0.10" z="0.66" size="0.03"/>
  <object id="5" name="tomato" color="red" shape="sphere" x="0.55" y="-0.10" z="0.66" size="0.07"/>
  <object id="21" name="basket" color="brown" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="22" name="box" color="white" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("洋山芋摆到盒子里", {2}, 22),
        ("落苏摆辣咖啡色个篮头里", {3}, 21),
        ("拿紫个物事摆到盒子里", {3}, 22),
    ],
)
def test_shanghai_names_are_read(
    say: str, objects: set[int], to: int, session_zh: SessionFactory
) -> None:
    (reply,) = talk(session_zh, say, scene=parse_map(_STALL))
    assert reply.act == "confirm" and moves(reply) == (objects, {to}), reply.text


def test_a_shanghai_pear_is_seen(session_zh: SessionFactory) -> None:
    (reply,) = talk(session_zh, "侬看到生梨伐？", scene=parse_map(_STALL))
    assert reply.act == "inform" and reply.answer == {"count": 1}, reply.text


def test_both_answer_how_many_with_zai(session_zh: SessionFactory, table: SemanticMap) -> None:
    _, both = talk(session_zh, "拿红苹果摆到盒子里", "两只侪要", scene=table)
    assert both.act == "confirm" and moves(both) == ({1, 2}, {BOX}), both.text
