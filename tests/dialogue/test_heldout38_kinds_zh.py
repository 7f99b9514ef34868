"""Kinds of heldout38's Chinese failures (a fast, terse expert; brisk Kunming Mandarin), on
tables of our own:

- workshop and toy-shop things on an English-valued map found by their common Chinese words
  (垫片 gasket, 卡钳 caliper, 皮带轮 pulley, 皮带 belt, 牛角扣 toggle, 回旋镖 boomerang, 卡祖笛
  kazoo, 彩虹圈 slinky) and named with them, a scene's belt being a thing and not the platform;
- 哪样 (= 什么) asks what: 盒子头有哪样？;
- 莫要 / 别要 after a description leave it out (白的莫要，其他的…), as 不要 does;
- a row said with no container is where the things are, never where they go (前头一排收一哈);
- a kind said first and one counted after the verb (勺子拿1个, 风车整1个) is any one of that
  kind, as 拿1个勺子 is.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, moves, talk

#: A mechanic's bench of our own: gaskets black 1 (left), red 2, black 3 (right) in front; a
#: red caliper 4 and a black pulley 5 behind; a black belt 6 at the back; a grey tray (20,
#: left), a red box (21, right) holding a black gasket 22.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="gasket" color="black" shape="cylinder" x="0.32" y="0.20" z="0.64" size="0.07"/>
  <object id="2" name="gasket" color="red" shape="cylinder" x="0.32" y="0.00" z="0.64" size="0.07"/>
  <object id="3" name="gasket" color="black" shape="cylinder" x="0.32" y="-0.20" z="0.64" size="0.07"/>
  <object id="4" name="caliper" color="red" shape="box" x="0.48" y="0.15" z="0.67" size="0.14"/>
  <object id="5" name="pulley" color="black" shape="cylinder" x="0.48" y="-0.15" z="0.68" size="0.12"/>
  <object id="6" name="belt" color="black" shape="box" x="0.64" y="0.00" z="0.64" size="0.30"/>
  <object id="20" name="tray" color="grey" shape="box" x="0.40" y="0.52" z="0.65" size="0.26"/>
  <object id="21" name="box" color="red" shape="box" x="0.40" y="-0.52" z="0.65" size="0.24"/>
  <object id="22" name="gasket" color="black" shape="cylinder" x="0.41" y="-0.51" z="0.64" size="0.07"/>
</semantic_map>
"""  # fmt: skip
TRAY, BOX = 20, 21

#: A toy shelf of our own: a red kazoo 1, a yellow kazoo 2, a silver slinky 3, an orange
#: boomerang 4, a blue toggle 5; a green basket (20, left), a white box (21, right).
_TOYS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="kazoo" color="red" shape="cylinder" x="0.33" y="0.18" z="0.64" size="0.10"/>
  <object id="2" name="kazoo" color="yellow" shape="cylinder" x="0.33" y="-0.02" z="0.64" size="0.10"/>
  <object id="3" name="slinky" color="silver" shape="cylinder" x="0.33" y="-0.22" z="0.67" size="0.09"/>
  <object id="4" name="boomerang" color="orange" shape="box" x="0.52" y="0.10" z="0.64" size="0.25"/>
  <object id="5" name="toggle" color="blue" shape="cylinder" x="0.52" y="-0.15" z="0.64" size="0.04"/>
  <object id="20" name="basket" color="green" shape="box" x="0.42" y="0.52" z="0.65" size="0.26"/>
  <object id="21" name="box" color="white" shape="box" x="0.42" y="-0.52" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
BASKET, WHITE_BOX = 20, 21

#: A Chinese-valued counter: a front row of cups (red 1 left, white 2, red 3 right), two
#: spoons (green 4, green 5) behind; a brown bin (20, left), a black tray (21, right).
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱体" x="0.30" y="0.20" z="0.67" size="0.08"/>
  <object id="2" name="杯子" color="白色" shape="圆柱体" x="0.30" y="0.00" z="0.67" size="0.08"/>
  <object id="3" name="杯子" color="红色" shape="圆柱体" x="0.30" y="-0.20" z="0.67" size="0.08"/>
  <object id="4" name="勺子" color="绿色" shape="长方体" x="0.50" y="0.12" z="0.64" size="0.12"/>
  <object id="5" name="勺子" color="绿色" shape="长方体" x="0.50" y="-0.12" z="0.64" size="0.12"/>
  <object id="20" name="桶" color="棕色" shape="圆柱体" x="0.70" y="0.45" z="0.65" size="0.24"/>
  <object id="21" name="托盘" color="黑色" shape="长方体" x="0.70" y="-0.45" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip
