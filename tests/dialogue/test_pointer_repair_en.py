"""A rejection that only points back, between a phrase and its replacement ("the big pot, no,
not that one, the small one"), withdraws the phrase before it: it leaves out the big pot, not
every pot (issue 9 §1, corrections replace; heldout34 h34-en-3-037 said there was no small
diaper)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, moves, talk


@pytest.mark.parametrize(
    ("line", "objects"),
    [
        ("The big pot, no, not that one, the small one, goes in the box.", {2}),
        ("put the red lid, sorry, not that one, the blue one, in the box", {4}),
    ],
)
def test_a_pointer_withdraws_the_phrase_before(
    session_en: SessionFactory, pot_shelf: SemanticMap, line: str, objects: set[int]
) -> None:
    (reply,) = talk(session_en, line, scene=pot_shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {10}), reply.text
