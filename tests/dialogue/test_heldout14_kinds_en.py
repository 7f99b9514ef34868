"""English dialogue kinds heldout14/15 showed (issue 9 §1), on a sewing table of our own.

- "The gold button" with no gold button but a gold thimble: the complaint names the thimble
  too, and the name is a slot the robot may ask about, so an answer naming the thimble is
  taken, and insisting on the colour moves the robot to ask for the name.
- Measure nouns after a name ("the thread spool"), plurals of names WordNet lacks and
  swapped letters reach the same outcome as the plain words.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: 1 red button (left), 2 white button (right) in the front row; 6 a pink tamagotchi (a name
#: WordNet lacks) in the middle; 3 gold thimble, 4 blue thread, 5 white thread in the back
#: row; a brown basket on the left (7), a black box on the right (8).
_SEWING = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="button" color="red" shape="cylinder" x="0.32" y="0.15" z="0.64" size="0.03"/>
  <object id="2" name="button" color="white" shape="cylinder" x="0.32" y="-0.10" z="0.64" size="0.03"/>
  <object id="3" name="thimble" color="gold" shape="cylinder" x="0.50" y="0.18" z="0.64" size="0.03"/>
  <object id="4" name="thread" color="blue" shape="cylinder" x="0.50" y="0.00" z="0.66" size="0.06"/>
  <object id="5" name="thread" color="white" shape="cylinder" x="0.50" y="-0.18" z="0.66" size="0.06"/>
  <object id="6" name="tamagotchi" color="pink" shape="box" x="0.40" y="0.00" z="0.65" size="0.05"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
  <object id="8" name="box" color="black" shape="box" x="0.40" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""
BASKET, BOX = 7, 8


@pytest.fixture(scope="module")
def sewing() -> SemanticMap:
    return parse_map(_SEWING)


def test_a_colour_another_name_has_is_offered_with_the_name(
    session_en: SessionFactory, sewing: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the gold button in the box", scene=sewing)
    assert reply.act == "mismatch", reply.text
    assert reply.slots[0] == "Obj_color" and "Obj_name" in reply.slots, reply.slots
    assert "gold thimble" in reply.text, reply.text


def test_the_other_name_said_after_the_complaint_is_taken(
    session_en: SessionFactory, sewing: SemanticMap
) -> None:
    replies = talk(session_en, "put the gold button in the box", "the thimble then", scene=sewing)
    assert replies[-1].act == "confirm", replies[-1].text
    assert moves(replies[-1]) == ({3}, {BOX}), replies[-1].text


def test_insisting_on_the_colour_asks_for_the_name(
    session_en: SessionFactory, sewing: SemanticMap
) -> None:
    replies = talk(session_en, "put the gold button in the box", "gold", "gold", scene=sewing)
    assert replies[-1].slots[0] == "Obj_name", [r.text for r in replies]


def test_a_colour_no_other_name_has_asks_the_colour_only(
    session_en: SessionFactory, sewing: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the green button in the box", scene=sewing)
    assert reply.act == "mismatch" and reply.slots == ("Obj_color",), (reply.slots, reply.text)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put the blue thread spool in the basket", ({4}, {BASKET})),
        ("tamagotchis into the basket", ({6}, {BASKET})),
        ("the white button goes into the bsaket", ({2}, {BASKET})),
        ("put teh red button in the box", ({1}, {BOX})),
        ("second button from the left, in the box", ({2}, {BOX})),
        ("put the button second from the right away in the basket", ({1}, {BASKET})),
    ],
)
def test_the_words_of_a_hurried_user_reach_the_plain_outcome(
    session_en: SessionFactory, sewing: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=sewing)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("move the blue thread cone to the box", ({4}, {BOX})),
        ("the gold thimble bottle goes into the basket", ({3}, {BASKET})),
        ("put the white thraed in the box", ({5}, {BOX})),  # a scene name, a swap
        ("put the red buton in the box", ({1}, {BOX})),  # a scene name, a letter left out
    ],
)
def test_a_thing_said_with_a_head_the_scene_lacks_or_mistyped_is_that_thing(
    session_en: SessionFactory, sewing: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=sewing)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("where should the red button go... the basket? yes, put it there", ({1}, {BASKET})),
        ("where does the gold thimble belong? in the box.", ({3}, {BOX})),
        ("the blue thread, where should it go... the basket", ({4}, {BASKET})),
    ],
)
def test_a_where_question_the_user_answers_keeps_its_thing(
    session_en: SessionFactory, sewing: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=sewing)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
