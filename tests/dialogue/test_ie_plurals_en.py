"""The plural of a thing's name WordNet lacks that ends in "-ie" ("hoodies", "scrunchies") is
that thing said in the plural, never a slip of the singular nor a "hoody": the question keeps
its number (issue 9 §1; heldout34 h34-en-1-053 "Where are the onesies?" asked which one)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

WARDROBE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="hoodie" color="grey" shape="box" x="0.40" y="0.20" z="0.62" size="0.12"/>
  <object id="2" name="hoodie" color="black" shape="box" x="0.40" y="0.00" z="0.62" size="0.12"/>
  <object id="3" name="scrunchie" color="pink" shape="box" x="0.50" y="-0.15" z="0.62" size="0.04"/>
  <object id="4" name="scrunchie" color="red" shape="box" x="0.55" y="-0.25" z="0.62" size="0.04"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture
def wardrobe() -> SemanticMap:
    return parse_map(WARDROBE)


def test_where_are_asks_for_all_of_them(session_en: SessionFactory, wardrobe: SemanticMap) -> None:
    (reply,) = talk(session_en, "where are the hoodies?", scene=wardrobe)
    assert reply.act == "inform", reply.text
    assert "which" not in reply.text.lower(), reply.text


@pytest.mark.parametrize(
    ("line", "objects"),
    [("put the hoodies in the basket", {1, 2}), ("the scrunchies go in the basket", {3, 4})],
)
def test_the_plural_moves_them_all(
    session_en: SessionFactory, wardrobe: SemanticMap, line: str, objects: set[int]
) -> None:
    (reply,) = talk(session_en, line, scene=wardrobe)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {10}), reply.text
