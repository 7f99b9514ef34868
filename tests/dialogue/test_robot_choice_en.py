"""The robot's own choice, and the correction of it (issue 9 §1, English).

A singular indefinite ("a pencil", "one mug") with several fitting lets the robot choose: it
takes one (the nearest) and says which, instead of asking "which one?". When the robot chose
one side of the proposal itself, a bare correction at the confirmation ("no, the other one",
"not that one", "another one", "the other pencil") turns down that choice, not the side the
user said: the robot takes another of those that fit and says which, the rest of the proposal
unchanged. Words that can only name a container ("the other tray") still change the
container. A shelf of our own: three look-alike pencils, two mugs, two trays.
"""

from __future__ import annotations

import itertools

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: 1, 2, 3 yellow pencils in a row (left to right); 4 green mug (back left), 5 black mug (front
#: right); a blue tray on the left (6), a grey tray on the right (7).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pencil" color="yellow" shape="box" x="0.40" y="0.15" z="0.63" size="0.14"/>
  <object id="2" name="pencil" color="yellow" shape="box" x="0.40" y="0.00" z="0.63" size="0.14"/>
  <object id="3" name="pencil" color="yellow" shape="box" x="0.40" y="-0.15" z="0.63" size="0.14"/>
  <object id="4" name="mug" color="green" shape="cylinder" x="0.55" y="0.10" z="0.67" size="0.10"/>
  <object id="5" name="mug" color="black" shape="cylinder" x="0.30" y="-0.05" z="0.67" size="0.10"/>
  <object id="6" name="tray" color="blue" shape="box" x="0.42" y="0.55" z="0.65" size="0.26"/>
  <object id="7" name="tray" color="grey" shape="box" x="0.42" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
PENCILS, MUGS, LEFT_TRAY, RIGHT_TRAY = {1, 2, 3}, {4, 5}, 6, 7


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "among", "to"),
    [
        ("put a pencil on the grey tray", PENCILS, RIGHT_TRAY),
        ("Could you move one mug onto the tray on the left?", MUGS, LEFT_TRAY),
        ("an pencil to the blue tray please", PENCILS, LEFT_TRAY),
    ],
)
def test_an_indefinite_lets_the_robot_choose_and_say_which(
    session_en: SessionFactory, shelf: SemanticMap, say: str, among: set[int], to: int
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    moved, dest = moves(reply)
    assert len(moved) == 1 and moved <= among and dest == {to}, reply.text
    assert reply.text.startswith("I'll take"), reply.text  # it says which one it took


def test_a_definite_with_several_fitting_still_asks_which(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the pencil on the grey tray", scene=shelf)
    assert reply.act == "mismatch" and "Obj_location" in reply.slots, reply.text


def test_an_indefinite_with_a_wrong_destination_discusses_the_destination(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    """ "a pencil on the red tray" with no red tray: the tray is discussed, not which pencil."""
    replies = talk(session_en, "put a pencil on the red tray", "the grey one", scene=shelf)
    assert replies[0].act == "mismatch" and "Des_name" in replies[0].slots, replies[0].text
    assert replies[-1].act == "confirm", [r.text for r in replies]
    moved, dest = moves(replies[-1])
    assert len(moved) == 1 and moved <= PENCILS and dest == {RIGHT_TRAY}


@pytest.mark.parametrize(
    "correction",
    [
        "no, the other one",
        "not that one",
        "another one",
        "no, the other pencil",
        "not this pencil",
        "a different one",
        "no, a different pencil",
    ],
)
def test_a_bare_correction_turns_down_the_object_the_robot_chose(
    session_en: SessionFactory, shelf: SemanticMap, correction: str
) -> None:
    first, second = talk(session_en, "put a pencil on the grey tray", correction, scene=shelf)
    (chosen,), _ = moves(first)
    assert second.act == "confirm", second.text
    moved, dest = moves(second)
    # another pencil, said which; the tray stays the one said
    assert len(moved) == 1 and moved <= PENCILS - {chosen} and dest == {RIGHT_TRAY}, second.text
    assert second.text.startswith("I'll take") and second.text != first.text, second.text


def test_turning_every_choice_down_goes_round_never_the_same_one_twice_in_a_row(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    replies = talk(
        session_en,
        "put a pencil on the grey tray",
        *["no, the other one"] * 3,
        "yes",
        scene=shelf,
    )
    taken = [next(iter(moves(r)[0])) for r in replies[:4]]
    assert set(taken[:3]) == PENCILS, [r.text for r in replies]  # each of the three in turn
    assert all(a != b for a, b in itertools.pairwise(taken)), taken
    assert replies[-1].act == "execute" and moves(replies[-1])[0] == {taken[3]}


def test_the_other_one_of_two_unlike_objects_names_it(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    """ "a mug" -> the black one -> "no, the other one": the green mug (not the other tray)."""
    first, second = talk(
        session_en, "move a mug to the blue tray", "no, the other one", scene=shelf
    )
    (chosen,), _ = moves(first)
    assert second.act == "confirm" and moves(second) == (MUGS - {chosen}, {LEFT_TRAY}), second.text


@pytest.mark.parametrize("correction", ["no, the other tray", "no, a different tray please"])
def test_words_that_only_name_a_container_still_change_the_container(
    session_en: SessionFactory, shelf: SemanticMap, correction: str
) -> None:
    first, second = talk(session_en, "put a pencil on the grey tray", correction, scene=shelf)
    assert second.act == "confirm", second.text
    assert moves(second) == (moves(first)[0], {LEFT_TRAY}), second.text


@pytest.mark.parametrize("correction", ["no, the other one", "not that one"])
def test_a_bare_correction_turns_down_the_container_the_robot_chose(
    session_en: SessionFactory, shelf: SemanticMap, correction: str
) -> None:
    """ "the green mug on whichever tray you like": the robot chose the tray, so "the other
    one" is the other tray (the mug was the user's)."""
    first, second = talk(
        session_en, "put the green mug on whichever tray you like", correction, scene=shelf
    )
    assert first.act == "confirm", first.text
    (to,) = moves(first)[1]
    assert second.act == "confirm", second.text
    assert moves(second) == ({4}, {LEFT_TRAY, RIGHT_TRAY} - {to}), second.text


def test_any_container_after_an_object_that_is_settled(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    """ "the green mug on any tray": one green mug, so "any" is about the tray."""
    (reply,) = talk(session_en, "put the green mug on any tray", scene=shelf)
    assert reply.act == "confirm" and moves(reply)[0] == {4}, reply.text


@pytest.mark.parametrize("correction", ["no, on the left one", "sorry, the one on the left"])
def test_a_place_said_anew_for_the_container_withdraws_its_colour(
    session_en: SessionFactory, shelf: SemanticMap, correction: str
) -> None:
    """ "the grey tray" - "no, on the left one": the grey tray is on the right, so the tray on
    the left replaces it, grey and all, and the reply says what changed."""
    first, second = talk(session_en, "put the green mug on the grey tray", correction, scene=shelf)
    assert moves(first) == ({4}, {RIGHT_TRAY}), first.text
    assert second.act == "confirm" and moves(second) == ({4}, {LEFT_TRAY}), second.text
    assert second.text.startswith("Got it: left instead of right"), second.text
