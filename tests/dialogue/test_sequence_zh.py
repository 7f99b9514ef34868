"""Chinese sequencing and naming several kinds (issue 9 §2 several commands), on the crowded
scene: lemon 11, red can 12, blue cube 13; baskets 14 (left), 15 (middle, at the back), 16
(right)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def crowded() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "crowded.xml")


def test_zuihou_is_finally_not_the_back(session_zh: SessionFactory, crowded: SemanticMap) -> None:
    """最后把蓝方块放左边篮子: "finally", not the backmost basket or cube."""
    (r,) = talk(
        session_zh,
        "先把柠檬放中间篮子，然后把罐子放右边篮子，最后把蓝方块放左边篮子",
        scene=crowded,
    )
    assert r.act == "confirm", r.text
    tasks = [(r.intention.objects, r.intention.to)] if r.intention else []
    tasks += [(i.objects, i.to) for i in r.then]
    assert [(list(o), t) for o, t in tasks] == [([11], 15), ([12], 16), ([13], 14)]
    assert "后面" not in r.text, r.text


@pytest.mark.parametrize(
    ("say", "to"), [("最后面的苹果放左边篮子", 14), ("最后那个苹果放右边篮子", 16)]
)
def test_zuihou_with_a_noun_is_the_back(
    session_zh: SessionFactory, crowded: SemanticMap, say: str, to: int
) -> None:
    (r,) = talk(session_zh, say, scene=crowded)
    assert r.intention is not None and (list(r.intention.objects), r.intention.to) == ([5], to)


def test_two_kinds_are_each_named(session_zh: SessionFactory, crowded: SemanticMap) -> None:
    (r,) = talk(session_zh, "把柠檬和罐子都放到右边篮子", scene=crowded)
    assert r.intention is not None and sorted(r.intention.objects) == [11, 12]
    assert "罐子" in r.text and "两个柠檬" not in r.text, r.text


@pytest.mark.parametrize(
    ("say", "count"),
    [
        ("把红苹果一个一个放进右边篮子", 5),
        ("苹果一个不留全放右边篮子", 8),
        ("红苹果挨个放进右边篮子", 5),
    ],
)
def test_one_by_one_is_every_one(
    session_zh: SessionFactory, crowded: SemanticMap, say: str, count: int
) -> None:
    """一个一个 / 一个不留 / 挨个: every one of them (five red apples, eight apples), not one."""
    (r,) = talk(session_zh, say, scene=crowded)
    assert r.act == "confirm", r.text
    assert r.intention is not None and len(r.intention.objects) == count
