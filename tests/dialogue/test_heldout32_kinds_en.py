"""English dialogue kinds heldout32 showed (issue 9: busy users who point back, correct the
robot and give reasons), on a toy shelf of our own.

- A word that is a filler when said to the robot ("robot") is a thing's name where the scene
  has things of that name and an article or a modifier opens its phrase ("the big robot",
  "the smallest robot"); "hey robot, …" is still said to the robot.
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
