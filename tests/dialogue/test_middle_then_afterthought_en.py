"""The middle one, then a colour said after it (heldout31 h31-en-1-005: "the middle tag you
know the white one in the middle put that in the box"): the middle is of what its own phrase
names (the tags), the colour said afterwards is of the one it picks. Before, the colour was
taken for the group's ("the middle one of the white tags", two: no middle) and the robot
asked which white tag. Said with "middle" in one phrase ("the middle white tag") the colour
still names the group."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: five tags in a row, left to right white 1, yellow 2, white 3, green 4, yellow 5; a box 6
_ROW = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="tag" color="white" shape="box" x="0.30" y="0.26" z="0.66" size="0.07"/>
  <object id="2" name="tag" color="yellow" shape="box" x="0.30" y="0.13" z="0.66" size="0.07"/>
  <object id="3" name="tag" color="white" shape="box" x="0.30" y="0.00" z="0.66" size="0.07"/>
  <object id="4" name="tag" color="green" shape="box" x="0.30" y="-0.13" z="0.66" size="0.07"/>
  <object id="5" name="tag" color="yellow" shape="box" x="0.30" y="-0.26" z="0.66" size="0.07"/>
  <object id="6" name="box" color="brown" shape="box" x="0.60" y="0.45" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def row() -> SemanticMap:
    return parse_map(_ROW)


@pytest.mark.parametrize(
    "say",
    [
        "the middle tag you know the white one in the middle put that in the box",
        "the middle tag, the white one, put that in the box",
        "put the middle tag, the white one, in the box",
    ],
)
def test_a_colour_said_after_the_middle_one_is_of_that_one(
    session_en: SessionFactory, row: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=row)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({3}, {6}), proposal.text


def test_a_colour_said_with_middle_still_names_the_group(
    session_en: SessionFactory, row: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the middle white tag in the box", scene=row)
    assert reply.act == "mismatch" and not reply.intentions, reply.text


def test_an_afterthought_the_middle_one_lacks_is_not_taken(
    session_en: SessionFactory, row: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the middle tag, the yellow one, in the box", scene=row)
    assert reply.act == "mismatch" and not reply.intentions, reply.text
