"""Two things said by their look alone, with a sorting verb and no destination yet (heldout43
h43-en-3-008, a child: "Take the yellow one and the blue one."): each "one" is whatever on the
table has that look, one part each, and the robot asks where they go. Before, the request was
refused ("Please say it in parts"). A look several things share is still said back."""

from __future__ import annotations

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a blue lube 1, a yellow grease 2, red cleats 3 and 4; a bin 5
_BENCH = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="lube" color="blue" shape="cylinder" x="0.55" y="0.10" z="0.69" size="0.12"/>
  <object id="2" name="grease" color="yellow" shape="cylinder" x="0.55" y="-0.05" z="0.67" size="0.09"/>
  <object id="3" name="cleat" color="red" shape="box" x="0.30" y="0.10" z="0.64" size="0.04"/>
  <object id="4" name="cleat" color="red" shape="box" x="0.30" y="-0.10" z="0.64" size="0.04"/>
  <object id="5" name="bin" color="grey" shape="box" x="0.40" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
""")


def test_two_looks_said_alone_are_two_things(session_en: SessionFactory) -> None:
    asked, proposal, done = talk(
        session_en, "Take the yellow one and the blue one.", "the bin", "yes", scene=_BENCH
    )
    assert asked.act == "ask" and asked.slots and "Des_name" in asked.slots, asked.text
    assert moves(done) == ({1, 2}, {5}), proposal.text


def test_a_look_several_things_share_is_said_back(session_en: SessionFactory) -> None:
    (reply,) = talk(session_en, "Take the yellow one and the red one.", scene=_BENCH)
    assert not reply.intentions and reply.act == "ask", reply.text
