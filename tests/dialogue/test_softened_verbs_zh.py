"""Softened sorting verbs of spoken Mandarin (issue 9 §1, heldout13): a verb said twice (放放,
放一放, 拿一拿, 收拾收拾) or with 一下 is the verb itself, its 一 no count and no name (a doubled
form that is another word, 整整 "fully", stays: see ``Tagger.undoubled``). Sentences of our own
on ``DESK_ZH``."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, confirmed, talk

BOX, BASKET, TRAY = 9, 10, 11  # on DESK_ZH


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("帮我把尺子放放，放托盘",), {4}, TRAY),
        (("胶水拿一下，放进篮子",), {7}, BASKET),
        (("把本子收拾收拾，放盒子里",), {8}, BOX),
        (("红铅笔摆一摆到盒子里",), {1}, BOX),
        (("左边那支铅笔嘛，拿一拿。", "托盘"), {1}, TRAY),  # the destination asked, not a name
        (("橡皮放一放", "篮子"), {3}, BASKET),
    ],
)
def test_a_doubled_verb_is_the_verb(
    session_zh: SessionFactory,
    desk_zh: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=desk_zh), moved, to)


def test_the_one_of_a_doubled_verb_counts_nothing(
    session_zh: SessionFactory, desk_zh: SemanticMap
) -> None:
    reply = talk(session_zh, "剪刀放一放", scene=desk_zh)[-1]
    assert reply.act == "ask" and "剪刀" in reply.text, reply.text  # how many, not "no 放一"