BIN, BLACK_TRAY = 20, 21


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.fixture(scope="module")
def toys() -> SemanticMap:
    return parse_map(_TOYS)


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("卡钳整克红盒子头。", {4}, BOX),
        ("皮带轮放托盘头", {5}, TRAY),
        ("皮带放盒子里", {6}, BOX),
        ("中间那个垫片，放托盘。", {2}, TRAY),
        ("红垫片放盒子里", {2}, BOX),
    ],
)
def test_workshop_words_find_the_things(
    session_zh: SessionFactory, bench: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=bench), moved, to)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("黄卡祖笛放篮子里", {2}, BASKET),
        ("彩虹圈放白盒子", {3}, WHITE_BOX),
        ("回旋镖整克篮子头", {4}, BASKET),
        ("蓝牛角扣放白盒子", {5}, WHITE_BOX),
    ],
)
def test_toy_words_find_the_things(
    session_zh: SessionFactory, toys: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=toys), moved, to)


def test_the_robot_names_bench_things_in_chinese(
    session_zh: SessionFactory, bench: SemanticMap
) -> None:
    (listing,) = talk(session_zh, "桌上有哪样？", scene=bench)
    assert listing.act == "inform", listing.text
    for word in ("垫片", "卡钳", "皮带轮", "皮带"):
        assert word in listing.text, listing.text
    assert "黑平台" not in listing.text, listing.text  # the belt is a thing, not the table


def test_a_belt_on_the_table_is_that_thing_in_english(
    session_en: SessionFactory, bench: SemanticMap
) -> None:
    confirmed(talk(session_en, "Put the belt in the box.", scene=bench), {6}, BOX)


def test_naya_asks_what_is_inside(session_zh: SessionFactory, bench: SemanticMap) -> None:
    (reply,) = talk(session_zh, "盒子头有哪样？", scene=bench)
    assert reply.act == "inform", reply.text
    assert reply.answer is not None and set(reply.answer.get("objects", ())) == {22}, reply.text


@pytest.mark.parametrize(
    "say",
    ["杯子都放桶里，白的莫要。", "杯子都放桶里，白的别要。", "莫要白的，杯子都放桶里。"],
)
def test_mo_yao_leaves_out(session_zh: SessionFactory, counter: SemanticMap, say: str) -> None:
    confirmed(talk(session_zh, say, scene=counter), {1, 3}, BIN)


def test_a_row_said_alone_is_where_the_things_are(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    replies = talk(session_zh, "前头一排，白的莫要，其他的收一哈。", "桶头。", scene=counter)
    assert replies[0].act == "ask" and "Des_name" in replies[0].slots, replies[0].text
    confirmed(replies, {1, 3}, BIN)


@pytest.mark.parametrize("say", ["勺子拿1个，放托盘。", "勺子整1个，放托盘。"])
def test_a_kind_then_one_counted_is_any_one(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    objects, to = moves(reply)
    assert len(objects) == 1 and objects <= {4, 5} and to == {BLACK_TRAY}, reply.text


@pytest.mark.parametrize("say", ["杯子留1个，其他全部放桶头。", "杯子留下一个，其他的放桶里。"])
def test_keeping_a_count_takes_all_but_those(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    objects, to = moves(reply)
    assert len(objects) == 2 and objects <= {1, 2, 3} and to == {BIN}, reply.text


def test_keeping_as_many_as_there_are_asks_how_many(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "勺子留2个，其他的放桶里。", scene=counter)
    assert reply.act == "ask" and reply.slots == ("Obj_qty",), reply.text


#: Two black trays, left (20) and right (21), and a red cup (1) and a green spoon (2).
_TRAYS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱体" x="0.32" y="0.08" z="0.67" size="0.08"/>
  <object id="2" name="勺子" color="绿色" shape="长方体" x="0.32" y="-0.10" z="0.64" size="0.12"/>
  <object id="20" name="托盘" color="黑色" shape="长方体" x="0.45" y="0.45" z="0.65" size="0.26"/>
  <object id="21" name="托盘" color="黑色" shape="长方体" x="0.45" y="-0.45" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("红杯子，放克左手边托盘——右手边的。", {1}, 21),
        ("勺子放右边托盘——左边的。", {2}, 20),
    ],
)
def test_a_bare_place_after_a_dash_repairs_the_destination(
    session_zh: SessionFactory, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=parse_map(_TRAYS)), moved, to)
