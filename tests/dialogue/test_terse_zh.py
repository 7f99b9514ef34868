"""Terse spoken Chinese (issue 9 §1 and §2; the kinds heldout18's young users showed): a
measure word jieba glues to the colour or size after it still counts one (拿个小杯子, 要根绿的);
a bare 这 / 那 before a noun points at one thing (那红杯子: which one?), while 那 opening a
later clause or a bid is "then"; an exclusion said after the noun, to the end of the request
or up to its verb (勺子除了黄的), leaves those out; "the one there" said with a measure word
(那就桌上那只) answers a count the table cannot meet; 同一个 right after a noun is "and one"
(一个苹果同一个梨); 安排 sorts as 收拾 does, and 下 after the verb is 一下 shortened (收拾下),
no place. Scene and sentences of our own (the pencils and the rest on ``DESK_ZH``)."""

from __future__ import annotations

import pytest

from sortbot.language.base import Vocabulary
from sortbot.language.zh.language import ChineseLanguage
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A shelf, Chinese-valued: cups (杯子: 1 big red, 2 small red, 3 small blue), spoons (勺子:
# 4 green on the left, 5 yellow, 6 green on the right); a basket (篮子, 7) on the left and a
# box (盒子, 8) on the right.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.25" z="0.69" size="0.12"/>
  <object id="2" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.10" z="0.665" size="0.07"/>
  <object id="3" name="杯子" color="蓝色" shape="圆柱" x="0.35" y="-0.05" z="0.665" size="0.07"/>
  <object id="4" name="勺子" color="绿色" shape="长条" x="0.50" y="0.20" z="0.64" size="0.15"/>
  <object id="5" name="勺子" color="黄色" shape="长条" x="0.50" y="0.00" z="0.64" size="0.15"/>
  <object id="6" name="勺子" color="绿色" shape="长条" x="0.50" y="-0.20" z="0.64" size="0.15"/>
  <object id="7" name="篮子" color="棕色" shape="方形" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="8" name="盒子" color="白色" shape="方形" x="0.40" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BASKET, BOX = 7, 8


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.fixture(scope="module")
def zh() -> ChineseLanguage:
    return ChineseLanguage()


@pytest.mark.parametrize(
    ("say", "words"),
    [
        ("拿个小杯子", ["拿", "个", "小", "杯子"]),  # jieba: 个小 "small-sized"
        ("拿根红勺子", ["拿", "根", "红", "勺子"]),  # jieba's guess: 根红
        ("挑个大的", ["挑", "个", "大的"]),
        ("换个小的", ["换", "个", "小", "的"]),  # 换: jieba's nz, Cilin's action
    ],
)
def test_a_measure_word_after_a_verb_is_apart_from_the_size(
    zh: ChineseLanguage, say: str, words: list[str]
) -> None:
    assert [t.text for t in zh.tokens(say)] == words


def test_after_a_noun_the_size_word_stays_whole(zh: ChineseLanguage) -> None:
    assert [t.text for t in zh.tokens("苹果个小")] == ["苹果", "个小"]  # "the apples are small"


@pytest.mark.parametrize(
    ("say", "size", "color"), [("拿个小杯子", "small", None), ("要根绿的勺子", None, "green")]
)
def test_the_glued_measure_word_counts_one(
    zh: ChineseLanguage, say: str, size: str | None, color: str | None
) -> None:
    p = zh.parse(say, Vocabulary(frozenset({"杯子", "勺子", "盒子"}), frozenset({"盒子"})))
    assert (p.qty, p.obj.size, p.obj.color) == (1, size, color)


@pytest.mark.parametrize("say", ["拿个小杯子放篮子里", "帮我拿个小的杯子放篮子"])
def test_a_cup_of_two_alike_is_one_not_how_many(
    session_zh: SessionFactory, shelf: SemanticMap, say: str
) -> None:
    reply = talk(session_zh, say, scene=shelf)[0]
    assert "Obj_qty" not in reply.slots, reply.text
    assert reply.act == "confirm" and reply.intention is not None, reply.text
    assert len(reply.intention.objects) == 1 and set(reply.intention.objects) <= {2, 3}


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("那红杯子放盒子里", "大的"), {1}, BOX),
        (("这绿勺子放篮子", "右边的"), {6}, BASKET),
        (("放篮子里，拿那红杯子", "小的"), {2}, BASKET),
    ],
)
def test_a_bare_demonstrative_points_at_one(
    session_zh: SessionFactory,
    shelf: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    replies = talk(session_zh, *lines, scene=shelf)
    assert "Obj_qty" not in replies[0].slots, replies[0].text  # which one, not how many
    confirmed(replies, objects, to)


def test_then_keeps_the_count_said_before(session_zh: SessionFactory, shelf: SemanticMap) -> None:
    """那 opening a bid (那红杯子吧) is "then": the two cups asked for stay two."""
    replies = talk(session_zh, "拿两个紫杯子", "那红杯子吧", "篮子", scene=shelf)
    confirmed(replies, {1, 2}, BASKET)


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("勺子除了黄的", "盒子"), {4, 6}, BOX),
        (("勺子除了黄的放篮子里",), {4, 6}, BASKET),
        (("杯子除了大的，放盒子",), {2, 3}, BOX),
        (("把杯子放进篮子除了蓝的",), {1, 2}, BASKET),
    ],
)
def test_an_exclusion_after_the_noun_leaves_those_out(
    session_zh: SessionFactory,
    shelf: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=shelf), objects, to)


