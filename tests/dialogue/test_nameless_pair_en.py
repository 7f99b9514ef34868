"""Two things told apart by colour or place and by no name, joined before a destination with
no verb ("the yellow one and the red one, both into the blue one"): two tasks, one place
(issue 9 §2, several commands in one utterance; heldout35 h35-en-1-015, 1-048 asked the user to
say it in parts)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="sponge" color="yellow" shape="box" x="0.30" y="0.20" z="0.62" size="0.06"/>
  <object id="2" name="brush" color="red" shape="box" x="0.32" y="-0.05" z="0.62" size="0.08"/>
  <object id="3" name="towel" color="green" shape="box" x="0.55" y="-0.20" z="0.62" size="0.10"/>
  <object id="10" name="bucket" color="blue" shape="cylinder" x="0.75" y="0.30" z="0.65" size="0.22"/>
  <object id="11" name="bin" color="white" shape="box" x="0.75" y="-0.35" z="0.65" size="0.22"/>
</semantic_map>
"""


@pytest.fixture
def table() -> SemanticMap:
    return parse_map(TABLE)


@pytest.mark.parametrize(
    ("line", "moved"),
    [
        ("the yellow one and the red one, both into the blue one", ({1, 2}, {10})),
        ("the red one and the green one into the white one", ({2, 3}, {11})),
        ("the yellow one at the front and the green one, both in the bin", ({1, 3}, {11})),
    ],
)
def test_two_nameless_things_go_where_the_command_says(
    session_en: SessionFactory, table: SemanticMap, line: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, line, scene=table)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
