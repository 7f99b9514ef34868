"""Putonghua said the Tianjin way (issue 9): chatty supervisors who joke about what they hand
over, read as the standard words they stand for (zh.json ``regional``), never left unread:

- 介 for 这 (介个, 介玩意儿), 倍儿 for 很, 甭 for 别 (别的甭动), 结了 "that's it", 别介 "no,
  don't" before a correction;
- a remark on the thing beside the request (介个倍儿好认 "this one's easy to spot", 倍儿脆,
  倍儿新鲜): a quality the robot does not see, said of nothing in the scene, is no object;
- a scene name inside another scene name (萝卜 beside 胡萝卜): the name said is its own thing;
- everyday Chinese words for English-valued things (角码 brackets, 插销 latches, 木销 dowels,
  酸黄瓜 pickles, 签子 skewers, 连体衣 onesies, 小鞋 booties, 包被 swaddles);
- careful supervisors who ask about the table before they command, in one utterance (桌上白萝卜
  有几个？行，全放托盘里; 是不是有个柠檬？有就搁托盘里), rule every container of a kind out
  (篮子都甭用, 哪个篮子都别搁), take back a container they ruled out, leave where for later
  (搁哪儿回头再说).
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a grocer's back table: two white radishes (big 1, small 2), an orange carrot (3), a green
#: cucumber (4), a yellow lemon (5); a basket on the left, a blue tray on the right.
_GROCER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="萝卜" color="白色" shape="box" x="0.40" y="0.20" z="0.68" size="0.14"/>
  <object id="2" name="萝卜" color="白色" shape="box" x="0.40" y="0.05" z="0.66" size="0.08"/>
  <object id="3" name="胡萝卜" color="橙色" shape="box" x="0.40" y="-0.10" z="0.66" size="0.08"/>
  <object id="4" name="黄瓜" color="绿色" shape="box" x="0.55" y="0.10" z="0.66" size="0.09"/>
  <object id="5" name="柠檬" color="黄色" shape="sphere" x="0.55" y="-0.10" z="0.66" size="0.06"/>
  <object id="20" name="篮子" color="棕色" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="21" name="托盘" color="蓝色" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""
BASKET, TRAY = 20, 21


@pytest.fixture(scope="module")
def grocer() -> SemanticMap:
    return parse_map(_GROCER)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("介小萝卜，搁托盘里", {2}, TRAY),
        ("那根黄瓜搁篮子里，介玩意儿倍儿脆", {4}, BASKET),
        ("柠檬搁托盘里，倍儿酸", {5}, TRAY),
        ("那个胡萝卜搁篮子里，倍儿新鲜的货", {3}, BASKET),
        ("就那根黄瓜，搁托盘里，别的您甭动", {4}, TRAY),
        ("那个柠檬搁篮子里，结了", {5}, BASKET),
        ("那根黄瓜搁篮子里……哎别介，搁托盘里", {4}, TRAY),
    ],
)
def test_a_tianjin_request_is_read(
    session_zh: SessionFactory, grocer: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=grocer)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_a_remark_of_a_size_is_no_remark(session_zh: SessionFactory, grocer: SemanticMap) -> None:
    """很大 says a size of the scene: it picks the big radish, not a remark to drop."""
    (reply,) = talk(session_zh, "萝卜搁篮子里，很大的那个", scene=grocer)
    assert reply.act == "confirm" and moves(reply) == ({1}, {BASKET}), reply.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("白萝卜都搁托盘里", {1, 2}, TRAY),
        ("小的那个萝卜搁篮子里", {2}, BASKET),
        ("萝卜全搁篮子里", {1, 2}, BASKET),
    ],
)
def test_a_name_inside_a_name_is_its_own_thing(
    session_zh: SessionFactory, grocer: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """萝卜 on a table with 胡萝卜 too is the radishes: the carrot only contains the word."""
    (reply,) = talk(session_zh, say, scene=grocer)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_a_name_inside_a_name_is_counted_alone(
    session_zh: SessionFactory, grocer: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "萝卜有几个？", scene=grocer)
    assert reply.act == "inform" and reply.answer == {"count": 2}, reply.text


#: a workshop and nursery table with English values: a big silver and a small black bracket,
#: a silver latch, two brown dowels, a green pickle, a silver skewer, a white onesie, a blue
#: bootie, a pink swaddle; a box on the right.
_MIXED = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="bracket" color="silver" shape="box" x="0.35" y="0.25" z="0.64" size="0.09"/>
  <object id="2" name="bracket" color="black" shape="box" x="0.35" y="0.10" z="0.63" size="0.05"/>
  <object id="3" name="latch" color="silver" shape="box" x="0.35" y="-0.05" z="0.63" size="0.05"/>
  <object id="4" name="dowel" color="brown" shape="cylinder" x="0.50" y="0.25" z="0.63" size="0.06"/>
  <object id="5" name="dowel" color="brown" shape="cylinder" x="0.50" y="0.10" z="0.63" size="0.06"/>
  <object id="6" name="pickle" color="green" shape="box" x="0.50" y="-0.05" z="0.64" size="0.07"/>
  <object id="7" name="skewer" color="silver" shape="box" x="0.50" y="-0.20" z="0.63" size="0.15"/>
  <object id="8" name="onesie" color="white" shape="box" x="0.62" y="0.20" z="0.64" size="0.18"/>
  <object id="9" name="bootie" color="blue" shape="box" x="0.62" y="0.00" z="0.64" size="0.07"/>
  <object id="10" name="swaddle" color="pink" shape="box" x="0.62" y="-0.20" z="0.64" size="0.20"/>
  <object id="20" name="box" color="black" shape="box" x="0.45" y="-0.50" z="0.65" size="0.22"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    ("say", "objects"),
    [
        ("那个大角码搁盒子里", {1}),
        ("把插销放到盒子里", {3}),
        ("两根木销都放盒子里", {4, 5}),
        ("那根酸黄瓜放盒子里", {6}),
        ("那根签子放盒子里", {7}),
        ("连体衣放盒子里", {8}),
        ("那只蓝小鞋搁盒子里", {9}),
        ("包被放到盒子里", {10}),
    ],
)
def test_everyday_words_name_english_valued_things(
    session_zh: SessionFactory, say: str, objects: set[int]
) -> None:
    (reply,) = talk(session_zh, say, scene=parse_map(_MIXED))
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {20}), reply.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("桌上白萝卜有几个？行，全放托盘里", {1, 2}, TRAY),
        ("萝卜一共几个？俩？那俩都搁篮子里", {1, 2}, BASKET),
        ("我看看，桌上有几个萝卜？甭管几个，都给我搁托盘里", {1, 2}, TRAY),
        ("白萝卜有几个？甭数了，全搁篮子里", {1, 2}, BASKET),
    ],
)
def test_a_count_asked_then_a_request_is_the_request(
    session_zh: SessionFactory, grocer: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """A question about how many, then a request that points back at them (全, 那俩): the user
    does not wait for the count; the question's things are the request's object."""
    (reply,) = talk(session_zh, say, scene=grocer)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("篮子都甭用，那个柠檬搁托盘里", {5}, TRAY),
        ("哪个篮子都别搁，黄瓜放托盘里", {4}, TRAY),
        ("萝卜都搁托盘里，一个甭留", {1, 2}, TRAY),
    ],
)
def test_neither_and_none_left(
    session_zh: SessionFactory, grocer: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """X都甭用 / 哪个X都别搁 rules every X out as the destination; 一个甭留 is all of them."""
    (reply,) = talk(session_zh, say, scene=grocer)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_a_container_ruled_out_then_asked_for_is_wanted(
    session_zh: SessionFactory, grocer: SemanticMap
) -> None:
    """不是蓝托盘，是红托盘 on a table with only the blue one: told there is no red tray, the
    user takes the blue one after all; the one ruled out before is the one asked for now."""
    asked, done = talk(
        session_zh, "不是蓝托盘，是红托盘，把柠檬搁红托盘里", "哦，没红的，就蓝的吧", scene=grocer
    )
    assert asked.act == "mismatch", asked.text
    assert done.act == "confirm" and moves(done) == ({5}, {TRAY}), done.text


@pytest.mark.parametrize(("say", "count"), [("萝卜桌上有几个？", 2), ("白萝卜台子上有几个", 2)])
def test_things_said_before_the_table_are_counted(
    session_zh: SessionFactory, grocer: SemanticMap, say: str, count: int
) -> None:
    """萝卜桌上有几个 (the radishes, on the table: how many?) counts the radishes; the thing
    and the table said one after the other are no compound ("the radish table")."""
    (reply,) = talk(session_zh, say, scene=grocer)
    assert reply.act == "inform" and reply.answer == {"count": count}, reply.text


def test_is_there_then_if_so_put_it(session_zh: SessionFactory, grocer: SemanticMap) -> None:
    """桌上是不是有个柠檬？有就搁托盘里: asked whether there is one, then told what to do if
    so; 是不是有 asks as 有没有 does."""
    (reply,) = talk(session_zh, "桌上是不是有个柠檬？有就搁托盘里", scene=grocer)
    assert reply.act == "confirm" and moves(reply) == ({5}, {TRAY}), reply.text


def test_where_left_for_later_is_asked(session_zh: SessionFactory, grocer: SemanticMap) -> None:
    """柠檬先拿起来，搁哪儿回头再说: the destination is left for later, so the robot asks
    where; it does not say where the lemon is."""
    asked, done = talk(session_zh, "柠檬先拿起来，搁哪儿回头再说", "篮子", scene=grocer)
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert done.act == "confirm" and moves(done) == ({5}, {BASKET}), done.text


def test_an_echo_question_is_no_lead_in(session_zh: SessionFactory, grocer: SemanticMap) -> None:
    """红的？托盘是蓝的，放那个: the robot's complaint echoed asks nothing about the table, so
    its colour is no object's; the request after it answers where."""
    asked, done = talk(session_zh, "柠檬放红托盘里", "红的？托盘是蓝的，放那个", scene=grocer)
    assert asked.act == "mismatch", asked.text
    assert done.act == "confirm" and moves(done) == ({5}, {TRAY}), done.text


