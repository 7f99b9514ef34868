"""A clause beside a request that says what something is for, and that is nothing of the
scene ("…; the left one is for fabric and I never mix them", heldout45 h45-en-1-042; "grey is
for funerals", h45-en-1-047; "that's the basket for grey and brown threads", h45-en-1-036),
is the reason the request is given, no part of it: before, its place was taken for the
destination, its colour for the thing left out, its noun for a thing to find."""

from __future__ import annotations

import pytest

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: cups: red 1, red 2, white 3; a box 4 (left) and a basket 5 (right), both brown
_SHELF = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.40" y="0.20" z="0.66" size="0.09"/>
  <object id="2" name="cup" color="red" shape="cylinder" x="0.40" y="0.05" z="0.66" size="0.09"/>
  <object id="3" name="cup" color="white" shape="cylinder" x="0.40" y="-0.10" z="0.66" size="0.09"/>
  <object id="4" name="box" color="brown" shape="box" x="0.70" y="0.40" z="0.65" size="0.22"/>
  <object id="5" name="basket" color="brown" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
""")


@pytest.mark.parametrize(
    "say",
    [
        "Put the white cup in the brown one on the right; the left one is for biscuits.",
        "The white cup goes in the basket, that's the basket for wool and red yarn, ask my wife.",
    ],
)
def test_what_a_container_is_for(session_en: SessionFactory, say: str) -> None:
    proposal, done = talk(session_en, say, "yes", scene=_SHELF)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({3}, {5}), proposal.text


def test_what_a_colour_is_for(session_en: SessionFactory) -> None:
    proposal, done = talk(
        session_en,
        "All the cups except the white one go in the box; white is for weddings.",
        "yes",
        scene=_SHELF,
    )
    assert moves(done) == ({1, 2}, {4}), proposal.text


def test_what_is_for_the_table_s_things_stays(session_en: SessionFactory) -> None:
    proposal = talk(session_en, "The basket is for the red cups.", scene=_SHELF)[0]
    assert proposal.act != "mismatch", proposal.text
