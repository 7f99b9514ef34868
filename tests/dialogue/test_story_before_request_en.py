"""A story told before a request or a question that says all it needs on its own (heldout45,
a chatty storyteller: h45-en-1-013 "I need blue thread for a school uniform. Where are the
blue spools?", h45-en-1-016 "The grandchildren keep cutting paper with my good scissors, so
put the scissors in the white box", h45-en-1-030 "My grandson dropped something in the green
bowl this morning. What's in the bowl?"): the statements are no part of it. Before, their
words were taken for what the user wants ("There is no thread on the platform"). A request
that points back at the story ("… Put it in the box") still needs it."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: spools blue 1 and yellow 2, scissors 3; a white box 4 and a green bowl 5 holding a red
#: button 6
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spool" color="blue" shape="cylinder" x="0.35" y="0.15" z="0.66" size="0.07"/>
  <object id="2" name="spool" color="yellow" shape="cylinder" x="0.35" y="-0.05" z="0.66" size="0.07"/>
  <object id="3" name="scissors" color="silver" shape="box" x="0.50" y="0.05" z="0.64" size="0.16"/>
  <object id="4" name="box" color="white" shape="box" x="0.40" y="-0.45" z="0.65" size="0.24"/>
  <object id="5" name="bowl" color="green" shape="cylinder" x="0.70" y="0.40" z="0.65" size="0.20"/>
  <object id="6" name="button" color="red" shape="cylinder" x="0.70" y="0.40" z="0.64" size="0.03"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        (
            "The grandchildren keep cutting paper with my good scissors, so put the scissors "
            "in the white box, please.",
            {3},
            4,
        ),
        ("For the funeral suit I need blue thread, so put the blue spool in the box.", {1}, 4),
        ("My neighbour is making a quilt. Put the yellow spool in the bowl.", {2}, 5),
        (
            "The blue thread went out of fashion years ago, so the blue spool into the bowl.",
            {1},
            5,
        ),
    ],
)
def test_a_story_before_a_whole_request_is_no_part_of_it(
    session_en: SessionFactory, table: SemanticMap, say: str, meant: set[int], to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {to}), proposal.text


@pytest.mark.parametrize(
    ("say", "answer"),
    [
        ("I need blue thread for a school uniform. Where are the blue spools?", {"objects": [1]}),
        ("My grandson dropped something in the green bowl. What's in the bowl?", {"objects": [6]}),
        (
            "My grandson tidied up, bless him, so now I don't know where anything is. "
            "How many spools are there?",
            {"count": 2},
        ),
    ],
)
def test_a_story_before_a_question_is_no_part_of_it(
    session_en: SessionFactory, table: SemanticMap, say: str, answer: dict[str, object]
) -> None:
    (reply,) = talk(session_en, say, scene=table)
    assert reply.act == "inform" and reply.answer == answer, reply.text


def test_a_request_that_points_back_keeps_the_story(
    session_en: SessionFactory, table: SemanticMap
) -> None:
    proposal, done = talk(
        session_en,
        "My sister brought the yellow spool back. Put it in the box.",
        "yes",
        scene=table,
    )
    assert moves(done) == ({2}, {4}), proposal.text


@pytest.mark.parametrize(
    "say",
    [
        "The yellow spool has a knot in it. Pop that one into the box.",
        "Of the two spools, the yellow one has a knot in it. Put it in the box, please.",
    ],
)
def test_a_request_that_points_back_takes_the_thing_the_story_is_about(
    session_en: SessionFactory, table: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({2}, {4}), proposal.text
