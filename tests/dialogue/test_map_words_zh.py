"""A Chinese compound names a thing by the map's own word for it (issue 9, heldout23).

The map calls two things "roll", which the lexicon files as bread; 寿司卷 (jieba: 寿司 + 卷,
卷 "roll" in CC-CEDICT, also a measure word) names those rolls, as the map's word says, though
the lexicon's word for the concept is 面包. Nothing else on the table is a roll.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="roll" color="black" shape="cylinder" x="0.35" y="0.20" z="0.66" size="0.06"/>
  <object id="2" name="roll" color="green" shape="cylinder" x="0.35" y="0.00" z="0.66" size="0.06"/>
  <object id="3" name="cup" color="white" shape="cylinder" x="0.35" y="-0.20" z="0.66" size="0.08"/>
  <object id="4" name="box" color="brown" shape="box" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="5" name="tray" color="black" shape="box" x="0.45" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把绿色的寿司卷放到盒子里", ({2}, {4})),
        ("黑寿司卷，搁托盘里", ({1}, {5})),
    ],
)
def test_a_compound_names_the_things_the_map_calls_by_its_head(
    session_zh: SessionFactory, counter: SemanticMap, say: str, moved: object
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
