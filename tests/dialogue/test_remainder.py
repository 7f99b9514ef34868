"""The objects said as what is left ("the others", "the rest", 剩下的, 其他的; issue 9 §2): every
loose thing of the kind said or set against, but what they are set against. Before, "leave the
big apple, put the others in the left basket" took the big apple (a silent wrong action), and
大苹果放右边篮子，其他的放左边篮子 dropped its second part."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, moves, talk

# platform.xml: 1 big red apple, 2-3 small red, 4-5 small green; basket 6 left, 7 right
LEFT, RIGHT = 6, 7
SMALL = {2, 3, 4, 5}


def _each(reply: Reply) -> list[tuple[set[int], int]]:
    """What each intention of ``reply`` moves, and where."""
    return [(set(i.objects), i.to) for i in reply.intentions]


@pytest.mark.parametrize(
    "say",
    [
        "leave the big apple, put the others in the left basket",
        "leave the big apple and put the rest in the left basket",
        "put the rest in the left basket, leave the big apple",
        "put the others in the left basket but leave the big apple",
        "don't touch the big apple, put the remaining ones in the left basket",
        "keep the big one, and put everything else in the left basket",
    ],
)
def test_what_is_left_after_a_thing_left_out(session_en: SessionFactory, say: str) -> None:
    (reply,) = talk(session_en, say)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (SMALL, {LEFT}), reply.text


def test_the_rest_put_away_asks_where_for_them(session_en: SessionFactory) -> None:
    first, reply = talk(session_en, "keep the big one and put the rest away", "the left basket")
    assert first.act == "ask", first.text
    assert moves(reply) == (SMALL, {LEFT}), reply.text


@pytest.mark.parametrize(
    ("say", "parts"),
    [
        (
            "put the big apple in the right basket and the others in the left basket",
            [({1}, RIGHT), (SMALL, LEFT)],
        ),
        (
            "put the green apples in the right basket and all the rest in the left one",
            [({4, 5}, RIGHT), ({1, 2, 3}, LEFT)],
        ),
        (
            "put the big apple in the right basket and the other apples in the left basket",
            [({1}, RIGHT), (SMALL, LEFT)],
        ),
    ],
)
def test_the_others_after_a_part_said_before(
    session_en: SessionFactory, say: str, parts: list[tuple[set[int], int]]
) -> None:
    (reply,) = talk(session_en, say)
    assert reply.act == "confirm", reply.text
    assert _each(reply) == parts, reply.text


def test_the_others_after_a_move_are_the_rest_of_its_kind(session_en: SessionFactory) -> None:
    replies = talk(
        session_en,
        "put the big apple in the right basket",
        "yes",
        "now put the others in the left basket",
    )
    assert replies[1].act == "execute", replies[1].text
    assert moves(replies[-1]) == (SMALL, {LEFT}), replies[-1].text


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    # 1-3 pears, 4-5 peaches, 6-9 tomatoes on the table; a potato in the bin (10), a carrot on
    # the tray (11)
    return read_map(data_dir() / "scenes" / "kitchen.xml")


def test_the_rest_of_a_whole_kind_is_every_other_loose_thing(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the pears in the tray and the rest in the bin", scene=kitchen)
    assert _each(reply) == [({1, 2, 3}, 11), ({4, 5, 6, 7, 8, 9}, 10)], reply.text


@pytest.mark.parametrize(
    "say",
    [
        "put the others in the left basket",  # nothing to set them against
        "what about the others?",
    ],
)
def test_the_others_with_nothing_before_move_nothing(session_en: SessionFactory, say: str) -> None:
    (reply,) = talk(session_en, say)
    assert reply.act not in ("confirm", "execute"), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "大苹果留着，其他的放左边篮子",
        "大的别动，剩下的都放到左边篮子里",
        "除了大苹果，其他的放左边篮子",
    ],
)
def test_what_is_left_after_a_thing_left_out_zh(session_zh: SessionFactory, say: str) -> None:
    (reply,) = talk(session_zh, say)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (SMALL, {LEFT}), reply.text


@pytest.mark.parametrize(
    ("say", "parts"),
    [
        ("大苹果放右边篮子，其他的放左边篮子", [({1}, RIGHT), (SMALL, LEFT)]),
        ("把大苹果放右边篮子，其他苹果放左边篮子", [({1}, RIGHT), (SMALL, LEFT)]),
        ("绿苹果都放右边，剩下的放左边", [({4, 5}, RIGHT), ({1, 2, 3}, LEFT)]),
        ("大苹果放右边篮子，别的放左边", [({1}, RIGHT), (SMALL, LEFT)]),
    ],
)
def test_the_others_after_a_part_said_before_zh(
    session_zh: SessionFactory, say: str, parts: list[tuple[set[int], int]]
) -> None:
    (reply,) = talk(session_zh, say)
    assert reply.act == "confirm", reply.text
    assert _each(reply) == parts, reply.text


def test_the_rest_after_a_move_zh(session_zh: SessionFactory) -> None:
    replies = talk(session_zh, "把大苹果放右边篮子", "对", "剩下的放左边")
    assert moves(replies[-1]) == (SMALL, {LEFT}), replies[-1].text


def test_another_basket_is_no_rest_of_objects_zh(session_zh: SessionFactory) -> None:
    (reply,) = talk(session_zh, "把大苹果放到其他篮子")
    assert {o for i in reply.intentions for o in i.objects} <= {1}, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "put the big apple in the right basket, the rest can stay",
        "Put the big apple in the right basket. The others can stay where they are.",
        "put the big apple in the right basket, leave the rest",
    ],
)
def test_the_rest_staying_after_a_command_changes_nothing(
    session_en: SessionFactory, say: str
) -> None:
    (reply,) = talk(session_en, say)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1}, {RIGHT}), reply.text
