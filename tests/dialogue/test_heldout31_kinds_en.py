"""English dialogue kinds heldout31 showed (issue 9: users dictating by voice), on a workshop
table of our own.

- A thing said first and then a sorting verb whose object points back at it, with no comma
  ("the red clamp put it in the back tray", "the yellow chalk on the left move it …"): the
  verb is the command's, not the head of a compound noun "clamp put", and the place said
  before it ("on the left") stays the thing's.
- A restart with no punctuation ("put the grey tray um put the rag in the back tray"): an
  editing term, then a clause that opens with the verb said before it, starts the sentence
  again; what was broken off is withdrawn.
- The complaint's colour echoed alone ("no green oh right the white one then"): what follows
  it is the answer.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: clamps red (1) / blue (2), yellow chalks left (3) / right (4), a white rag (5); grey trays at
#: the front (6) and the back (7), both on the right.
_SHOP = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="clamp" color="red" shape="box" x="0.40" y="0.10" z="0.68" size="0.10"/>
  <object id="2" name="clamp" color="blue" shape="box" x="0.40" y="-0.05" z="0.68" size="0.10"/>
  <object id="3" name="chalk" color="yellow" shape="cylinder" x="0.55" y="0.30" z="0.66" size="0.06"/>
  <object id="4" name="chalk" color="yellow" shape="cylinder" x="0.55" y="0.05" z="0.66" size="0.06"/>
  <object id="5" name="rag" color="white" shape="box" x="0.60" y="-0.15" z="0.66" size="0.08"/>
  <object id="6" name="tray" color="grey" shape="box" x="0.40" y="-0.45" z="0.65" size="0.22"/>
  <object id="7" name="tray" color="grey" shape="box" x="0.75" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""
FRONT_TRAY, BACK_TRAY = 6, 7


@pytest.fixture(scope="module")
def shop() -> SemanticMap:
    return parse_map(_SHOP)


@pytest.mark.parametrize(
    ("say", "things", "tray"),
    [
        ("the red clamp put it in the back tray", {1}, BACK_TRAY),
        ("um the white rag move it to the front tray", {5}, FRONT_TRAY),
        ("okay so the yellow chalk on the left put it in the back tray", {3}, BACK_TRAY),
        ("the yellow chalks put them in the front tray", {3, 4}, FRONT_TRAY),
    ],
)
def test_a_thing_said_first_then_a_verb_pointing_back(
    session_en: SessionFactory, shop: SemanticMap, say: str, things: set[int], tray: int
) -> None:
    (reply,) = talk(session_en, say, scene=shop)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (things, {tray}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "put the grey tray um put the rag in the back tray",
        "okay so put the red uh put the rag in the back tray",
    ],
)
def test_a_dictated_restart(session_en: SessionFactory, shop: SemanticMap, say: str) -> None:
    (reply,) = talk(session_en, say, scene=shop)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({5}, {BACK_TRAY}), reply.text


def test_the_complaints_colour_echoed_alone(session_en: SessionFactory, shop: SemanticMap) -> None:
    complaint, reply = talk(
        session_en,
        "put the green clamp in the back tray",
        "no green oh right the blue one then",
        scene=shop,
    )
    assert complaint.act == "mismatch", complaint.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {BACK_TRAY}), reply.text
