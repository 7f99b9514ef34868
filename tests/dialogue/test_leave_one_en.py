"""A thing left where it is, said beside a command for one thing ("the small pot goes in the
box, leave the big one where it is"): what the command leaves out, never the thing to move
(issue 9 §2; heldout34 h34-en-1-006 took the big caster, a silent wrong action)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, moves, talk


@pytest.mark.parametrize(
    "line",
    [
        "The small pot goes in the box, leave the big one where it is.",
        "Only the small pot goes in the box, leave the big one.",
        "Put the small pot in the box. Leave the big one alone.",
        "put a pot in the box but leave the big one where it is",
    ],
)
def test_the_thing_left_is_not_moved(
    session_en: SessionFactory, pot_shelf: SemanticMap, line: str
) -> None:
    (reply,) = talk(session_en, line, scene=pot_shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {10}), reply.text
