"""Issue 9 §2 in Chinese, with sentences of our own: exclusion in its several forms, words that
change the meaning and are not acted on, on the rows scene (red apples 1-3 in front, green
apples 4 and 5 and an orange 6 behind; baskets 7 left and 8 right, box 9 at the back)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


def first_reply(factory: SessionFactory, scene: SemanticMap, line: str) -> Reply:
    return factory(scene=scene).step(line)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("苹果除了绿的都搁到盒子里", [1, 2, 3]),  # 除了 … 都, no comma
        ("把红苹果都放进盒子，但是不要最右边那个", [1, 2]),  # a trailing "but not"
        ("红苹果全放到盒子里，不过别拿中间那个", [1, 3]),  # the excluded part has a verb
        ("除了那个橙子，后排的东西都放进盒子", [4, 5]),
    ],
)
def test_exclusion_forms(
    session_zh: SessionFactory, rows: SemanticMap, say: str, moved: list[int]
) -> None:
    r = first_reply(session_zh, rows, say)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved
    assert r.intention.to == 9 and not r.then


@pytest.mark.parametrize(
    ("say", "word"),
    [
        ("把红苹果或者绿苹果放进盒子", "或者"),
        ("要是绿苹果有两个，就都放进盒子", "要是"),
        ("把橙子放进盒子，除非盒子满了", "除非"),
    ],
)
def test_a_meaning_changing_word_is_said_back_and_nothing_moves(
    session_zh: SessionFactory, rows: SemanticMap, say: str, word: str
) -> None:
    r = first_reply(session_zh, rows, say)
    assert r.act == "ask" and r.intention is None
    assert word in r.text


def test_a_polite_if_changes_nothing(session_zh: SessionFactory, rows: SemanticMap) -> None:
    r = first_reply(session_zh, rows, "如果可以的话，把橙子放进盒子")
    assert r.act == "confirm" and r.intention is not None and list(r.intention.objects) == [6]


@pytest.mark.parametrize(
    ("undo", "reading"),
    [
        ("放回去，放右边的篮子", "undo, then"),  # an undo and a new destination in one utterance
        ("撤销，改放到右边的篮子里", "undo, then"),
        ("把它放回去，然后把绿苹果放到右边的篮子里", "undo, then how many"),
        ("把它放回去吧", "undo"),  # the undo alone
        ("把那个苹果放回去", "undo"),  # what is put back, said before the undo
        ("把大红苹果放回原处", "undo"),
        ("把绿苹果放回去", "said back"),  # names what was not moved: not this undo
    ],
)
def test_an_undo_with_more_in_it_does_not_drop_the_rest(
    session_zh: SessionFactory, undo: str, reading: str
) -> None:
    s = session_zh()
    s.step("把大红苹果放到左边的篮子里")
    assert s.step("是的").act == "execute"
    r = s.step(undo)
    if reading == "said back":
        assert r.act == "ask" and r.intention is None and not r.then, r.text
    elif reading == "undo":
        assert r.act == "confirm" and [i.act for i in r.intentions] == ["return"], r.text
    else:  # issue 9 §2: confirmed together, the undo first
        if reading.endswith("how many"):  # a bare noun leaves the number open: asked first
            assert r.act == "ask" and "Obj_qty" in r.slots, r.text
            r = s.step("两个都要")
        assert r.act == "confirm" and [i.act for i in r.intentions] == ["return", "sort"], r.text
        assert r.intentions[1].to == 7 and "先" in r.text
