"""English kinds heldout29 showed (issue 9): non-native English.

- "Most" before a side word ("take cartridge most left", "the spoon most right") is that side's
  superlative ("leftmost", "rightmost"), as "most near" is "nearest".
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: one row of spoons at x 0.55, left to right: 1 silver, 2 silver, 3 silver; two plates at the
#: back, left 4 and right 5 (blue); a green box (10) front left, a grey bucket (11) back right.
_KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spoon" color="silver" shape="box" x="0.55" y="0.28" z="0.66" size="0.12"/>
  <object id="2" name="spoon" color="silver" shape="box" x="0.55" y="0.08" z="0.66" size="0.12"/>
  <object id="3" name="spoon" color="silver" shape="box" x="0.55" y="-0.14" z="0.66" size="0.12"/>
  <object id="4" name="plate" color="blue" shape="cylinder" x="0.78" y="0.20" z="0.66" size="0.16"/>
  <object id="5" name="plate" color="blue" shape="cylinder" x="0.78" y="-0.12" z="0.66" size="0.16"/>
  <object id="10" name="box" color="green" shape="box" x="0.34" y="0.50" z="0.65" size="0.24"/>
  <object id="11" name="bucket" color="grey" shape="cylinder" x="0.80" y="-0.50" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX, BUCKET = 10, 11


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return parse_map(_KITCHEN)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("take spoon most left and put to left box", ({1}, {BOX})),
        ("plate most left, put to right bucket", ({4}, {BUCKET})),
        ("the spoon most right into the bucket", ({3}, {BUCKET})),
        ("put plate most left in the bucket", ({4}, {BUCKET})),
    ],
)
def test_most_and_a_side_word_is_that_side_s_superlative(
    session_en: SessionFactory, kitchen: SemanticMap, say: str, moved: object
) -> None:
    (reply,) = talk(session_en, say, scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