#: two onesies (white, pink) and a box, English values.
_ONESIES = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="onesie" color="white" shape="box" x="0.45" y="0.20" z="0.64" size="0.18"/>
  <object id="2" name="onesie" color="pink" shape="box" x="0.45" y="0.00" z="0.64" size="0.18"/>
  <object id="20" name="box" color="black" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""


def test_onesies_said_in_english_are_the_onesies(session_en: SessionFactory) -> None:
    """The onesie's concept (for 连体衣) keeps the English plural read: not 'no onesy'."""
    (reply,) = talk(session_en, "Move both onesies into the box.", scene=parse_map(_ONESIES))
    assert reply.act == "confirm" and moves(reply) == ({1, 2}, {20}), reply.text


#: a hardware bench in rows: three lemons in the front row (1 left, 2 middle, 3 right), two
#: green cucumbers behind (big 4 further left than any lemon, small 5); a basket on the left holding a carrot (6), a tray
#: on the right.
_ROWS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="柠檬" color="黄色" shape="sphere" x="0.30" y="0.20" z="0.66" size="0.06"/>
  <object id="2" name="柠檬" color="黄色" shape="sphere" x="0.30" y="0.00" z="0.66" size="0.06"/>
  <object id="3" name="柠檬" color="黄色" shape="sphere" x="0.30" y="-0.20" z="0.66" size="0.06"/>
  <object id="4" name="黄瓜" color="绿色" shape="box" x="0.50" y="0.28" z="0.67" size="0.14"/>
  <object id="5" name="黄瓜" color="绿色" shape="box" x="0.50" y="-0.10" z="0.66" size="0.08"/>
  <object id="6" name="胡萝卜" color="橙色" shape="box" x="0.45" y="0.45" z="0.68" size="0.08"/>
  <object id="20" name="篮子" color="棕色" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="21" name="托盘" color="蓝色" shape="box" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return parse_map(_ROWS)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("头一排最左边那个，搁托盘里", {1}, TRAY),
        ("头排最左边那个搁篮子里", {1}, BASKET),
        ("中间那个柠檬搁托盘里嘛", {2}, TRAY),
    ],
)
def test_the_head_row_and_the_particle(
    session_zh: SessionFactory, rows: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """头一排 / 头排 is the first row (第一排); 嘛 ending a clause stays the particle."""
    (reply,) = talk(session_zh, say, scene=rows)
    assert reply.act == "confirm" and moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize("say", ["篮子里头搁的嘛？", "篮子里有嘛？", "篮子里装的嘛东西？"])
def test_ma_asks_what(session_zh: SessionFactory, rows: SemanticMap, say: str) -> None:
    """Tianjin 嘛 is 什么 after a verb of having or putting (搁的嘛, 有嘛) and before a noun."""
    (reply,) = talk(session_zh, say, scene=rows)
    assert reply.act == "inform" and reply.answer == {"objects": [6]}, reply.text


@pytest.mark.parametrize("answer", ["嘛红的，绿的，小的那根", "什么红的，绿的，小的那根"])
def test_an_echoed_word_is_rejected(
    session_zh: SessionFactory, rows: SemanticMap, answer: str
) -> None:
    """嘛红的，绿的 ("red? no, green"), after the robot found no red cucumber: the echoed colour
    is rejected, not asked about, and the words after it say which."""
    asked, done = talk(session_zh, "红黄瓜搁托盘里", answer, scene=rows)
    assert asked.act == "mismatch", asked.text
    assert done.act == "confirm" and moves(done) == ({5}, {TRAY}), done.text


@pytest.mark.parametrize(
    "say", ["那根黄瓜，左边的，不对，右边的，搁托盘里", "那根左边的黄瓜，不对，右边的，搁托盘里"]
)
def test_a_place_repaired_stays_the_things(
    session_zh: SessionFactory, rows: SemanticMap, say: str
) -> None:
    """左边的，不对，右边的: the repair says the place again, of the same thing (the cucumber on
    the right), never where it goes."""
    (reply,) = talk(session_zh, say, scene=rows)
    assert reply.act == "confirm" and moves(reply) == ({5}, {TRAY}), reply.text


@pytest.mark.parametrize("say", ["把第一排最右边那个收起来", "第一排最右边那个，收起来"])
def test_a_place_in_a_command_is_the_things(
    session_zh: SessionFactory, rows: SemanticMap, say: str
) -> None:
    """把第一排最右边那个收起来: in a command the place said with no noun is what is tidied
    away, not also where it goes; the robot asks where."""
    asked, done = talk(session_zh, say, "托盘", scene=rows)
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert done.act == "confirm" and moves(done) == ({3}, {TRAY}), done.text


def test_ma_after_want_is_the_particle(session_zh: SessionFactory, rows: SemanticMap) -> None:
    """三个都要嘛 ("all three, then"): 嘛 after 要 asks nothing unless a question mark follows."""
    asked, done = talk(session_zh, "四个柠檬放托盘里", "三个都要嘛", scene=rows)
    assert asked.act == "mismatch", asked.text
    assert done.act == "confirm" and moves(done) == ({1, 2, 3}, {TRAY}), done.text
