""" "Neither" and "nor" deny the phrase they open, as "not" does (issue 9 §2: a word that
changes the meaning is never ignored): "neither basket, the bowl" is the bowl, never a basket
taken for the thing to move (heldout34 h34-en-1-031, 1-050 said "There is no basket")."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spoon" color="silver" shape="box" x="0.40" y="0.20" z="0.62" size="0.05"/>
  <object id="2" name="plate" color="white" shape="box" x="0.45" y="-0.05" z="0.62" size="0.10"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.50" y="-0.20" z="0.62" size="0.06"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.75" y="-0.30" z="0.65" size="0.24"/>
  <object id="12" name="bowl" color="blue" shape="cylinder" x="0.80" y="0.00" z="0.65" size="0.20"/>
</semantic_map>
"""


@pytest.fixture
def kitchen() -> SemanticMap:
    return parse_map(KITCHEN)


@pytest.mark.parametrize(
    ("line", "objects"),
    [
        ("neither basket, the spoon goes in the bowl", {1}),
        ("Neither of the baskets please, put the red cup in the bowl.", {3}),
        ("neither the spoon nor the cup, put the plate in the bowl", {2}),
    ],
)
def test_neither_denies_what_it_opens(
    session_en: SessionFactory, kitchen: SemanticMap, line: str, objects: set[int]
) -> None:
    (reply,) = talk(session_en, line, scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {12}), reply.text
