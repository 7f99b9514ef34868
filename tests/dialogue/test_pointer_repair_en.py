"""A rejection that only points back, between a phrase and its replacement ("the big pot, no,
not that one, the small one"), withdraws the phrase before it: it leaves out the big pot, not
every pot (issue 9 §1, corrections replace; heldout34 h34-en-3-037 said there was no small
diaper)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pot" color="black" shape="cylinder" x="0.40" y="0.20" z="0.66" size="0.14"/>
  <object id="2" name="pot" color="black" shape="cylinder" x="0.45" y="-0.05" z="0.62" size="0.06"/>
  <object id="3" name="lid" color="red" shape="box" x="0.50" y="-0.20" z="0.62" size="0.08"/>
  <object id="4" name="lid" color="blue" shape="box" x="0.55" y="0.10" z="0.62" size="0.08"/>
  <object id="10" name="box" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture
def shelf() -> SemanticMap:
    return parse_map(SHELF)


@pytest.mark.parametrize(
    ("line", "objects"),
    [
        ("The big pot, no, not that one, the small one, goes in the box.", {2}),
        ("put the red lid, sorry, not that one, the blue one, in the box", {4}),
    ],
)
def test_a_pointer_withdraws_the_phrase_before(
    session_en: SessionFactory, shelf: SemanticMap, line: str, objects: set[int]
) -> None:
    (reply,) = talk(session_en, line, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {10}), reply.text
