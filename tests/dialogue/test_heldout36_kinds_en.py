"""English dialogue kinds heldout36 showed (issue 9: non-native English, with dropped
articles, other prepositions and another word order), on a shelf of our own.

- A side said with "from" and no noun ("the blue mug from the right", "take it from left
  side") is where the thing is; said before a rank ("the mug from right, second one", "from
  the right the second one") it is the side the rank counts from, never dropped for the
  default count from the left.
- A rank said in a phrase apart from the side it counts from ("the mug on the right, the
  second one"; "the mug, the last one") is kept with that side, never dropped; apart from
  a colour ("second mug from the right, the blue one") it counts among the mugs.
- A colour word that is also a thing's name ("orange"), heading a phrase said after the
  things it describes, where the scene has no such thing ("Cups, the orange."), is their
  colour.
- A bare side said after the container ("sorry, brown box, left side") is where it is.
- The articles of a place left out ("in middle of back row", "put to left box"), a
  drawn-out hesitation ("ehhh no, ..."), a number after "row" ("row two"), a place said
  of the group an of-phrase names ("the jar in the middle of the red ones").
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: one row of mugs, left to right: blue 1, red 2, blue 3, blue 4, green 5; a tray on the
#: left (10), a bin on the right (11)
_MUGS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="blue" shape="cylinder" x="0.34" y="0.26" z="0.66" size="0.08"/>
  <object id="2" name="mug" color="red" shape="cylinder" x="0.34" y="0.13" z="0.66" size="0.08"/>
  <object id="3" name="mug" color="blue" shape="cylinder" x="0.34" y="0.00" z="0.66" size="0.08"/>
  <object id="4" name="mug" color="blue" shape="cylinder" x="0.34" y="-0.13" z="0.66" size="0.08"/>
  <object id="5" name="mug" color="green" shape="cylinder" x="0.34" y="-0.26" z="0.66" size="0.08"/>
  <object id="10" name="tray" color="grey" shape="box" x="0.45" y="0.55" z="0.65" size="0.25"/>
  <object id="11" name="bin" color="black" shape="box" x="0.45" y="-0.55" z="0.65" size="0.25"/>
</semantic_map>
"""
TRAY, BIN = 10, 11


@pytest.fixture(scope="module")
def mugs() -> SemanticMap:
    return parse_map(_MUGS)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("The mug from right, second one, into the tray.", 4, TRAY),
        ("Put the mug, from the right the second one, in the bin.", 4, BIN),
        ("The blue mug from the right into the tray.", 4, TRAY),
        ("Take blue mug from left side to the bin.", 1, BIN),
        ("Put the mug on the right, the second one, in the tray.", 4, TRAY),
        ("Put the mug, the last one, in the tray.", 5, TRAY),
        ("Put the mug on the left, the last one, in the bin.", 5, BIN),
        # the colour said apart from the rank: counted among the mugs, it is that colour
        ("second mug from the right, the blue one, tray", 4, TRAY),
    ],
)
def test_a_side_said_with_from_or_apart_from_its_rank(
    session_en: SessionFactory, mugs: SemanticMap, say: str, meant: int, to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=mugs)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({meant}, {to}), proposal.text


#: cups orange 1 (left), white 2, orange 3 (right), a green pear 4; two brown boxes, left
#: (5) and right (6); no fruit called orange
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="orange" shape="cylinder" x="0.36" y="0.20" z="0.66" size="0.08"/>
  <object id="2" name="cup" color="white" shape="cylinder" x="0.36" y="0.02" z="0.66" size="0.08"/>
  <object id="3" name="cup" color="orange" shape="cylinder" x="0.36" y="-0.16" z="0.66" size="0.08"/>
  <object id="4" name="pear" color="green" shape="sphere" x="0.52" y="0.00" z="0.67" size="0.08"/>
  <object id="5" name="box" color="brown" shape="box" x="0.45" y="0.52" z="0.65" size="0.25"/>
  <object id="6" name="box" color="brown" shape="box" x="0.45" y="-0.52" z="0.65" size="0.25"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def cups() -> SemanticMap:
    return parse_map(_CUPS)


def test_a_colour_said_as_a_noun_after_the_things_it_describes(
    session_en: SessionFactory, cups: SemanticMap
) -> None:
    """ "Cups, the orange": no orange fruit here, so "orange" is the cups' colour."""
    ask, _, proposal = talk(session_en, "Cups, the orange.", "both", "the left box", scene=cups)
    assert ask.act == "ask" and "orange cups" in ask.text, ask.text
    assert proposal.act == "confirm", proposal.text
    assert moves(proposal) == ({1, 3}, {5}), proposal.text


@pytest.mark.parametrize("answer", ["sorry, brown box, left side", "brown box, left"])
def test_a_bare_side_after_the_container_that_replaces_a_wrong_one(
    session_en: SessionFactory, cups: SemanticMap, answer: str
) -> None:
    """A side said after the container with no preposition is that container's place."""
    first, proposal = talk(session_en, "Put the white cup in the red box.", answer, scene=cups)
    assert first.act == "mismatch", first.text
    assert proposal.act == "confirm", proposal.text
    assert moves(proposal) == ({2}, {5}), proposal.text


