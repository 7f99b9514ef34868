"""A change of mind said after the request, as its own phrase (issue 9 §1, corrections
replace): "Put the spoon in the basket. Hang on, the bowl instead." and "…. The bowl
instead." put the spoon in the bowl; "instead" is never dropped (heldout34 h34-en-1-024)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spoon" color="silver" shape="box" x="0.40" y="0.20" z="0.62" size="0.05"/>
  <object id="2" name="plate" color="white" shape="box" x="0.45" y="-0.05" z="0.62" size="0.10"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
  <object id="12" name="bowl" color="blue" shape="cylinder" x="0.80" y="-0.20" z="0.65" size="0.20"/>
</semantic_map>
"""


@pytest.fixture
def kitchen() -> SemanticMap:
    return parse_map(KITCHEN)


@pytest.mark.parametrize(
    ("line", "moved"),
    [
        ("Put the spoon in the basket. Hang on, the bowl instead.", ({1}, {12})),
        ("put the spoon in the basket, hang on, in the bowl", ({1}, {12})),
        ("Move the spoon to the basket. The blue bowl instead.", ({1}, {12})),
        ("Put the plate in the bowl. The spoon instead, please.", ({1}, {12})),
        ("put the spoon in the bowl instead of the basket", ({1}, {12})),
    ],
)
def test_a_closing_instead_replaces_what_was_said(
    session_en: SessionFactory, kitchen: SemanticMap, line: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, line, scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
