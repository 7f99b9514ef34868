"""A side said of a thing right before a demonstrative (issue 9, heldout39 zh): 绿苹果左边那个,
修正液右手边那个 is the one behind / right of the only such thing on the table, while 苹果左边那个,
with several apples there, is the left one of them; a relation verb's landmark ends at the
demonstrative as at 的 (挨着篮子那个); and a landmark said in a request names the object, never
a destination the request has not named (黄梨后头那个，收一下: where to is asked). On
``landmarks.xml``: red cups 1 and 3 either side of blue cup 2, yellow pear 4 in front of the
bowl 10 and green pear 5 behind it, lemon 7 between red apples 6 and 8, green apple 9 by the
basket 11."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, moves, talk

BOWL, BASKET = 10, 11


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "landmarks.xml")


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("黄梨后头那个放进篮子", {5}, BASKET),  # the one yellow pear: behind it
        ("绿苹果左边那个放到碗里", {3}, BOWL),  # the one green apple: left of it
        ("苹果左边那个放到碗里", {6}, BOWL),  # several apples: the left one of them
        ("红杯子右边那个放到碗里", {3}, BOWL),
        ("挨着篮子那个放到碗里", {9}, BOWL),  # 挨着 … 那个 as 挨着 … 的
        ("挨着篮子那个苹果放到碗里", {9}, BOWL),
    ],
)
def test_a_side_before_that_one(
    session_zh: SessionFactory, table: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=table)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_a_landmark_of_the_object_leaves_the_destination_to_ask(
    session_zh: SessionFactory, table: SemanticMap
) -> None:
    asked, told = talk(session_zh, "黄梨后头那个，收一下。", "篮子", scene=table)
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert told.act == "confirm" and moves(told) == ({5}, {BASKET}), told.text
