"""A pointer right after a "with" phrase ("the thimble with the dent in it", heldout45
h45-en-2-032; "the basket with the thimble in it") is the thing the phrase describes, not
where it goes: before, "in it" was taken for the destination and the container said after it
was lost ("Okay, where are you going to put it?" after "… goes in the pink box")."""

from __future__ import annotations

import pytest

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: thimbles gold 1 and silver 2; a pink box 3; baskets left 4 (holding a thimble 6) and right 5
_SHOP = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="thimble" color="gold" shape="cylinder" x="0.45" y="0.10" z="0.64" size="0.03"/>
  <object id="2" name="thimble" color="silver" shape="cylinder" x="0.45" y="-0.05" z="0.64" size="0.03"/>
  <object id="3" name="box" color="pink" shape="box" x="0.35" y="0.45" z="0.65" size="0.22"/>
  <object id="4" name="basket" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
  <object id="5" name="basket" color="brown" shape="box" x="0.75" y="-0.30" z="0.65" size="0.24"/>
  <object id="6" name="thimble" color="silver" shape="cylinder" x="0.75" y="0.30" z="0.64" size="0.03"/>
</semantic_map>
""")


def test_in_it_after_with_describes_the_thing(session_en: SessionFactory) -> None:
    asked, proposal, done = talk(
        session_en,
        "The thimble with the dent in it goes in the pink box.",
        "The gold one.",
        "yes",
        scene=_SHOP,
    )
    assert asked.act == "mismatch", asked.text
    assert moves(done) == ({1}, {3}), proposal.text


@pytest.mark.parametrize(
    "say",
    [
        "put the gold thimble in the basket with the thimble in it",
        "put the gold thimble in the basket with the thimble",
    ],
)
def test_in_it_after_with_tells_the_container(session_en: SessionFactory, say: str) -> None:
    proposal, done = talk(session_en, say, "yes", scene=_SHOP)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1}, {4}), proposal.text
