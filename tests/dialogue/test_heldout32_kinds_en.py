"""English dialogue kinds heldout32 showed (issue 9: busy users who point back, correct the
robot and give reasons), on a toy shelf of our own.

- A word that is a filler when said to the robot ("robot") is a thing's name where the scene
  has things of that name and an article or a modifier opens its phrase ("the big robot",
  "the smallest robot"); "hey robot, …" is still said to the robot.
- "The other way round" ("the other way around", "vice versa") is the other side: said before
  the value that replaces the withdrawn one ("…the box on the left. No, the other way round,
  the right one") it adds no word of its own (no thing called "round"); said alone, it flips
  the side meant so far.
- An answer given with a reason ("the one on the right, the left one's for the robots"): a
  statement beside clauses that answer what was asked is no part of the answer, and its
  things are not what the user wants. A number echoed as a question and then fixed ("three?
  oh right, one's already in the box. two then") is the number after it.
- A question that asks nothing before the answer ("where else? the bin") is no question.
- A later part that says "same" of a container of the kind the part before used ("…in the
  front box, and the kite too, same box") goes into that one.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: toy robots big green (1) / small green (2) / small red (3), kites small red (4) / big yellow
#: (7); a box on the left (5), a bin on the right (6).
_TOYS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="robot" color="green" shape="box" x="0.40" y="0.20" z="0.72" size="0.18"/>
  <object id="2" name="robot" color="green" shape="box" x="0.42" y="0.00" z="0.68" size="0.10"/>
  <object id="3" name="robot" color="red" shape="box" x="0.60" y="0.10" z="0.68" size="0.10"/>
  <object id="4" name="kite" color="red" shape="box" x="0.60" y="-0.15" z="0.66" size="0.12"/>
  <object id="7" name="kite" color="yellow" shape="box" x="0.75" y="0.00" z="0.72" size="0.20"/>
  <object id="5" name="box" color="white" shape="box" x="0.45" y="0.45" z="0.65" size="0.24"/>
  <object id="6" name="bin" color="grey" shape="box" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX, BIN = 5, 6


@pytest.fixture(scope="module")
def toys() -> SemanticMap:
    return parse_map(_TOYS)


@pytest.mark.parametrize(
    ("say", "things", "to"),
    [
        ("The big robot goes in the bin.", {1}, BIN),
        ("put the red robot in the box", {3}, BOX),
        ("hey robot, put the yellow kite in the box", {7}, BOX),
    ],
)
def test_a_filler_word_that_names_the_scenes_things(
    session_en: SessionFactory, toys: SemanticMap, say: str, things: set[int], to: int
) -> None:
    (reply,) = talk(session_en, say, scene=toys)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (things, {to}), reply.text


def test_the_smallest_robot_is_asked_about_when_two_tie(
    session_en: SessionFactory, toys: SemanticMap
) -> None:
    (reply,) = talk(session_en, "Put the smallest robot in the bin.", scene=toys)
    assert reply.act == "mismatch" and "robot" in reply.text, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "Put the red kite in the box on the left. No, the other way round, the bin on the right.",
        "The red kite goes in the left box, no, the other way around, the right bin.",
    ],
)
def test_the_other_way_round_before_the_value_that_replaces(
    session_en: SessionFactory, toys: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=toys)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({4}, {BIN}), reply.text


#: the toy shelf with a second box on the right (8), in front of the bin
_TWO_BOXES = _TOYS.replace(
    "</semantic_map>",
    '  <object id="8" name="box" color="white" shape="box" x="0.75" y="-0.40" z="0.65" size="0.24"/>'
    "\n</semantic_map>",
)


@pytest.mark.parametrize(
    "answer", ["no, the other way round", "no, vice versa", "other way around"]
)
def test_the_other_way_round_alone_flips_the_side(session_en: SessionFactory, answer: str) -> None:
    scene = parse_map(_TWO_BOXES)
    first, reply = talk(session_en, "put the red kite in the left box", answer, scene=scene)
    assert moves(first) == ({4}, {BOX}), first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({4}, {8}), reply.text


def test_an_answer_with_a_reason(session_en: SessionFactory) -> None:
    scene = parse_map(_TWO_BOXES)
    asked, reply = talk(
        session_en,
        "put the yellow kite in the box",
        "the one on the right, the left one's for the robots",
        scene=scene,
    )
    assert asked.act in ("ask", "mismatch"), asked.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({7}, {8}), reply.text


@pytest.mark.parametrize(
    ("say", "answer", "things"),
    [
        (
            "put three kites in the bin",
            "three? oh right, one's already in the box. two then",
            {4, 7},
        ),
        (
            "put four green robots in the bin",
            "four? sorry, I'm doing three things at once. two",
            {1, 2},
        ),
        ("put three kites in the bin", "three... wait, there's one in the box, so two", {4, 7}),
    ],
)
def test_a_number_echoed_then_fixed(
    session_en: SessionFactory, toys: SemanticMap, say: str, answer: str, things: set[int]
) -> None:
    complaint, reply = talk(session_en, say, answer, scene=toys)
    assert complaint.act == "mismatch", complaint.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (things, {BIN}), reply.text


def test_where_else_then_the_answer(session_en: SessionFactory, toys: SemanticMap) -> None:
    asked, reply = talk(session_en, "the yellow kite", "where else? the bin", scene=toys)
    assert asked.act == "ask", asked.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({7}, {BIN}), reply.text


def test_same_box_is_the_box_of_the_part_before(session_en: SessionFactory) -> None:
    scene = parse_map(_TWO_BOXES)
    (reply,) = talk(
        session_en,
        "Put the red robot in the right box, and the yellow kite too, same box.",
        scene=scene,
    )
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3, 7}, {8}), reply.text


def test_a_statement_about_the_answer_itself_stays(session_en: SessionFactory) -> None:
    """ "the green one, it's the one on the left": "it" is the answer, and where it is says
    which one."""
    scene = parse_map(_TWO_BOXES)
    asked, reply = talk(
        session_en,
        "put the green robot in the bin",
        "the green one, it's the one on the left",
        scene=scene,
    )
    assert asked.act in ("ask", "mismatch"), asked.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1}, {BIN}), reply.text
