"""A size said as a superlative picks the one most so (issue 9 §1 "the biggest"), on the kitchen
scene: pears 1 (big green, 0.095 m), 2 (small green) and 3 (big yellow, 0.090 m); the small red
tomatoes 7 and 8 are the same size."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import talk


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "kitchen.xml")


@pytest.mark.parametrize(
    ("factory", "lines"),
    [
        ("session_zh", ("把最大的梨放托盘上", "对")),
        ("session_en", ("put the biggest pear on the tray", "yes")),
        ("session_en", ("put the largest of the pears on the tray", "yes")),
    ],
)
def test_the_biggest_is_the_largest_of_the_big_ones(
    request: pytest.FixtureRequest, kitchen: SemanticMap, factory: str, lines: tuple[str, ...]
) -> None:
    first, done = talk(request.getfixturevalue(factory), *lines, scene=kitchen)
    assert first.act == "confirm", first.text
    assert done.intention is not None and list(done.intention.objects) == [1]


@pytest.mark.parametrize(
    ("factory", "say"),
    [
        ("session_zh", "最大的梨在哪"),
        ("session_zh", "哪个梨最大"),
        ("session_en", "where is the biggest pear?"),
        ("session_en", "which pear is the biggest?"),
    ],
)
def test_questions_about_the_biggest(
    request: pytest.FixtureRequest, kitchen: SemanticMap, factory: str, say: str
) -> None:
    (r,) = talk(request.getfixturevalue(factory), say, scene=kitchen)
    assert r.act == "inform" and r.answer == {"objects": [1]}, r.text


@pytest.mark.parametrize(
    ("factory", "say"),
    [("session_zh", "把大梨放托盘上"), ("session_en", "put the big pear on the tray")],
)
def test_big_without_most_still_asks(
    request: pytest.FixtureRequest, kitchen: SemanticMap, factory: str, say: str
) -> None:
    """Two pears are big: "the big pear" does not single one out."""
    (r,) = talk(request.getfixturevalue(factory), say, scene=kitchen)
    assert r.act in ("ask", "mismatch"), r.text
