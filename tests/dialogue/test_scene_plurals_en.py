"""A plural whose irregular WordNet base is another word (syringes: syrinx, axes: axis) names
the scene's thing when the scene has one (issue 9 §1: the scene decides a word's reading)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="syringe" color="white" shape="cylinder" x="0.40" y="0.20" z="0.62" size="0.04"/>
  <object id="2" name="syringe" color="white" shape="cylinder" x="0.40" y="0.05" z="0.62" size="0.04"/>
  <object id="3" name="axe" color="red" shape="box" x="0.50" y="-0.10" z="0.62" size="0.10"/>
  <object id="4" name="axe" color="red" shape="box" x="0.50" y="-0.25" z="0.62" size="0.10"/>
  <object id="5" name="leaf" color="green" shape="box" x="0.55" y="0.30" z="0.61" size="0.05"/>
  <object id="10" name="bin" color="blue" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture
def bench() -> SemanticMap:
    return parse_map(BENCH)


@pytest.mark.parametrize(
    ("line", "objects"),
    [
        ("put the syringes in the bin", {1, 2}),
        ("both axes into the blue bin please", {3, 4}),
        ("put the leaves in the bin", {5}),  # the irregular base, when the scene has it
    ],
)
def test_a_plural_names_the_scenes_thing(
    session_en: SessionFactory, bench: SemanticMap, line: str, objects: set[int]
) -> None:
    (reply,) = talk(session_en, line, scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {10}), reply.text


def test_how_many_counts_the_scenes_things(session_en: SessionFactory, bench: SemanticMap) -> None:
    (reply,) = talk(session_en, "how many syringes are there?", scene=bench)
    assert reply.act == "inform" and "two" in reply.text, reply.text
