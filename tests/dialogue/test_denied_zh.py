"""A command denied at the opening of a Chinese utterance (issue 9 §2; English's "don't put the
orange in the box" moves nothing): 不要把大苹果放左边 moves nothing and the robot says it will not;
with a clause after it that says where (…，放右边 / …，把它放右边), the same object goes there.
Before, the first asked 你要我拿哪些东西？ (the negation ate the object, the place stayed), 别把绿苹果
拿走 answered 现在没有需要确认的事情 and 千万别… read 千万别 as a thing on the platform."""

from __future__ import annotations

import pytest

from tests.dialogue.conftest import SessionFactory, moves, talk

# platform.xml: 1 big red apple, 2-3 small red, 4-5 small green; basket 6 left, 7 right


@pytest.mark.parametrize(
    "say",
    [
        "不要把大苹果放左边",
        "别把绿苹果拿走",
        "千万别把大苹果放进左边篮子",
        "请不要将小红苹果放到右边的篮子里",
        "不许把苹果拿走",
    ],
)
def test_a_denied_command_moves_nothing_zh(session_zh: SessionFactory, say: str) -> None:
    (reply,) = talk(session_zh, say)
    assert reply.intention is None and reply.act == "ask", reply.text
    assert "不那样做" in reply.text, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "不要把大苹果放左边，放右边",
        "别把大苹果放左边，放到右边篮子里",
        "不要把大苹果放左边，把它放右边",
    ],
)
def test_what_a_denied_command_was_about_goes_where_the_next_says_zh(
    session_zh: SessionFactory, say: str
) -> None:
    (reply,) = talk(session_zh, say)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1}, {7}), reply.text


def test_a_negated_place_alone_is_still_what_is_left_out_zh(session_zh: SessionFactory) -> None:
    (reply,) = talk(session_zh, "大苹果不要放左边")
    assert moves(reply) == ({1}, {7}), reply.text
