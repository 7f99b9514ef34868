"""Putonghua said quickly with Wuhan words (issue 9): the register of Wuhan and the middle
Yangtze, read as the standard words it stands for (zh.json ``regional``), never left unread:

- the all-purpose verb 搞 (弄: 搞到盒子里 "put it in the box", 搞走 / 搞开 "take it away",
  搞错了 "got it wrong"), 克 for 去 (搞到篮子里克), 搞快点 (快点);
- negation: 冇 / 冇得 (没有), 冇熟 (没熟: unripe, green), 莫 (别);
- particles and degree: 撒 (嘛), 咯, 蛮 (很), 一哈 (一下);
- questions: 么事 (什么), 么样 (怎么样).
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a noodle stall's side table: a big and a small red pepper, a green pepper (left to right),
#: a green and a yellow lemon, a white cup; a spoon in a red bowl at the back; a basket on the
#: left (large y), a white box on the right.
_STALL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="辣椒" color="红色" shape="box" x="0.40" y="0.15" z="0.67" size="0.12"/>
  <object id="2" name="辣椒" color="红色" shape="box" x="0.40" y="0.05" z="0.66" size="0.07"/>
  <object id="3" name="辣椒" color="绿色" shape="box" x="0.40" y="-0.05" z="0.66" size="0.07"/>
  <object id="4" name="柠檬" color="绿色" shape="sphere" x="0.50" y="0.10" z="0.66" size="0.06"/>
  <object id="5" name="柠檬" color="黄色" shape="sphere" x="0.50" y="-0.05" z="0.66" size="0.06"/>
  <object id="6" name="杯子" color="白色" shape="cylinder" x="0.30" y="-0.20" z="0.67" size="0.08"/>
  <object id="7" name="勺子" color="银色" shape="box" x="0.65" y="0.00" z="0.67" size="0.05"/>
  <object id="20" name="碗" color="红色" shape="cylinder" x="0.65" y="0.00" z="0.65" size="0.14"/>
  <object id="21" name="篮子" color="棕色" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="22" name="盒子" color="白色" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""
BOWL, BASKET, BOX = 20, 21, 22


@pytest.fixture(scope="module")
def stall() -> SemanticMap:
    return parse_map(_STALL)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("把那个杯子搞到盒子里", {6}, BOX),
        ("大的那个红辣椒搞到篮子里克", {1}, BASKET),
        ("红辣椒全部搞到右边的盒子里", {1, 2}, BOX),
        ("搞快点，那个杯子搞到篮子里", {6}, BASKET),
        ("冇熟的那个柠檬放盒子里", {4}, BOX),
        ("那个黄柠檬搞到篮子里，它蛮酸", {5}, BASKET),
    ],
)
def test_a_wuhan_request_is_read(
    session_zh: SessionFactory, stall: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=stall)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize("say", ["把杯子搞走", "杯子搞走"])
def test_gao_away_asks_where_to(session_zh: SessionFactory, stall: SemanticMap, say: str) -> None:
    asked, done = talk(session_zh, say, "篮子", scene=stall)
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert done.act == "confirm" and moves(done) == ({6}, {BASKET}), done.text


def test_a_bare_question_with_mashi_lists_what_is_inside(
    session_zh: SessionFactory, stall: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "碗里头有么事？", scene=stall)
    assert reply.act == "inform" and reply.answer == {"objects": [7]}, reply.text


#: a bicycle bench with English values: a red and a white reflector, a black tyre, a black
#: patch, a silver pump, a brown bunny; a black box on the right.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="reflector" color="red" shape="box" x="0.35" y="0.20" z="0.63" size="0.05"/>
  <object id="2" name="reflector" color="white" shape="box" x="0.35" y="0.05" z="0.63" size="0.05"/>
  <object id="3" name="tyre" color="black" shape="cylinder" x="0.50" y="0.20" z="0.66" size="0.20"/>
  <object id="4" name="patch" color="black" shape="box" x="0.50" y="0.00" z="0.63" size="0.04"/>
  <object id="5" name="pump" color="silver" shape="cylinder" x="0.60" y="-0.10" z="0.66" size="0.25"/>
  <object id="6" name="bunny" color="brown" shape="box" x="0.40" y="-0.20" z="0.66" size="0.10"/>
  <object id="20" name="box" color="black" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""


def test_a_tyre_patch_is_the_patch(session_zh: SessionFactory) -> None:
    """补胎片 (a tyre patch) is the patch, not the tyre its first character names."""
    (reply,) = talk(session_zh, "那个补胎片放盒子里", scene=parse_map(_BENCH))
    assert reply.act == "confirm" and moves(reply) == ({4}, {20}), reply.text


def test_a_reflector_said_alone_is_read(session_zh: SessionFactory) -> None:
    """红色的反光片 (a bare fragment): the reflector, asked where it goes."""
    asked, done = talk(session_zh, "红色的反光片", "盒子", scene=parse_map(_BENCH))
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert done.act == "confirm" and moves(done) == ({1}, {20}), done.text


def test_bench_things_are_said_in_chinese(session_zh: SessionFactory) -> None:
    (reply,) = talk(session_zh, "桌上有么事？", scene=parse_map(_BENCH))
    for word in ("反光片", "轮胎", "补丁", "打气筒", "兔子"):
        assert word in reply.text, reply.text


@pytest.mark.parametrize(
    "answer",
    [
        "三个？就两个撒，那两个",
        "三个？哦，有一个已经在碗里了，那就两个",
        "三个？冇得三个，两个",
        "三个？桌上就两个，那两个",
    ],
)
def test_a_miscount_fixed_aloud_says_the_count_last(
    session_zh: SessionFactory, stall: SemanticMap, answer: str
) -> None:
    """Told there are too few, the user echoes the wrong number, reasons aloud about what is
    there and says the count meant last: that count, not the thing said in the reason."""
    asked, fixed = talk(session_zh, "三个红辣椒放盒子里", answer, scene=stall)
    assert asked.act == "mismatch" and "Obj_qty" in asked.slots, asked.text
    assert fixed.act == "confirm" and moves(fixed) == ({1, 2}, {BOX}), fixed.text


@pytest.mark.parametrize(
    ("say", "answer", "objects"),
    [
        ("中间那个柠檬放盒子里", "两个哪有中间撒，左边那个", {4}),
        ("中间那个红辣椒放盒子里", "两个哪来的中间？右边那个", {2}),
    ],
)
def test_no_such_middle_then_the_choice(
    session_zh: SessionFactory, stall: SemanticMap, say: str, answer: str, objects: set[int]
) -> None:
    """两个哪有中间撒 ("of two, where's the middle?"): the user's objection to the robot's
    question, beside the answer after it, which is read on its own."""
    asked, done = talk(session_zh, say, answer, scene=stall)
    assert asked.act == "mismatch", asked.text
    assert done.act == "confirm" and moves(done) == (objects, {BOX}), done.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("那个黄柠檬放篮子里，那是我的中饭", {5}, BASKET),
        ("那个杯子搞到盒子里，盖子坏了", {6}, BOX),
        ("那个杯子放盒子里，线搞乱了", {6}, BOX),
    ],
)
def test_a_comment_beside_the_request_is_no_object(
    session_zh: SessionFactory, stall: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """那是我的中饭 ("that's my lunch"), 盖子坏了 ("the lid's broken"): what a thing the robot
    does not see is, or what happened to it, said beside the request, names no object."""
    (reply,) = talk(session_zh, say, scene=stall)
    assert reply.act == "confirm" and moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    "say",
    ["那个杯子放盒子里，黄柠檬也一样", "那个杯子放盒子里，黄柠檬跟刚才一样，也放盒子里"],
)
def test_one_more_thing_the_same_way(
    session_zh: SessionFactory, stall: SemanticMap, say: str
) -> None:
    """黄柠檬也一样 / 跟刚才一样 after a command: one more thing, put where the command says;
    刚才 ("just now") is no thing on the table."""
    (reply,) = talk(session_zh, say, scene=stall)
    assert reply.act == "confirm" and moves(reply) == ({5, 6}, {BOX}), reply.text
