"""What a thing comes packed in measures it (issue 9 §1, heldout19's non-native English), on a
larder shelf of our own: "the small bag of flour", "three bags of flour" and "flour, the big
bag" name the flour, as "a roll of tape" names the tape; a container word the scene lacks
before "of" is the packing, never an unknown thing, and a jar the scene has is still a jar.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: rice big 1 / small 2 (both white), brown sugar 3, green tea 4, black scissors 5, a red jar
#: 8; a grey bucket on the left (6), a blue box on the right (7)
_LARDER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="rice" color="white" shape="box" x="0.33" y="0.18" z="0.70" size="0.16"/>
  <object id="2" name="rice" color="white" shape="box" x="0.33" y="-0.02" z="0.67" size="0.10"/>
  <object id="3" name="sugar" color="brown" shape="box" x="0.46" y="0.12" z="0.68" size="0.12"/>
  <object id="4" name="tea" color="green" shape="box" x="0.46" y="-0.10" z="0.66" size="0.08"/>
  <object id="5" name="scissors" color="black" shape="box" x="0.60" y="0.05" z="0.63" size="0.14"/>
  <object id="8" name="jar" color="red" shape="cylinder" x="0.60" y="-0.18" z="0.67" size="0.09"/>
  <object id="6" name="bucket" color="grey" shape="box" x="0.42" y="0.52" z="0.65" size="0.24"/>
  <object id="7" name="box" color="blue" shape="box" x="0.42" y="-0.52" z="0.65" size="0.24"/>
</semantic_map>
"""
BUCKET, BOX = 6, 7


@pytest.fixture(scope="module")
def larder() -> SemanticMap:
    return parse_map(_LARDER)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put the big sack of rice in the bucket", ({1}, {BUCKET})),
        ("a carton of tea into the box please", ({4}, {BOX})),
        ("put both pouches of rice inside of the bucket", ({1, 2}, {BUCKET})),
        ("the rice, the small bag, into the box", ({2}, {BOX})),
        ("the scissors, the black pair, in the bucket", ({5}, {BUCKET})),
        ("put a jar of sugar in the box", ({8}, {BOX})),
    ],
)
def test_a_thing_named_by_its_packing(
    session_en: SessionFactory, larder: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=larder)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_restated_packing_is_one_thing(session_en: SessionFactory, larder: SemanticMap) -> None:
    """ "rice, the big bag": one of the rice, the big one; only where it goes is asked."""
    first, reply = talk(session_en, "rice, the big bag", "the bucket", scene=larder)
    assert first.act == "ask" and "Obj_qty" not in first.slots, first.text
    assert moves(reply) == ({1}, {BUCKET}), reply.text


def test_more_packs_than_there_are_is_a_mismatch(
    session_en: SessionFactory, larder: SemanticMap
) -> None:
    first, reply = talk(session_en, "three bags of rice in the box", "both then", scene=larder)
    assert first.act == "mismatch" and "Obj_qty" in first.slots, first.text
    assert moves(reply) == ({1, 2}, {BOX}), reply.text
