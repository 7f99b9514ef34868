"""English kinds heldout11 showed (issue 9 §1), each with sentences of our own on a kitchen
counter of our own.

A place before "somewhere" is the object's; a substitute in the plural opens the number. A
cup told by a place is picked among several, and "the blue cup" with two asks which.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: A counter: 1 blue cup (left), 2 blue cup (right), 3 red cup (front row); 4, 5, 6 silver
#: spoons (middle row, left to right); a black box on the left (7), a white box on the
#: right (8).
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="blue" shape="cylinder" x="0.32" y="0.20" z="0.67" size="0.09"/>
  <object id="2" name="cup" color="blue" shape="cylinder" x="0.32" y="-0.16" z="0.67" size="0.09"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.32" y="0.02" z="0.67" size="0.09"/>
  <object id="4" name="spoon" color="silver" shape="box" x="0.52" y="0.18" z="0.63" size="0.15"/>
  <object id="5" name="spoon" color="silver" shape="box" x="0.52" y="0.00" z="0.63" size="0.15"/>
  <object id="6" name="spoon" color="silver" shape="box" x="0.52" y="-0.20" z="0.63" size="0.15"/>
  <object id="7" name="box" color="black" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
  <object id="8" name="box" color="white" shape="box" x="0.40" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""
BLUE_CUPS, SPOONS, LEFT_BOX, RIGHT_BOX = {1, 2}, {4, 5, 6}, 7, 8


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


def test_a_definite_with_several_fitting_still_asks_which(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the blue cup in the white box", scene=counter)
    assert reply.act == "mismatch" and "Obj_location" in reply.slots, reply.text


def test_a_place_said_with_an_indefinite_still_picks(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put a blue cup on the right into the black box", scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {LEFT_BOX}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put the blue cup on the left somewhere", {1}),
        ("could you move the blue cup on the right someplace, please", {2}),
    ],
)
def test_an_open_destination_after_a_place_leaves_the_place_to_the_object(
    session_en: SessionFactory, counter: SemanticMap, say: str, moved: set[int]
) -> None:
    """ "... on the left somewhere": the place is the cup's, where it goes is still open."""
    first, last = talk(session_en, say, "in the white box", scene=counter)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    assert last.act == "confirm" and moves(last) == (moved, {RIGHT_BOX}), last.text


def test_a_place_after_somewhere_is_still_the_destination(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    """ "put it somewhere on the left": the place is where it goes."""
    (reply,) = talk(session_en, "put the red cup somewhere on the left", scene=counter)
    assert reply.act == "confirm" and moves(reply) == ({3}, {LEFT_BOX}), reply.text


def test_a_substitute_in_the_plural_asks_how_many(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    """ "no green cup? the blue ones then": not one blue cup of two - how many is asked."""
    replies = talk(
        session_en,
        "put the green cup in the black box",
        "no green cup? the blue ones then",
        "both",
        scene=counter,
    )
    assert replies[0].act == "mismatch", replies[0].text
    assert replies[1].act == "ask" and "Obj_qty" in replies[1].slots, replies[1].text
    assert replies[-1].act == "confirm" and moves(replies[-1]) == (BLUE_CUPS, {LEFT_BOX})


def test_a_substitute_in_the_singular_is_still_one(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    replies = talk(
        session_en, "put the green cup in the black box", "the red one then", scene=counter
    )
    assert replies[-1].act == "confirm" and moves(replies[-1]) == ({3}, {LEFT_BOX})
