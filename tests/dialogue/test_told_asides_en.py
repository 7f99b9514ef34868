"""Remarks after a request that sound like one (issue 9, heldout37: an elderly user who says
why and how she is).

"Both green stakes into the bucket on the left, please, dear. My tomatoes won't be needing
them this year.", "What's in the tray, dear? I can't make it out from this stool, and I don't
like to get up.", "What's in the green tray, dear? Um, I can't quite see, the sun's in my
eyes.": the second sentence has a verb the robot reads as sorting ("need", "get", "be in"), so
it was taken as part of the request (the tomatoes and the eyes were said back as missing, the
stool was looked for in the tray: "There is nothing in the tray"). A statement whose own
subject is a thing the table lacks, or the speaker with the verb denied, and that names nothing
of the scene, is told, not asked: the request or question beside it is what is meant.

"The secateurs, please, dear, I've finished pruning for today.": such a remark may follow a
comma, opened by the speaker as its subject ("'finished'" was said back as not understood).
"Now then, um, bear with me... the ring …": "bear with me" is a plea for patience, no bear.
"I'm all right, thank you — but how many paint pots are there on the table altogether?": the
"but" opens the question, it leaves nothing out (it was read as "all right but …": all the
things on the right, and the robot asked where to put them).
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: apples on the table: 1 big red, 2 and 3 small red, 4 and 5 small green; a basket left (6)
#: and one right (7) holding a lemon (8) and a pear (9)
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.42" y="0.05" z="0.70" size="0.09"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.35" y="0.09" z="0.69" size="0.065"/>
  <object id="3" name="apple" color="red" shape="sphere" x="0.45" y="0.11" z="0.69" size="0.065"/>
  <object id="4" name="apple" color="green" shape="sphere" x="0.38" y="-0.08" z="0.69" size="0.065"/>
  <object id="5" name="apple" color="green" shape="sphere" x="0.46" y="-0.12" z="0.69" size="0.065"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.10" y="0.45" z="0.65" size="0.30"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.10" y="-0.45" z="0.65" size="0.30"/>
  <object id="8" name="lemon" color="yellow" shape="sphere" x="0.12" y="-0.40" z="0.67" size="0.07"/>
  <object id="9" name="pear" color="green" shape="sphere" x="0.06" y="-0.50" z="0.68" size="0.08"/>
</semantic_map>
"""
LEFT, RIGHT = 6, 7


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    "say",
    [
        "What's in the right basket, dear? I can't make it out from this chair, and I don't "
        "like to get up.",
        "What's in the right basket? Um, I can't quite see, the sun's in my eyes.",
        "What's in the right basket? The light's in my eyes today.",
    ],
)
def test_a_remark_after_a_question(
    session_en: SessionFactory, table: SemanticMap, say: str
) -> None:
    reply = talk(session_en, say, scene=table)[-1]
    assert reply.act == "inform", reply.text
    assert reply.answer == {"objects": [8, 9]}, reply.text


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        (
            "Both small green apples into the left basket, please, dear. My plums won't be "
            "needing them this year.",
            {4, 5},
            LEFT,
        ),
        ("The big red apple into the left basket, please. My cherries won't need it.", {1}, LEFT),
        (
            "Both small green apples, dear, we're done with them, into the left basket.",
            {4, 5},
            LEFT,
        ),
        (
            "Now then, um, bear with me... the big red apple, please, into the left basket.",
            {1},
            LEFT,
        ),
    ],
)
def test_a_remark_after_a_request(
    session_en: SessionFactory, table: SemanticMap, say: str, meant: set[int], to: int
) -> None:
    reply = talk(session_en, say, scene=table)[-1]
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (meant, {to}), reply.text


def test_a_remark_after_a_comma(session_en: SessionFactory, table: SemanticMap) -> None:
    """The thing is said, the remark after it ("I've finished with it") is no request: the
    robot asks where it goes."""
    say = "The big red apple, please, dear, I've finished with it for today."
    reply = talk(session_en, say, scene=table)[-1]
    assert reply.act == "ask", reply.text
    assert "Des_name" in reply.slots, reply.text


def test_a_request_said_after_a_question_still_asks(
    session_en: SessionFactory, table: SemanticMap
) -> None:
    """ "I need them" is no remark: it asks for what the question was about."""
    reply = talk(session_en, "Where are the small green apples? I need them.", scene=table)[-1]
    assert reply.act == "ask", reply.text
    assert "Des_name" in reply.slots, reply.text


@pytest.mark.parametrize(
    ("say", "answer"),
    [
        (
            "I'm all right, thank you — but how many red apples are there on the table altogether?",
            {"count": 3},
        ),
        ("Lovely day, isn't it — but what's in the right basket?", {"objects": [8, 9]}),
    ],
)
def test_a_question_after_but_leaves_nothing_out(
    session_en: SessionFactory, table: SemanticMap, say: str, answer: dict[str, object]
) -> None:
    reply = talk(session_en, say, scene=table)[-1]
    assert reply.act == "inform", reply.text
    assert reply.answer == answer, reply.text
