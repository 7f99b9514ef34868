"""A bare singular noun said with a place picks one thing (issue 9 §1; terse users:
"middle flask onto the tray", "flask on the far right -> tray"), as a colour or an ordinal
already did; a bare noun alone still asks how many. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# Three mugs in a row, left (1, y 0.25) to right (3, y -0.25); a box (4) at the back.
_MUGS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="white" shape="cylinder" x="0.35" y="0.25" z="0.65" size="0.10"/>
  <object id="2" name="mug" color="white" shape="cylinder" x="0.35" y="0.00" z="0.65" size="0.10"/>
  <object id="3" name="mug" color="white" shape="cylinder" x="0.35" y="-0.25" z="0.65" size="0.10"/>
  <object id="4" name="box" color="brown" shape="box" x="0.60" y="0.00" z="0.66" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def mugs() -> SemanticMap:
    return parse_map(_MUGS)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("middle mug into the box", {2}),
        ("leftmost mug in the box pls", {1}),
        ("mug on the far right, box", {3}),
    ],
)
def test_a_placed_bare_noun_is_one_thing(
    session_en: SessionFactory, mugs: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_en, say, scene=mugs), moved, 4)


def test_a_bare_noun_alone_still_asks_how_many(
    session_en: SessionFactory, mugs: SemanticMap
) -> None:
    (reply,) = talk(session_en, "mug into the box", scene=mugs)
    assert reply.act == "ask" and "how many" in reply.text.lower(), reply.text
