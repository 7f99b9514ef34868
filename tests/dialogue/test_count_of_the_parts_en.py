"""A number said of the parts together, before them (heldout32 h32-en-4-015: "how many
bunnies?" - "both, the brown and the white one out here"): said apart ("both, …", "two: …")
or of a singular part ("both the brown bunny and the white one"), it counts the parts, one
each. Before, it was taken for the first part's own number ("There are not enough brown
bunnies") and the robot never got past it. A number of a plural part is still that part's
("two red robots and the blue one")."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: bunnies brown 1 and white 2 on the table; robots red 3, red 4, blue 5; baskets left 6
#: (a white bunny 8 in it) and right 7
_TOYS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="bunny" color="brown" shape="box" x="0.60" y="0.25" z="0.69" size="0.14"/>
  <object id="2" name="bunny" color="white" shape="box" x="0.60" y="0.08" z="0.69" size="0.14"/>
  <object id="3" name="robot" color="red" shape="box" x="0.40" y="0.20" z="0.67" size="0.09"/>
  <object id="4" name="robot" color="red" shape="box" x="0.40" y="0.05" z="0.67" size="0.09"/>
  <object id="5" name="robot" color="blue" shape="box" x="0.40" y="-0.10" z="0.67" size="0.09"/>
  <object id="6" name="basket" color="yellow" shape="box" x="0.38" y="0.53" z="0.65" size="0.28"/>
  <object id="7" name="basket" color="yellow" shape="box" x="0.38" y="-0.53" z="0.65" size="0.28"/>
  <object id="8" name="bunny" color="white" shape="box" x="0.37" y="0.54" z="0.69" size="0.14"/>
</semantic_map>
"""
RIGHT = 7


@pytest.fixture(scope="module")
def toys() -> SemanticMap:
    return parse_map(_TOYS)


@pytest.mark.parametrize(
    "answer",
    [
        "both, the brown and the white one out here",
        "two, the brown one and the white one",
        "both: the brown one and the white one",
    ],
)
def test_a_number_said_before_the_parts_counts_them(
    session_en: SessionFactory, toys: SemanticMap, answer: str
) -> None:
    *_, proposal, done = talk(
        session_en, "Put bunnies in the right basket.", answer, "yes", scene=toys
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1, 2}, {RIGHT}), proposal.text


@pytest.mark.parametrize(
    "say",
    [
        "both the brown bunny and the white one in the right basket",
        "both, the brown bunny and the white one, into the right basket",
    ],
)
def test_a_number_said_of_a_singular_part_counts_the_parts(
    session_en: SessionFactory, toys: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=toys)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1, 2}, {RIGHT}), proposal.text


def test_a_number_of_a_plural_part_is_its_own(
    session_en: SessionFactory, toys: SemanticMap
) -> None:
    proposal, done = talk(
        session_en, "two red robots and the blue one in the right basket", "yes", scene=toys
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({3, 4, 5}, {RIGHT}), proposal.text
