"""Putonghua typed with Cantonese words (issue 9): the register of Guangdong and Hong Kong,
read as the standard words it stands for (zh.json ``regional``, discourse.json's exclusions,
concepts.json's names), never dropped:

- demonstratives and places: 呢个 / 呢啲 (this, these), 入面 (inside), 上高 (on top),
  左手边 / 右手边, a container's 度 (篮度 'in the basket');
- aspect and particles: 晒 (all) after the verb, 放埋 (put away), 咗 (了), 除咗 (except);
- verbs and answers: 攞 (take), 得 / 得啦 / 啱 (OK, right), 冇呀 (no);
- Cantonese names: 蕉 (banana), 薯仔 (potato), 波 (ball), a bare 杯 (cup, no longer a measure
  word only);
- exclusion said in the register (除咗大嘅, 除咗红色嘅) leaves out what it names.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a fruit stall: a big and a small red apple and a green apple, three oranges, a banana, a
#: potato, a ball, a white cup; a lemon in a white bowl; a basket on the left (large y) and one on the
#: right, a tray at the back.
_STALL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.40" y="0.15" z="0.67" size="0.09"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.40" y="0.05" z="0.66" size="0.06"/>
  <object id="3" name="apple" color="green" shape="sphere" x="0.40" y="-0.05" z="0.66" size="0.06"/>
  <object id="4" name="orange" color="orange" shape="sphere" x="0.50" y="0.15" z="0.66" size="0.07"/>
  <object id="5" name="orange" color="orange" shape="sphere" x="0.50" y="0.05" z="0.66" size="0.07"/>
  <object id="6" name="orange" color="orange" shape="sphere" x="0.50" y="-0.05" z="0.66" size="0.07"/>
  <object id="7" name="banana" color="yellow" shape="box" x="0.35" y="-0.15" z="0.66" size="0.12"/>
  <object id="8" name="potato" color="brown" shape="sphere" x="0.55" y="-0.15" z="0.66" size="0.06"/>
  <object id="9" name="ball" color="blue" shape="sphere" x="0.30" y="0.00" z="0.66" size="0.06"/>
  <object id="10" name="lemon" color="yellow" shape="sphere" x="0.60" y="0.00" z="0.67" size="0.05"/>
  <object id="11" name="cup" color="white" shape="cylinder" x="0.70" y="0.20" z="0.67" size="0.08"/>
  <object id="20" name="bowl" color="white" shape="cylinder" x="0.60" y="0.00" z="0.65" size="0.14"/>
  <object id="21" name="basket" color="brown" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="22" name="basket" color="brown" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
  <object id="23" name="tray" color="white" shape="box" x="0.75" y="0.00" z="0.65" size="0.22"/>
</semantic_map>
"""
LEFT, RIGHT, TRAY = 21, 22, 23


@pytest.fixture(scope="module")
def stall() -> SemanticMap:
    return parse_map(_STALL)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("攞晒啲橙放埋入左手边嘅篮度", {4, 5, 6}, LEFT),
        ("除咗大嘅苹果，其他苹果放入右手边嘅篮", {2, 3}, RIGHT),
        ("啲苹果全部放入右手边嘅篮，除咗红色嘅", {3}, RIGHT),
        ("将个薯仔摆喺托盘上高", {8}, TRAY),
        ("唔该将只蕉放入右手边个篮入面", {7}, RIGHT),
        ("攞个波放喺托盘度先", {9}, TRAY),
    ],
)
def test_a_cantonese_request_is_read(
    session_zh: SessionFactory, stall: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=stall)
    assert moves(reply) == (objects, {to}), reply.text


def test_inside_a_container_is_asked_with_rumian(
    session_zh: SessionFactory, stall: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "碗入面有咩？", scene=stall)
    assert reply.act == "inform", reply.text
    assert "柠檬" in reply.text and "平台上" not in reply.text, reply.text


def test_a_bare_cup_is_a_cup(session_zh: SessionFactory, stall: SemanticMap) -> None:
    (reply,) = talk(session_zh, "嗰个杯係咩色嘅？", scene=stall)
    assert "白" in reply.text, reply.text


def test_this_basket_asks_which(session_zh: SessionFactory, stall: SemanticMap) -> None:
    (reply,) = talk(session_zh, "呢个篮入面有咩？", scene=stall)
    assert "左边" in reply.text and "右边" in reply.text, reply.text


@pytest.mark.parametrize("answer", ["得", "得啦", "得嘞", "啱"])
def test_ok_in_cantonese_confirms(
    session_zh: SessionFactory, stall: SemanticMap, answer: str
) -> None:
    asked, done = talk(session_zh, "拎个苹果放入托盘", answer, scene=stall)
    assert asked.act == "confirm", asked.text
    assert done.act != "confirm" and "还需要" not in done.text, done.text


def test_mou_answers_no(session_zh: SessionFactory, stall: SemanticMap) -> None:
    asked, answered = talk(session_zh, "拎个苹果放入托盘", "冇呀", scene=stall)
    assert asked.act == "confirm", asked.text
    assert "还需要" not in answered.text and not answered.intentions, answered.text


@pytest.mark.parametrize("where", ["喺边", "喺边度", "喺边度呀"])
def test_hai_bin_asks_where(session_zh: SessionFactory, stall: SemanticMap, where: str) -> None:
    """喺边 / 喺边度 (where): a question, never a request to move the thing."""
    (reply,) = talk(session_zh, f"个蕉{where}", scene=stall)
    assert reply.act == "inform" and not reply.intentions, reply.text
    assert reply.answer == {"objects": [7]}, reply.text


