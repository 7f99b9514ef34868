"""A statement, a comma, then a command ("The two big spools have my good silk on them, put
the two big spools in the box", heldout45 h45-en-2-010): the command after the pause is a
clause of its own, and the statement before it is the story it is told in, no part of it;
before, the two were read as one and the destination was lost."""

from __future__ import annotations

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: reels: a big red 1, a small green 2, a big blue 3, a small blue 4; a green bowl 5, a tray 6
_BENCH = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="reel" color="red" shape="cylinder" x="0.40" y="0.20" z="0.66" size="0.09"/>
  <object id="2" name="reel" color="green" shape="cylinder" x="0.40" y="0.05" z="0.66" size="0.05"/>
  <object id="3" name="reel" color="blue" shape="cylinder" x="0.40" y="-0.10" z="0.66" size="0.09"/>
  <object id="4" name="reel" color="blue" shape="cylinder" x="0.40" y="-0.25" z="0.66" size="0.05"/>
  <object id="5" name="bowl" color="green" shape="cylinder" x="0.70" y="0.40" z="0.65" size="0.20"/>
  <object id="6" name="tray" color="white" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
""")


def test_the_command_after_the_statement(session_en: SessionFactory) -> None:
    proposal, done = talk(
        session_en,
        "The blue reels have my good silk on them, put the blue reels in the tray.",
        "yes",
        scene=_BENCH,
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({3, 4}, {6}), proposal.text


def test_a_thing_pointed_back_at_keeps_the_statement(session_en: SessionFactory) -> None:
    proposal, done = talk(
        session_en, "The small reel is green, put it in the tray.", "yes", scene=_BENCH
    )
    assert moves(done) == ({2}, {6}), proposal.text
