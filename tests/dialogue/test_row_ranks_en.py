"""Ranks in a row with no noun (issue 9 §1, location that combines), on a table of our own:
an ordinal counted from the other end ("the second to last", "the last but one",
"penultimate"), a rank said before the side it counts from ("the second one on the right"),
and "the one" before its ordinal ("the one second from the left"); "a second" and "one
second" stay no rank."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row, left to right: mugs white 1, red 2, white 3, blue 4, green 5; back row, left to
#: right: bottles 6 (green), 7 (clear), 8 (brown), 9 (green); a tray on the left (10), a
#: basket on the right (11)
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="white" shape="cylinder" x="0.32" y="0.24" z="0.66" size="0.08"/>
  <object id="2" name="mug" color="red" shape="cylinder" x="0.32" y="0.12" z="0.66" size="0.08"/>
  <object id="3" name="mug" color="white" shape="cylinder" x="0.32" y="0.00" z="0.66" size="0.08"/>
  <object id="4" name="mug" color="blue" shape="cylinder" x="0.32" y="-0.12" z="0.66" size="0.08"/>
  <object id="5" name="mug" color="green" shape="cylinder" x="0.32" y="-0.24" z="0.66" size="0.08"/>
  <object id="6" name="bottle" color="green" shape="cylinder" x="0.56" y="0.18" z="0.70" size="0.15"/>
  <object id="7" name="bottle" color="white" shape="cylinder" x="0.56" y="0.06" z="0.70" size="0.15"/>
  <object id="8" name="bottle" color="brown" shape="cylinder" x="0.56" y="-0.06" z="0.70" size="0.15"/>
  <object id="9" name="bottle" color="green" shape="cylinder" x="0.56" y="-0.18" z="0.70" size="0.15"/>
  <object id="10" name="tray" color="grey" shape="box" x="0.42" y="0.55" z="0.65" size="0.25"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.42" y="-0.55" z="0.65" size="0.25"/>
</semantic_map>
"""
TRAY, BASKET = 10, 11


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("put the second-to-last one in the front row into the basket", 4, BASKET),
        ("the last but one in the back row goes in the tray", 8, TRAY),
        ("Put the penultimate mug in the tray.", 4, TRAY),
        ("move the third to last bottle to the basket", 7, BASKET),
        ("the one second from the left in the back row, into the basket", 7, BASKET),
        ("put the second one on the right in the front row in the basket", 4, BASKET),
        ("the next to last one on the left of the back row into the tray", 7, TRAY),
        ("put the middle one in the front row into the basket", 3, BASKET),
        ("the one on the far left of the back row goes in the tray", 6, TRAY),
    ],
)
def test_a_rank_in_a_row(
    session_en: SessionFactory, shelf: SemanticMap, say: str, meant: int, to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=shelf)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({meant}, {to})


@pytest.mark.parametrize(
    "say", ["wait a second, put the red mug in the tray", "one second - the red mug into the tray"]
)
def test_a_second_of_time_is_no_rank(
    session_en: SessionFactory, shelf: SemanticMap, say: str
) -> None:
    _, done = talk(session_en, say, "yes", scene=shelf)
    assert moves(done) == ({2}, {TRAY})
