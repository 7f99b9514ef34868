"""Corrections after the robot's proposal that judge its parts (issue 9 §1, heldout13): 篮子没错
(that part is right: nothing new about it, no container to ask about), 铅笔拿错了 / 你拿错了 (what
was done is wrong: a no, never a new command to take a pencil), and the new description then
replaces the one it contradicts (the left pencil turned down, 要蓝色那支: the blue one, wherever
it lies). Sentences of our own on ``DESK_ZH``."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, confirmed, talk

BOX, BASKET, TRAY = 9, 10, 11  # on DESK_ZH
#: the left pencil (1, red) proposed for the basket
PROPOSED = "把左边那支铅笔放进篮子"


@pytest.mark.parametrize(
    "lines",
    [
        ("不对", "篮子没错，是铅笔拿错了，要蓝色那支"),
        ("不对", "篮子是对的，铅笔选错了，蓝的"),
        ("你拿错了", "蓝色那支"),
        ("铅笔错了，要蓝色的",),
        ("不对，要蓝色的",),
    ],
)
def test_the_part_judged_wrong_is_replaced(
    session_zh: SessionFactory, desk_zh: SemanticMap, lines: tuple[str, ...]
) -> None:
    replies = talk(session_zh, PROPOSED, *lines, scene=desk_zh)
    assert replies[0].act == "confirm" and replies[0].intention is not None
    assert replies[0].intention.objects == (1,)
    confirmed(replies, {2}, BASKET)


def test_a_wrong_take_is_a_no(session_zh: SessionFactory, desk_zh: SemanticMap) -> None:
    reply = talk(session_zh, PROPOSED, "你拿错了", scene=desk_zh)[-1]
    assert reply.act == "ask" and reply.intention is None, reply.text


def test_the_part_said_right_names_nothing_new(
    session_zh: SessionFactory, desk_zh: SemanticMap
) -> None:
    replies = talk(session_zh, "把尺子放进盒子", "不对", "盒子放对了，要胶水", scene=desk_zh)
    assert replies[-1].act in ("confirm", "ask"), replies[-1].text
    assert replies[-1].intention is None or replies[-1].intention.objects == (7,)
