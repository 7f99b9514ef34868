"""A thing's name that WordNet knows only as a verb ("swaddle") is, on a table that has one,
that thing's noun (issue 9 §1: the scene decides a word's reading); heldout34's changing table
asked "I don't understand 'swaddle'" five times."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

NURSERY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="swaddle" color="blue" shape="box" x="0.40" y="0.20" z="0.62" size="0.12"/>
  <object id="2" name="swaddle" color="blue" shape="box" x="0.40" y="0.02" z="0.62" size="0.12"/>
  <object id="3" name="sock" color="blue" shape="box" x="0.50" y="-0.15" z="0.62" size="0.05"/>
  <object id="10" name="basket" color="red" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture
def nursery() -> SemanticMap:
    return parse_map(NURSERY)


@pytest.mark.parametrize(
    ("line", "objects"),
    [
        ("move both swaddles into the basket", {1, 2}),
        ("the blue swaddles go in the red basket", {1, 2}),
        ("put the swaddle on the left in the basket", {1}),
    ],
)
def test_a_verb_only_word_names_the_scenes_thing(
    session_en: SessionFactory, nursery: SemanticMap, line: str, objects: set[int]
) -> None:
    (reply,) = talk(session_en, line, scene=nursery)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {10}), reply.text


def test_how_many_counts_them(session_en: SessionFactory, nursery: SemanticMap) -> None:
    (reply,) = talk(session_en, "how many swaddles are there?", scene=nursery)
    assert reply.act == "inform" and "two" in reply.text, reply.text
