"""Taiwan Mandarin of older, verbose users (issue 9 §1, heldout17), in sentences of our own on
the paper's platform (1 a big red apple at the back, 2-3 small red ones, 4-5 small green ones;
baskets 6 left and 7 right) and on the conftest's line of five apples (basket 6, box 7):

- a count from a side said with 数来 / 数过来 / 算起 (左边数来第二个), a row with 那一排;
- a clause the speaker says of themself beside the request (我眼睛不太好, 我怎么找不到, 我想想)
  asks for nothing, while one that names a thing, or negates a sorting verb, is still read;
- a negator inside a word jieba keeps whole (不太好, 找不到's 不到) is no noun."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, confirmed, talk


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("左边数来第二个苹果放右边盒子", {2}),
        ("从右边数过来第一个，放到右边盒子里", {5}),
        ("苹果右边算起第三个，放右边的盒子", {3}),
        ("前面那一排，左边数来第一个，放盒子", {1}),
    ],
)
def test_a_count_from_a_side_said_the_taiwan_way(
    session_zh: SessionFactory, line: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=line), moved, 7)


def test_a_remark_about_the_speaker_beside_a_question(session_zh: SessionFactory) -> None:
    reply = talk(session_zh, "桌上的青苹果有几个呀？我老花眼看不清楚。")[-1]
    assert reply.act == "inform" and "两个" in reply.text, reply.text
    where = talk(session_zh, "大红苹果在哪里啊？我怎么都找不到。")[-1]
    assert where.act == "inform" and "没有" not in where.text, where.text


def test_a_remark_before_a_command(session_zh: SessionFactory) -> None:
    replies = talk(session_zh, "我想想喔……大红苹果，放左边的篮子。")
    confirmed(replies, {1}, 6)
    replies = talk(session_zh, "我的手不太方便，帮我把两个青苹果放到右边篮子")
    confirmed(replies, {4, 5}, 7)


def test_a_clause_of_the_speaker_that_says_a_request_is_still_read(
    session_zh: SessionFactory,
) -> None:
    # 我不要青的: a negated choice, not a remark; the green ones are not taken
    reply = talk(session_zh, "把苹果放左边篮子，我不要青的。")[-1]
    assert not (reply.act == "confirm" and reply.intention is not None
                and {4, 5} & set(reply.intention.objects)), reply.text  # fmt: skip
    # 我觉得大的那个好: it names the big one
    replies = talk(session_zh, "红苹果放右边篮子，我觉得大的那个好")
    confirmed(replies, {1}, 7)


def test_an_unknown_thing_of_the_speaker_asked_for_is_still_said_back(
    session_zh: SessionFactory,
) -> None:
    reply = talk(session_zh, "我的眼镜放左边篮子")[-1]
    assert reply.act != "confirm" and "眼镜" in reply.text, reply.text
