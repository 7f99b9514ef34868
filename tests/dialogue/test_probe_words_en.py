"""Words found wanting by probing English requests of our own (issue 9 §2, a word that changes
the meaning is never ignored): "save" and "barring" leave out what follows them as "except"
does ("all the mugs save the red one" took the red mug), and "scratch that" / "strike that"
take back what was proposed as "forget that" does (it asked which green thing)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk
from tests.dialogue.test_row_ranks_en import _SHELF, BASKET, TRAY


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("all the mugs save the red one into the tray", {1, 3, 4, 5}, TRAY),
        ("Put all the mugs barring the white ones in the basket.", {2, 4, 5}, BASKET),
        ("every bottle save for the brown one goes in the tray", {6, 7, 9}, TRAY),
    ],
)
def test_left_out(
    session_en: SessionFactory, shelf: SemanticMap, say: str, meant: set[int], to: int
) -> None:
    _, done = talk(session_en, say, "yes", scene=shelf)
    assert moves(done) == (meant, {to})


@pytest.mark.parametrize(
    ("change", "meant", "to"),
    [
        ("scratch that, the green one", {5}, TRAY),
        ("strike that, the basket", {4}, BASKET),
        ("Scratch that. The red one.", {2}, TRAY),
    ],
)
def test_taken_back(
    session_en: SessionFactory, shelf: SemanticMap, change: str, meant: set[int], to: int
) -> None:
    replies = talk(session_en, "put the blue mug in the tray", change, "yes", scene=shelf)
    assert replies[1].act == "confirm", replies[1].text
    assert moves(replies[2]) == (meant, {to})
