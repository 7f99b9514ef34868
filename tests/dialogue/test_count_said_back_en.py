"""A count said back before a pick (heldout32 h32-en-2-027, heldout40 h40-en-4-011): asked
which of several things, the user first says how many there are, the number the robot
found ("four wheels, no middle, fair enough. the second from the right", "hmm, two only;
then the one on the left side"), then picks one. Before, that count was taken for a new
number wanted ("Got it: four instead of one"), and the pick was never read."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: four pegs in a row (no middle), left to right 1 red, 2 blue, 3 red, 4 green; two red cups
#: 5 (left) and 6 (right) behind them; a box 7
_PEGS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="peg" color="red" shape="cylinder" x="0.30" y="0.24" z="0.64" size="0.04"/>
  <object id="2" name="peg" color="blue" shape="cylinder" x="0.30" y="0.08" z="0.64" size="0.04"/>
  <object id="3" name="peg" color="red" shape="cylinder" x="0.30" y="-0.08" z="0.64" size="0.04"/>
  <object id="4" name="peg" color="green" shape="cylinder" x="0.30" y="-0.24" z="0.64" size="0.04"/>
  <object id="5" name="cup" color="red" shape="cylinder" x="0.50" y="0.15" z="0.67" size="0.09"/>
  <object id="6" name="cup" color="red" shape="cylinder" x="0.50" y="-0.15" z="0.67" size="0.09"/>
  <object id="7" name="box" color="brown" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""
BOX = 7


@pytest.fixture(scope="module")
def pegs() -> SemanticMap:
    return parse_map(_PEGS)


@pytest.mark.parametrize(
    ("say", "answer", "meant"),
    [
        (
            "put the middle peg in the box",
            "four pegs, no middle, fair enough. the second from the right",
            {3},
        ),
        ("put the middle peg in the box", "four, ok. the leftmost one", {1}),
        ("put the red cup in the box", "hmm, two only; then the one on the left side", {5}),
        ("put the red cup in the box", "oh, two cups. the right one", {6}),
    ],
)
def test_the_count_found_said_back_is_no_number_wanted(
    session_en: SessionFactory, pegs: SemanticMap, say: str, answer: str, meant: set[int]
) -> None:
    asked, proposal, done = talk(session_en, say, answer, "yes", scene=pegs)
    assert asked.act == "mismatch", asked.text
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {BOX}), proposal.text


def test_another_count_is_still_a_number_wanted(
    session_en: SessionFactory, pegs: SemanticMap
) -> None:
    # asked which red cup, "both" is a number of its own (not the two it found said back)
    _, proposal, done = talk(session_en, "put the red cup in the box", "both", "yes", scene=pegs)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({5, 6}, {BOX}), proposal.text
