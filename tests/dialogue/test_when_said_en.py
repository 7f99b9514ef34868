"""When the task is to be done, said with it (heldout45 h45-en-1-014 "Every spool on the table
goes in the left basket tonight"): "today", "tonight", "this morning", "for now" say when,
nothing of what is moved or where. Before, the robot said it did not understand 'tonight'
and did nothing."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: spools blue 1 and yellow 2; a basket 3
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spool" color="blue" shape="cylinder" x="0.35" y="0.15" z="0.66" size="0.07"/>
  <object id="2" name="spool" color="yellow" shape="cylinder" x="0.35" y="-0.05" z="0.66" size="0.07"/>
  <object id="3" name="basket" color="brown" shape="box" x="0.40" y="0.45" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    "say",
    [
        "Every spool on the table goes in the basket tonight",
        "put all the spools in the basket today, please",
        "This morning I'd like all the spools in the basket",
        "all the spools into the basket for now",
    ],
)
def test_when_is_no_part_of_the_request(
    session_en: SessionFactory, table: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1, 2}, {3}), proposal.text
