"""A thing left where it is, said beside a command for one thing ("the small pot goes in the
box, leave the big one where it is"): what the command leaves out, never the thing to move
(issue 9 §2; heldout34 h34-en-1-006 took the big caster, a silent wrong action)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pot" color="black" shape="cylinder" x="0.40" y="0.20" z="0.66" size="0.14"/>
  <object id="2" name="pot" color="black" shape="cylinder" x="0.45" y="-0.05" z="0.62" size="0.06"/>
  <object id="3" name="lid" color="red" shape="box" x="0.50" y="-0.20" z="0.62" size="0.08"/>
  <object id="10" name="box" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture
def shelf() -> SemanticMap:
    return parse_map(SHELF)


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
    session_en: SessionFactory, shelf: SemanticMap, line: str
) -> None:
    (reply,) = talk(session_en, line, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {10}), reply.text
