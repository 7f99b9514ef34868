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


def test_a_pause_inside_one_phrase_is_no_boundary(session_zh: SessionFactory) -> None:
    # 青苹果……都: the speaker hesitates before 都, which still counts all of them
    replies = talk(session_zh, "帮我把那些青苹果……都……呃……", "右边篮子")
    confirmed(replies, {4, 5}, 7)


@pytest.mark.parametrize("verb", ["丢掉", "扔掉"])
def test_away_after_a_putting_verb(session_zh: SessionFactory, verb: str) -> None:
    replies = talk(session_zh, f"大红苹果帮我{verb}", "左边篮子")
    confirmed(replies, {1}, 6)


def test_a_colour_said_again_with_its_noun_is_one_thing(session_zh: SessionFactory) -> None:
    # after a complaint about the container, 左边的啦，就左边那个篮子 names the container:
    # the first, nounless 左边的 is the same basket, not an object on the left
    replies = talk(session_zh, "大红苹果放到蓝色的篮子里", "左边的啦，就左边那个篮子。")
    confirmed(replies, {1}, 6)
    # with a putting verb the two are an object and a container
    confirmed(talk(session_zh, "大的，放到左边那个篮子"), {1}, 6)


def test_a_request_checking_the_thing_is_there(session_zh: SessionFactory) -> None:
    # 我要青苹果，有没有青苹果: the request; its reply says whether there are any
    replies = talk(session_zh, "我要……大红苹果，有没有大红苹果？", "放左边篮子")
    confirmed(replies, {1}, 6)
    missing = talk(session_zh, "我想要香蕉，有没有香蕉？")[-1]
    assert missing.act == "mismatch" and "香蕉" in missing.text, missing.text
    # asked alone, it is still a question
    assert talk(session_zh, "有没有香蕉？")[-1].act == "inform"
