""" "Any", 随便, 哪个都行 said of the container or of the objects (issue 9): the robot chooses
and says what it chose, in both languages, on the rows scene (red apples 1-3, green apples 4
and 5, an orange 6; baskets 7 left and 8 right, box 9)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


@pytest.mark.parametrize(
    ("factory", "lines"),
    [
        ("session_zh", ("把红苹果都放进篮子", "随便")),
        ("session_zh", ("把红苹果都放进篮子", "哪个都行")),
        ("session_zh", ("把红苹果都放进篮子", "哪个篮子都可以")),
        ("session_zh", ("把红苹果都收起来", "放哪都行")),
        ("session_en", ("put all the red apples in a basket", "whichever")),
        ("session_en", ("put all the red apples in a basket", "any basket is fine")),
        ("session_en", ("put all the red apples away", "wherever you like")),
    ],
)
def test_any_container_is_chosen_and_named(
    request: pytest.FixtureRequest, rows: SemanticMap, factory: str, lines: tuple[str, ...]
) -> None:
    *_, r = talk(request.getfixturevalue(factory), *lines, scene=rows)
    assert r.act == "confirm", r.text
    assert r.intention is not None and r.intention.to in (7, 8, 9)
    assert sorted(r.intention.objects) == [1, 2, 3]
    basket = "篮子" if factory == "session_zh" else "basket"
    if r.intention.to in (7, 8):
        assert basket in r.text


@pytest.mark.parametrize(
    ("factory", "lines", "count"),
    [
        ("session_zh", ("把一个红苹果放进右边的篮子", "随便哪个"), 1),
        ("session_zh", ("两个红苹果放到左边篮子", "随便"), 2),
        # ("a red apple" lets the robot choose at once: test_heldout11_kinds_en)
        ("session_en", ("put the red apple in the right basket", "any of them"), 1),
    ],
)
def test_any_object_is_chosen_and_said(
    request: pytest.FixtureRequest,
    rows: SemanticMap,
    factory: str,
    lines: tuple[str, ...],
    count: int,
) -> None:
    which, r = talk(request.getfixturevalue(factory), *lines, scene=rows)
    assert which.act == "mismatch", which.text
    assert r.act == "confirm", r.text
    assert r.intention is not None and len(r.intention.objects) == count
    assert set(r.intention.objects) <= {1, 2, 3}
    # which ones were taken is said, by place: "I'll take the ... at the front left"
    assert any(w in r.text for w in ("前方", "front")), r.text


def test_any_said_of_the_objects_does_not_choose_the_container(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    """随便哪个 about the apple leaves "which basket?" to be asked."""
    *_, r = talk(session_zh, "把一个红苹果放进篮子", "随便哪个", scene=rows)
    assert r.act == "ask" and "Des_location" in r.slots, r.text


def test_any_answering_how_many_is_one(session_zh: SessionFactory, rows: SemanticMap) -> None:
    ask, r = talk(session_zh, "把青苹果放进盒子", "哪个都行", scene=rows)
    assert ask.act == "ask" and "Obj_qty" in ask.slots, ask.text
    assert r.act == "confirm" and r.intention is not None, r.text
    assert len(r.intention.objects) == 1 and set(r.intention.objects) <= {4, 5}


def test_both_answers_which_one_of_a_question(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    """青苹果在哪 - 两个都要: a number answers "which one?", even said with 要."""
    which, r = talk(session_zh, "青苹果在哪", "两个都要", scene=rows)
    assert which.act == "mismatch", which.text
    assert r.act == "inform" and r.answer is not None, r.text
    assert sorted(r.answer["objects"]) == [4, 5]
