""" "How many apples?" - "two", 两个 (issue 9 §1, fragments answer what was asked): a number
given as the answer, of a kind already named and with nothing that tells which, counts some
off; any of those that fit will do, and the reply says which ones the robot took (the rule:
``Turns._count_of_a_kind``); a number said with a colour takes that colour. On the rows scene (red apples
1-3, green apples 4 and 5, an orange 6; baskets 7 left and 8 right, box 9)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import talk


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


@pytest.mark.parametrize(
    ("factory", "lines", "count"),
    [
        ("session_zh", ("苹果放进盒子", "两个"), 2),
        ("session_zh", ("把苹果拿到盒子里", "拿三个"), 3),
        ("session_zh", ("苹果", "两个", "盒子"), 2),
        ("session_en", ("apples into the box", "two"), 2),
        ("session_en", ("put apples in the box", "three of them"), 3),
    ],
)
def test_a_number_answered_counts_any_off(
    request: pytest.FixtureRequest,
    rows: SemanticMap,
    factory: str,
    lines: tuple[str, ...],
    count: int,
) -> None:
    *_, r = talk(request.getfixturevalue(factory), *lines, scene=rows)
    assert r.act == "confirm", r.text
    assert r.intention is not None and r.intention.to == 9
    assert len(r.intention.objects) == count
    assert set(r.intention.objects) <= {1, 2, 3, 4, 5}


@pytest.mark.parametrize(
    ("factory", "lines"),
    [
        ("session_zh", ("苹果放进盒子", "两个绿的")),
        ("session_en", ("apples into the box", "two green ones")),
    ],
)
def test_a_number_with_a_colour_takes_that_colour(
    request: pytest.FixtureRequest, rows: SemanticMap, factory: str, lines: tuple[str, ...]
) -> None:
    *_, r = talk(request.getfixturevalue(factory), *lines, scene=rows)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == [4, 5]
