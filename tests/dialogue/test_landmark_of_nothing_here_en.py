"""A destination told by a landmark the scene has none of ("the basket at the back, by the
window", heldout45 h45-en-2-040): when the user then says the place anew ("The one on the
right."), that place replaces the landmark, which told nothing apart; before, the landmark
stayed, no basket fitted it, and the answer was asked for again and again."""

from __future__ import annotations

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a red cup 1; brown baskets left 2 and right 3
_TABLE = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.40" y="0.00" z="0.66" size="0.09"/>
  <object id="2" name="basket" color="brown" shape="box" x="0.75" y="0.35" z="0.65" size="0.24"/>
  <object id="3" name="basket" color="brown" shape="box" x="0.75" y="-0.35" z="0.65" size="0.24"/>
</semantic_map>
""")


def test_the_place_said_anew_replaces_it(session_en: SessionFactory) -> None:
    replies = talk(
        session_en,
        "Put the red cup in the basket near the door.",
        "The one on the left.",
        "yes",
        scene=_TABLE,
    )
    assert replies[1].act == "confirm", [r.text for r in replies]
    assert moves(replies[-1]) == ({1}, {2}), [r.text for r in replies]
