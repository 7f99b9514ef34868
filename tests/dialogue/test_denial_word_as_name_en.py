"""A denial word that names the scene's things (heldout45, a tailor's table of fabric scraps:
h45-en-2-011 "The white scrap goes in the bowl", h45-en-4-023 "The pink scrap, the one with
the rosebuds, put it away"): said as a noun ("the pink scrap", "Scrap."), "scrap" is the
scraps, not "scrap that" (forget it). Before, it was read as a denial: the name was lost
("How many white objects?") and the request taken for a correction. As a verb it still
takes back what follows ("scrap the blue one")."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: scraps pink 1, blue 2, white 3; a white button 4; a bowl 5 and a box 6
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="scrap" color="pink" shape="box" x="0.30" y="0.24" z="0.68" size="0.12"/>
  <object id="2" name="scrap" color="blue" shape="box" x="0.30" y="0.08" z="0.68" size="0.12"/>
  <object id="3" name="scrap" color="white" shape="box" x="0.30" y="-0.08" z="0.68" size="0.12"/>
  <object id="4" name="button" color="white" shape="cylinder" x="0.45" y="0.00" z="0.64" size="0.03"/>
  <object id="5" name="bowl" color="green" shape="cylinder" x="0.70" y="0.40" z="0.65" size="0.20"/>
  <object id="6" name="box" color="pink" shape="box" x="0.40" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("The white scrap goes in the bowl, I'll wash it later.", {3}, 5),
        ("put the pink scrap in the box", {1}, 6),
        ("Scrap in the box, the blue one.", {2}, 6),
        ("all the scraps into the bowl", {1, 2, 3}, 5),
    ],
)
def test_the_word_said_as_a_noun_names_the_things(
    session_en: SessionFactory, table: SemanticMap, say: str, meant: set[int], to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {to}), proposal.text


def test_an_answer_naming_the_things_is_no_denial(
    session_en: SessionFactory, table: SemanticMap
) -> None:
    asked, proposal, done = talk(
        session_en, "put the white one in the bowl", "the white scrap", "yes", scene=table
    )
    assert asked.act == "mismatch", asked.text
    assert moves(done) == ({3}, {5}), proposal.text


def test_the_word_said_as_a_verb_still_takes_back(
    session_en: SessionFactory, table: SemanticMap
) -> None:
    proposal, done = talk(
        session_en, "scrap the blue one, just the pink scrap into the box", "yes", scene=table
    )
    assert moves(done) == ({1}, {6}), proposal.text