#: front row, left to right: jars red 1, blue 2, red 3, red 4; back row: jars white 5, green
#: 6, white 7; two grey boxes, left (8) and right (9)
_JARS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="jar" color="red" shape="cylinder" x="0.32" y="0.24" z="0.66" size="0.08"/>
  <object id="2" name="jar" color="blue" shape="cylinder" x="0.32" y="0.08" z="0.66" size="0.08"/>
  <object id="3" name="jar" color="red" shape="cylinder" x="0.32" y="-0.08" z="0.66" size="0.08"/>
  <object id="4" name="jar" color="red" shape="cylinder" x="0.32" y="-0.24" z="0.66" size="0.08"/>
  <object id="5" name="jar" color="white" shape="cylinder" x="0.56" y="0.16" z="0.66" size="0.08"/>
  <object id="6" name="jar" color="green" shape="cylinder" x="0.56" y="0.00" z="0.66" size="0.08"/>
  <object id="7" name="jar" color="white" shape="cylinder" x="0.56" y="-0.16" z="0.66" size="0.08"/>
  <object id="8" name="box" color="grey" shape="box" x="0.44" y="0.55" z="0.65" size="0.25"/>
  <object id="9" name="box" color="grey" shape="box" x="0.44" y="-0.55" z="0.65" size="0.25"/>
</semantic_map>
"""
LEFT_BOX, RIGHT_BOX = 8, 9


@pytest.fixture(scope="module")
def jars() -> SemanticMap:
    return parse_map(_JARS)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        # the articles of a place left out, "to" before a side
        ("The jar in middle of back row, put to left box.", 6, LEFT_BOX),
        # a place judged among the ones an of-phrase describes
        ("Put the jar in the middle of the red ones into the right box.", 3, RIGHT_BOX),
        # a drawn-out hesitation before a self-repair
        ("The jar on the right, ehhh no, the leftmost one, into the left box.", 1, LEFT_BOX),
    ],
)
def test_places_as_learners_say_them(
    session_en: SessionFactory, jars: SemanticMap, say: str, meant: int, to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=jars)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({meant}, {to}), proposal.text


@pytest.mark.parametrize("say", ["Jars in the row two, move.", "move jars in row 2"])
def test_a_number_after_row_is_its_rank(
    session_en: SessionFactory, jars: SemanticMap, say: str
) -> None:
    ask, _, proposal = talk(session_en, say, "all three", "the right box", scene=jars)
    assert ask.act == "ask" and "second row" in ask.text, ask.text
    assert moves(proposal) == ({5, 6, 7}, {RIGHT_BOX}), proposal.text


@pytest.mark.parametrize(
    "say",
    [
        "the leftmost cup and the rightmost one, in the right box",
        "leftmost cup and the rightmost one, both in the right box",
    ],
)
def test_a_thing_told_by_its_place_before_a_destination_of_the_same_side(
    session_en: SessionFactory, cups: SemanticMap, say: str
) -> None:
    """ "the rightmost one, in the right bin" names a thing and where it goes: the place it
    shares with the destination is no restatement of the destination."""
    (proposal,) = talk(session_en, say, scene=cups)
    assert proposal.act == "confirm", proposal.text
    assert moves(proposal) == ({1, 3}, {6}), proposal.text


#: front row: cans red 1, blue 2, red 3, red 4; back row: red can 5, blue can 6; a tray (7)
_CANS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="can" color="red" shape="cylinder" x="0.32" y="0.24" z="0.66" size="0.09"/>
  <object id="2" name="can" color="blue" shape="cylinder" x="0.32" y="0.08" z="0.66" size="0.09"/>
  <object id="3" name="can" color="red" shape="cylinder" x="0.32" y="-0.08" z="0.66" size="0.09"/>
  <object id="4" name="can" color="red" shape="cylinder" x="0.32" y="-0.24" z="0.66" size="0.09"/>
  <object id="5" name="can" color="red" shape="cylinder" x="0.58" y="0.10" z="0.66" size="0.09"/>
  <object id="6" name="can" color="blue" shape="cylinder" x="0.58" y="-0.10" z="0.66" size="0.09"/>
  <object id="7" name="tray" color="grey" shape="box" x="0.45" y="0.55" z="0.65" size="0.25"/>
</semantic_map>
"""


def test_some_from_the_front_is_any_of_the_front_row(session_en: SessionFactory) -> None:
    """ "some red cans from the front" - "two": any two red cans of the front row."""
    ask, proposal = talk(
        session_en, "some red cans from the front, into the tray", "two", scene=parse_map(_CANS)
    )
    assert ask.act == "ask" and "front row" in ask.text, ask.text
    assert proposal.act == "confirm", proposal.text
    objects, to = moves(proposal)
    assert len(objects) == 2 and objects <= {1, 3, 4} and to == {7}, proposal.text
