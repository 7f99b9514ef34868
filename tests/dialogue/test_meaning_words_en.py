"""Words that change the meaning, never ignored (issue 9 §2, charter): English.

- A question's predicate under negation that the robot cannot read ("how many cups are not on
  the left?": a place, not an attribute it leaves out) is said back and nothing is answered.
- A clause that leaves a thing where it is ("leave the white mug", "keep the blue one",
  "don't touch the blue cup"), said before or after a command, is what the command leaves out;
  "leave the white mug in the box" says where it goes.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: cups in a row, left to right: 1 red, 2 white, 3 blue, 4 red; mugs at the back: 5 red, 6 red,
#: 7 white; jars: 8 big white, 9 big black, 10 small white; one blue file (11); a white box
#: (12) front left, a grey bucket (13) back right.
_CAFE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.60" y="0.30" z="0.66" size="0.08"/>
  <object id="2" name="cup" color="white" shape="cylinder" x="0.60" y="0.14" z="0.66" size="0.08"/>
  <object id="3" name="cup" color="blue" shape="cylinder" x="0.60" y="-0.02" z="0.66" size="0.08"/>
  <object id="4" name="cup" color="red" shape="cylinder" x="0.60" y="-0.18" z="0.66" size="0.08"/>
  <object id="5" name="mug" color="red" shape="cylinder" x="0.75" y="0.25" z="0.66" size="0.09"/>
  <object id="6" name="mug" color="red" shape="cylinder" x="0.75" y="-0.10" z="0.66" size="0.09"/>
  <object id="7" name="mug" color="white" shape="cylinder" x="0.75" y="0.05" z="0.66" size="0.09"/>
  <object id="8" name="jar" color="white" shape="cylinder" x="0.45" y="0.05" z="0.70" size="0.15"/>
  <object id="9" name="jar" color="black" shape="cylinder" x="0.45" y="-0.15" z="0.70" size="0.15"/>
  <object id="10" name="jar" color="white" shape="cylinder" x="0.45" y="0.25" z="0.70" size="0.10"/>
  <object id="11" name="file" color="blue" shape="box" x="0.45" y="-0.30" z="0.66" size="0.20"/>
  <object id="12" name="box" color="white" shape="box" x="0.35" y="0.52" z="0.65" size="0.24"/>
  <object id="13" name="bucket" color="grey" shape="cylinder" x="0.80" y="-0.50" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX, BUCKET = 12, 13


@pytest.fixture(scope="module")
def cafe() -> SemanticMap:
    return parse_map(_CAFE)


@pytest.mark.parametrize(
    "ask", ["how many cups are not on the left?", "Which mugs aren't at the back?"]
)
def test_a_denial_the_robot_cannot_read_is_said_back(
    session_en: SessionFactory, cafe: SemanticMap, ask: str
) -> None:
    (reply,) = talk(session_en, ask, scene=cafe)
    assert reply.act != "inform" and "'not'" in reply.text, reply.text


def test_a_remark_with_not_is_no_denial(session_en: SessionFactory, cafe: SemanticMap) -> None:
    (reply,) = talk(session_en, "Where is the file, please? My eyes aren't good.", scene=cafe)
    assert reply.act == "inform" and reply.answer == {"objects": [11]}, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put the mugs in the box, leave the white one", ({5, 6}, {BOX})),
        ("put the mugs in the box but keep the white one for later", ({5, 6}, {BOX})),
        ("put all the cups in the box and keep the blue one", ({1, 2, 4}, {BOX})),
        ("put the cups in the bucket but don't touch the blue one", ({1, 2, 4}, {BUCKET})),
        ("leave the white mug, put the mugs in the box", ({5, 6}, {BOX})),
        ("keep the white mug and put the mugs in the box", ({5, 6}, {BOX})),
        ("don't touch the blue cup, put the cups in the bucket", ({1, 2, 4}, {BUCKET})),
        ("leave the white mug in the box", ({7}, {BOX})),
    ],
)
def test_a_thing_left_where_it_is_is_left_out(
    session_en: SessionFactory, cafe: SemanticMap, say: str, moved: object
) -> None:
    (reply,) = talk(session_en, say, scene=cafe)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_saving_a_thing_alone_moves_nothing(session_en: SessionFactory, cafe: SemanticMap) -> None:
    (reply,) = talk(session_en, "save the red mug for later", scene=cafe)
    assert reply.act not in ("confirm", "execute"), reply.text
