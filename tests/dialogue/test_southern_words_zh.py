"""Southern and Cantonese-flavoured Mandarin (issue 9 §1, heldout13): 放落 and 放去 put into
(落 and 去 end a putting verb as 到 does), 几多 asks how many. Sentences of our own, on the
paper's platform: 1 a big red apple, 2-3 small red ones, 4-5 small green ones, baskets 6 (left)
and 7 (right)."""

from __future__ import annotations

import pytest

from tests.dialogue.conftest import SessionFactory, confirmed, talk


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("把大红苹果放落左边的篮子",), {1}, 6),
        (("大红苹果放落右边篮子里面啦",), {1}, 7),
        (("两个小青苹果都放去左边篮子那里",), {4, 5}, 6),
        (("小青苹果放去右边篮子那里", "两个"), {4, 5}, 7),
    ],
)
def test_fall_and_go_end_a_putting_verb(
    session_zh: SessionFactory, lines: tuple[str, ...], objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, *lines), objects, to)


def test_how_many_asked_the_southern_way(session_zh: SessionFactory) -> None:
    assert talk(session_zh, "桌上有几多个苹果？")[-1].text == "有五个苹果。"
    counted = talk(session_zh, "有几多只青苹果？")[-1]  # without 几多: "how many to grab?"
    assert counted.act != "ask" and "两个" in counted.text, counted.text


def test_a_corner_is_no_putting_verb(session_zh: SessionFactory) -> None:
    # 落 ends 角落 too: a word whose stem is no sorting verb stays what it is.
    reply = talk(session_zh, "角落里的大红苹果放进左边篮子")[-1]
    assert reply.act == "confirm" and reply.intention is not None and reply.intention.to == 6