@pytest.mark.parametrize("there", ["那就桌上那只", "桌上那只吧", "那就桌子上的那个"])
def test_the_one_there_answers_a_count_the_table_cannot_meet(
    session_zh: SessionFactory, shelf: SemanticMap, there: str
) -> None:
    replies = talk(session_zh, "拿三个蓝杯子", there, "盒子", scene=shelf)
    assert replies[0].act == "mismatch", replies[0].text
    confirmed(replies, {3}, BOX)


@pytest.mark.parametrize("say", ["蓝杯子 安排一下", "黄勺子帮我安排下", "红的大杯子收拾下"])
def test_arranging_sorts(session_zh: SessionFactory, shelf: SemanticMap, say: str) -> None:
    first, last = talk(session_zh, say, "盒子", scene=shelf)
    assert first.act == "ask" and "不明白" not in first.text, first.text
    assert last.act == "confirm" and last.intention is not None, last.text
    assert last.intention.to == BOX


@pytest.mark.parametrize(
    ("say", "words"),
    [
        ("一个苹果同一个梨", ["一个", "苹果", "同", "一个", "梨"]),  # jieba: 同一个 "the same"
        ("放进同一个盒子", ["放进", "同一个", "盒子"]),  # after a verb it is "the same"
    ],
)
def test_and_one_after_a_noun_is_no_same(zh: ChineseLanguage, say: str, words: list[str]) -> None:
    assert [t.text for t in zh.tokens(say)] == words


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("拿一支红铅笔同一块橡皮", "托盘"), {1, 3}, 11),
        (("红铅笔同一把黑剪刀放盒子里",), {1, 6}, 9),
        (("一把尺子同一个胶水放进托盘",), {4, 7}, 11),
    ],
)
def test_tong_before_a_count_joins_two_things(
    session_zh: SessionFactory,
    desk_zh: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    """同 said between two counted things (on ``DESK_ZH``) is "and": both are moved, neither
    is asked for twice (一支红铅笔 is one pencil, not a count of two)."""
    confirmed(talk(session_zh, *lines, scene=desk_zh), objects, to)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("绿勺子黄勺子都放盒子", {4, 5, 6}, BOX),  # green (both) and yellow
        ("勺子 黄的绿的都放篮子里", {4, 5, 6}, BASKET),
        ("大杯子小杯子都放盒子", {1, 2, 3}, BOX),
    ],
)
def test_two_things_said_side_by_side_are_both_meant(
    session_zh: SessionFactory, shelf: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """Two descriptions of one kind said with no "and" (绿的蓝的都要): a second colour or size
    is a second thing, never one that silently replaces the first."""
    reply = talk(session_zh, say, scene=shelf)[0]
    moved = {o for i in reply.intentions for o in i.objects}
    assert reply.act == "confirm", reply.text
    assert moved == objects and {i.to for i in reply.intentions} == {to}, reply.text


def test_a_colour_after_a_pause_is_no_second_thing(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    """绿勺子……黄的那个: said after a pause, the second colour is a repair, not a second thing
    joined without "and" (that would be "one kind at a time, please")."""
    reply = talk(session_zh, "绿勺子给我放篮子里……黄的那个", scene=shelf)[0]
    assert reply.intentions == () or len(reply.intentions) == 1, reply.text
    assert "分开说" not in reply.text, reply.text


@pytest.mark.parametrize(
    "lines",
    [
        ("红杯子和蓝杯子都放桶里", "没有桶？那篮子"),
        ("绿勺子黄勺子都放桶里", "没桶啊，那就篮子吧"),
    ],
)
def test_a_missing_place_replaced_holds_for_every_part(
    session_zh: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...]
) -> None:
    """Two things joined for one place the table lacks: the substitute the user names after
    the complaint is where both go, not only the first (the second complained again)."""
    replies = talk(session_zh, *lines, scene=shelf)
    assert replies[-1].act == "confirm", [r.text for r in replies]
    assert {i.to for i in replies[-1].intentions} == {BASKET}, replies[-1].text
    assert (
        len(replies[-1].intentions) >= 1
        and len({o for i in replies[-1].intentions for o in i.objects}) >= 2
    )


def test_another_missing_place_is_still_discussed(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    """A later part's own missing place (放柜子里) is not taken for the one replaced."""
    replies = talk(session_zh, "大杯子放桶里，蓝杯子放柜子里", "没有桶？那篮子", scene=shelf)
    assert replies[-1].act != "confirm" or BASKET not in {
        i.to for i in replies[-1].intentions if 3 in i.objects
    }, replies[-1].text
