""" "Where is the orange?" - "put it in the box", 橙子在哪里？- 将佢放入盒子 (issue 9 §1, fragments
answer what was asked): a pronoun said right after an answer, with nothing else of the object,
stands for what the answer was about: "them" all of it, "it" one of it. Said later, or with
an object of its own, it is read as before. On the rows scene (red apples 1-3, green apples 4
and 5, an orange 6; baskets 7 left and 8 right, box 9)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import confirmed, talk


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


@pytest.mark.parametrize(
    ("factory", "lines", "moved", "to"),
    [
        ("session_en", ("where is the orange?", "put it in the box"), {6}, 9),
        ("session_zh", ("橙子在哪里？", "将佢放入盒子"), {6}, 9),
        ("session_zh", ("橙子在哪儿？", "把它放到左边的篮子里"), {6}, 7),
        ("session_zh", ("有几个红苹果？", "把它们放进盒子"), {1, 2, 3}, 9),
        (
            "session_en",
            ("how many green apples are there?", "put them in the right basket"),
            {4, 5},
            8,
        ),
    ],
)
def test_a_pronoun_after_an_answer_is_what_it_was_about(
    request: pytest.FixtureRequest,
    rows: SemanticMap,
    factory: str,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(request.getfixturevalue(factory), *lines, scene=rows), moved, to)


@pytest.mark.parametrize(
    ("factory", "lines"),
    [
        ("session_en", ("how many red apples are there?", "put it in the box")),
        ("session_zh", ("有几个红苹果？", "把它放进盒子")),
    ],
)
def test_it_of_several_asks_which(
    request: pytest.FixtureRequest, rows: SemanticMap, factory: str, lines: tuple[str, ...]
) -> None:
    r = talk(request.getfixturevalue(factory), *lines, scene=rows)[-1]
    assert r.act == "mismatch" and not r.intentions, r.text


def test_an_object_said_with_it_is_that_object(
    request: pytest.FixtureRequest, rows: SemanticMap
) -> None:
    lines = ("where is the orange?", "put the big green apple in the box")
    confirmed(talk(request.getfixturevalue("session_en"), *lines, scene=rows), {5}, 9)