def test_a_where_question_corrected_stays_a_question(
    session_zh: SessionFactory, stall: SemanticMap
) -> None:
    """黄色薯仔喺边 with no yellow potato, then 棕色嘅: where the brown one is, not
    where to put it."""
    absent, answered = talk(session_zh, "黄色薯仔喺边", "棕色嘅，唔好意思", scene=stall)
    assert absent.act == "mismatch", absent.text
    assert answered.act == "inform" and answered.answer == {"objects": [8]}, answered.text


#: a dim-sum counter (Chinese-valued): two 烧卖, a 萝卜糕, a 春卷; a bowl at the back, a tray
#: in front
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="烧卖" color="黄色" shape="圆柱体" x="0.32" y="0.20" z="0.65" size="0.05"/>
  <object id="2" name="烧卖" color="黄色" shape="圆柱体" x="0.32" y="0.04" z="0.65" size="0.05"/>
  <object id="3" name="萝卜糕" color="白色" shape="长方体" x="0.47" y="-0.12" z="0.67" size="0.09"/>
  <object id="4" name="春卷" color="棕色" shape="圆柱体" x="0.58" y="0.10" z="0.68" size="0.11"/>
  <object id="5" name="碗" color="白色" shape="圆柱体" x="0.78" y="0.42" z="0.65" size="0.22"/>
  <object id="6" name="托盘" color="红色" shape="长方体" x="0.34" y="-0.52" z="0.65" size="0.30"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("碟萝卜糕放入个碗", {3}, 5),  # 碟 'the plate of', not a plate to put it on
        ("一碟萝卜糕放入托盘", {3}, 6),
        ("唔该，笼烧卖全部放入托盘", {1, 2}, 6),  # 笼 'the steamer of'
    ],
)
def test_a_vessel_opening_the_phrase_counts_what_follows(
    session_zh: SessionFactory, counter: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize("say", ["个叉烧包放入托盘", "菠萝包放入个碗", "碟肠粉放入托盘"])
def test_an_absent_food_before_the_verb_is_the_object(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    """叉烧包 / 菠萝包 (buns; 包 read by its head as 'bag', a container) before 放入 and a
    container: the thing to move, which is not here; not a second destination."""
    absent, answered = talk(session_zh, say, "冇呀？咁拎春卷啦", scene=counter)
    assert absent.act == "mismatch" and "Obj_name" in absent.slots, absent.text
    assert moves(answered) == ({4}, {6 if "托盘" in say else 5}), answered.text


@pytest.mark.parametrize("answer", ["冇呀", "不要了", "冇就算啦", "算了"])
def test_no_after_there_is_none_calls_the_task_off(
    session_zh: SessionFactory, counter: SemanticMap, answer: str
) -> None:
    """平台上没有肠粉 — 冇呀 / 不要了 ('no, then none'): the request is dropped, not asked
    again (对不起，我还需要知道这个)."""
    absent, answered = talk(session_zh, "肠粉放入托盘", answer, scene=counter)
    assert absent.act == "mismatch", absent.text
    assert not answered.intentions and "还需要" not in answered.text, answered.text
    assert answered.act == "ask" and "Obj_name" in answered.slots, answered.text
    (again,) = talk(session_zh, "春卷放入托盘", scene=counter)
    assert moves(again) == ({4}, {6}), again.text


@pytest.mark.parametrize("answer", ["不要了", "算了"])
def test_no_while_asked_how_many_calls_the_task_off(
    session_zh: SessionFactory, counter: SemanticMap, answer: str
) -> None:
    asked, answered = talk(session_zh, "烧卖放入托盘", answer, scene=counter)
    assert asked.act == "ask" and "Obj_qty" in asked.slots, asked.text
    assert not answered.intentions and "还需要" not in answered.text, answered.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("啲橙放入左手边嘅篮", {4, 5, 6}, LEFT),  # 啲 + noun: "the oranges", all of them
        ("唔该，啲红色苹果放入托盘", {1, 2}, TRAY),
        ("将啲苹果放入右手边个篮", {1, 2, 3}, RIGHT),
    ],
)
def test_di_opening_a_phrase_is_all_of_them(
    session_zh: SessionFactory, stall: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=stall)
    assert moves(reply) == (objects, {to}), reply.text


def test_di_after_an_adjective_is_still_a_bit(
    session_zh: SessionFactory, stall: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "大啲嘅苹果放入托盘", scene=stall)
    assert moves(reply) == ({1}, {TRAY}), reply.text


@pytest.mark.parametrize("answer", ["得一只咩？咁就嗰只啦", "得一只咩？得，就佢啦"])
def test_me_after_a_count_asks_only_that_many(
    session_zh: SessionFactory, stall: SemanticMap, answer: str
) -> None:
    """两只蕉 with one banana — 得一只咩？('only one?', 咩 a question particle after a count,
    not 'what'), then that one: the banana, not a list of what there is."""
    short, answered = talk(session_zh, "两只蕉放入托盘", answer, scene=stall)
    assert short.act == "mismatch" and "Obj_qty" in short.slots, short.text
    assert moves(answered) == ({7}, {TRAY}), answered.text


@pytest.mark.parametrize(
    ("say", "objects"), [("最近你嗰粒烧卖放入托盘", {2}), ("最远你嗰粒烧卖放入托盘", {1})]
)
def test_nearest_you_in_cantonese_order(
    session_zh: SessionFactory, counter: SemanticMap, say: str, objects: set[int]
) -> None:
    """最近你 / 最远你 ('nearest you', 离你最近 in Cantonese order): the one nearest the robot
    (or farthest), not a question which one."""
    (reply,) = talk(session_zh, say, scene=counter)
    assert moves(reply) == (objects, {6}), reply.text
