"""Chinese negation and exclusion that withdraw what they name (issue 9 §1 corrections, §2
exclusion), on the rows scene: red apples 1-3 (front row), green apples 4 (small) and 5 (big)
and an orange 6 (back row), baskets 7 (left) and 8 (right), box 9."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


@pytest.mark.parametrize(
    "answer",
    ["不是黄的，我说的是大的那个", "不是黄色的那个，是大的", "不要黄的，大的"],
)
def test_a_negated_colour_after_a_where_question_is_withdrawn(
    session_zh: SessionFactory, rows: SemanticMap, answer: str
) -> None:
    """heldout4 zh 4-004: the colour complained about and then negated is no longer asked."""
    complaint, r = talk(session_zh, "黄苹果在哪儿？", answer, scene=rows)
    assert complaint.act == "mismatch" and "Obj_color" in complaint.slots
    assert r.act == "inform", r.text
    assert r.answer == {"objects": [5]}


@pytest.mark.parametrize("answer", ["不要红的", "不是红色的那个", "除了红的", "除了红的以外"])
def test_leaving_a_colour_out_of_a_question(
    session_zh: SessionFactory, rows: SemanticMap, answer: str
) -> None:
    which, r = talk(session_zh, "苹果在哪儿？", answer, scene=rows)
    assert which.act == "mismatch", which.text
    assert r.act == "inform" and "红" not in r.text, r.text  # only the green ones
    assert r.answer is not None and sorted(r.answer["objects"]) == [4, 5]


@pytest.mark.parametrize(
    ("say", "objects"),
    [
        ("除了苹果还有什么", [6]),
        ("除了红苹果，桌上还有什么", [4, 5, 6]),
        ("除了橙子桌上都有什么", [1, 2, 3, 4, 5]),
    ],
)
def test_an_exclusion_in_a_question(
    session_zh: SessionFactory, rows: SemanticMap, say: str, objects: list[int]
) -> None:
    (r,) = talk(session_zh, say, scene=rows)
    assert r.act == "inform", r.text
    assert r.answer is not None and sorted(r.answer["objects"]) == objects


def test_a_bare_exclusion_answers_how_many(session_zh: SessionFactory, rows: SemanticMap) -> None:
    *_, r = talk(session_zh, "把苹果放进左边的篮子", "除了红的", scene=rows)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == [4, 5]


def test_a_negated_name_is_replaced_not_excluded(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    """不要红的苹果，要绿的: the rejected phrase names a thing, the new one replaces it."""
    s = session_zh(scene=rows)
    p = s.language.parse("不要红的苹果，要绿的", s.vocab)
    assert p.exclude is None and p.obj.color == "green"
    assert s.language.parse("不是大的，是小的", s.vocab).exclude is not None


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("红苹果都放右边，中间那个不要", [1, 3], 8),
        ("大的除外，其他苹果都放左边", [1, 2, 3, 4], 7),
        ("把苹果放进盒子，绿的不要", [1, 2, 3], 9),
        ("青苹果都放盒子里，大的别放", [4], 9),
    ],
)
def test_what_is_left_out_can_be_said_before_the_marker(
    session_zh: SessionFactory, rows: SemanticMap, say: str, objects: list[int], to: int
) -> None:
    """中间那个不要, 大的除外: the clause that ends with the marker is what is left out."""
    (r,) = talk(session_zh, say, scene=rows)
    assert r.act == "confirm", r.text
    assert r.intention is not None
    assert (sorted(r.intention.objects), r.intention.to) == (objects, to)


def test_no_size_is_no_rejection(session_zh: SessionFactory, rows: SemanticMap) -> None:
    """没有大小 says what there is not (no size), not what is unwanted."""
    s = session_zh(scene=rows)
    assert s.language.parse("香蕉没有大小，随便哪根", s.vocab).exclude is None
    assert s.language.parse("没有红的", s.vocab).exclude is None
