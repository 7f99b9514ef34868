"""Kinds of the older Chinese held-out failures (heldout32-38), on a table of our own:

- 前头 / 后头 with a colour in a how-many question is that half of the table (前头黑的有几个 with
  the one black thing at the back: none), in English too ("how many black ones are at the
  front?"); the answer says the place counted in;
- what the speaker says of a person or of themselves beside the request is an aside (Changsha
  heldout37): what the listener is (你真是个好孩子: no count of things), whose the thing is
  (这是我媳妇的: a person's), what the speaker cannot do (我戴不进去了: no "into");
- a description with no noun closed by 里头 and followed by a place and 那只 is the group the
  place picks from (就是棕色的里头中间那只, restating the object), not a container; after a
  placing verb (放到白的里头) it stays the container;
- two kinds joined by 和 / 跟 with the same look said of each (大三文鱼跟大手卷, heldout38), each
  picking out one thing, are one of each, not "how many?" of the first; where one of them
  fits several (棕肥皂和蓝梳子 with two brown soaps), the number is still asked.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a front row of soaps (brown 1 left, red 2, brown 3 right), a second row with a blue comb 4
#: and a red towel 5, a back row with a black brush 6 and a green sponge 7; a white bowl front
#: left (20) holding a brown soap (8), a grey tray back right (21) holding a black brush (9).
_BATH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="肥皂" color="棕色" shape="长方体" x="0.30" y="0.20" z="0.65" size="0.06"/>
  <object id="2" name="肥皂" color="红色" shape="长方体" x="0.30" y="0.00" z="0.65" size="0.06"/>
  <object id="3" name="肥皂" color="棕色" shape="长方体" x="0.30" y="-0.20" z="0.65" size="0.06"/>
  <object id="4" name="梳子" color="蓝色" shape="长方体" x="0.46" y="0.12" z="0.65" size="0.14"/>
  <object id="5" name="毛巾" color="红色" shape="长方体" x="0.46" y="-0.12" z="0.66" size="0.12"/>
  <object id="6" name="刷子" color="黑色" shape="长方体" x="0.62" y="0.10" z="0.66" size="0.14"/>
  <object id="7" name="海绵" color="绿色" shape="长方体" x="0.62" y="-0.10" z="0.65" size="0.10"/>
  <object id="20" name="碗" color="白色" shape="圆柱体" x="0.34" y="0.50" z="0.65" size="0.20"/>
  <object id="21" name="托盘" color="灰色" shape="长方体" x="0.76" y="-0.46" z="0.65" size="0.22"/>
  <object id="8" name="肥皂" color="棕色" shape="长方体" x="0.34" y="0.50" z="0.65" size="0.06"/>
  <object id="9" name="刷子" color="黑色" shape="长方体" x="0.76" y="-0.46" z="0.66" size="0.14"/>
</semantic_map>
"""
BOWL, TRAY = 20, 21


@pytest.fixture(scope="module")
def bath() -> SemanticMap:
    return parse_map(_BATH)


@pytest.mark.parametrize(
    ("say", "count"),
    [
        ("前头黑的有几个？", 0),
        ("前面绿的有几个？", 0),
        ("后头黑的有几个？", 1),
        ("后头红的有几个？", 0),
        ("前头红的有几个？", 1),
        ("前头棕色的有几个？", 2),
    ],
)
def test_side_counted_is_half_of_table_zh(
    session_zh: SessionFactory, bath: SemanticMap, say: str, count: int
) -> None:
    (reply,) = talk(session_zh, say, scene=bath)
    assert reply.act == "inform", reply.text
    assert reply.answer is not None and reply.answer["count"] == count, reply.text
    if count == 0:
        assert "前面" in reply.text or "后面" in reply.text, reply.text


@pytest.mark.parametrize(
    ("say", "count"),
    [
        ("How many black ones are at the front?", 0),
        ("how many green things are there at the front?", 0),
        ("How many black ones are at the back?", 1),
        ("how many red ones are at the front?", 1),
    ],
)
def test_side_counted_is_half_of_table_en(
    session_en: SessionFactory, bath: SemanticMap, say: str, count: int
) -> None:
    (reply,) = talk(session_en, say, scene=bath)
    assert reply.act == "inform", reply.text
    assert reply.answer is not None and reply.answer["count"] == count, reply.text
    if count == 0:
        assert "front" in reply.text, reply.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("把红毛巾放到碗里，你真是个好孩子。", {5}, BOWL),
        ("那把蓝梳子放到托盘里，你真是个好孩子。", {4}, TRAY),
        ("两块棕色的肥皂都放到碗里去，这是我媳妇的。", {1, 3}, BOWL),
        ("绿海绵放到托盘里，那是我孙女的。", {7}, TRAY),
    ],
)
def test_remark_about_a_person_is_an_aside(
    session_zh: SessionFactory, bath: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=bath)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    "say", ["那把蓝梳子，劳烦你啰，我戴不进去了。", "那条红毛巾，劳烦你，我戴不上去了。"]
)
def test_what_the_speaker_cannot_do_is_an_aside(
    session_zh: SessionFactory, bath: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=bath)
    assert reply.act == "ask" and "Des_name" in reply.slots, reply.text
    assert "戴" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("左边那块棕色的肥皂，就是棕色的里头左边那块，放到托盘里", {1}, TRAY),
        ("右边那块棕肥皂，棕色的里头右边那块，放到碗里去", {3}, BOWL),
        ("棕色的里头右边那块，放到碗里", {3}, BOWL),
        ("红肥皂放到白的里头", {2}, BOWL),
    ],
)
def test_description_closed_by_li_picks_from_a_group(
    session_zh: SessionFactory, bath: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=bath)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("say", "to"),
    [
        ("红肥皂和红毛巾放到碗里", BOWL),
        ("红肥皂跟红毛巾，放托盘里", TRAY),
        ("红的肥皂和红的毛巾放到托盘里", TRAY),
    ],
)
def test_same_look_of_two_kinds_each_one(
    session_zh: SessionFactory, bath: SemanticMap, say: str, to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=bath)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2, 5}, {to}), reply.text


def test_same_look_of_two_kinds_one_of_several_asks(
    session_zh: SessionFactory, bath: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "棕肥皂和蓝梳子放到碗里", scene=bath)
    assert reply.act == "ask" and "Obj_qty" in reply.slots, reply.text
