"""A side said again right after the destination that has it (heldout43 h43-en-1-041, a child
correcting itself: "The green mudguard, into the right box. No, the left box! Left!"): the
bare "Left!" repeats where the box is, as "left" said after a box with no side tells it.
Before, it was taken for the object's side ("How many mudguards on the left?"). A different
side said so still describes the object ("the mudguard in the left box, right")."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: mudguards green 1 (right), black 2 (middle), black 3 (left); boxes left 4 and right 5
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mudguard" color="green" shape="box" x="0.40" y="-0.15" z="0.66" size="0.14"/>
  <object id="2" name="mudguard" color="black" shape="box" x="0.40" y="0.00" z="0.66" size="0.14"/>
  <object id="3" name="mudguard" color="black" shape="box" x="0.40" y="0.15" z="0.66" size="0.14"/>
  <object id="4" name="box" color="red" shape="box" x="0.60" y="0.45" z="0.65" size="0.24"/>
  <object id="5" name="box" color="red" shape="box" x="0.60" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    "say",
    [
        "The green mudguard, into the right box. No, the left box! Left!",
        "The green mudguard into the left box! Left!",
        "put the green mudguard in the left box, left",
    ],
)
def test_the_side_said_again_is_the_destinations(
    session_en: SessionFactory, bench: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=bench)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1}, {4}), proposal.text


def test_another_side_still_describes_the_object(
    session_en: SessionFactory, bench: SemanticMap
) -> None:
    proposal, done = talk(session_en, "put the mudguard in the left box, right", "yes", scene=bench)
    assert moves(done) == ({1}, {4}), proposal.text
