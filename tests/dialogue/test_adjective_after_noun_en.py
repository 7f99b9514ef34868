"""Learner English (issue 9): an adjective said after its noun, with no noun after it, is that
noun's ("what is in the tray white?", "in box blue put bottle big"): the colour or size tells
the container apart, not the things in it or the object said after the verb."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A workshop shelf of our own: a white tray (1) holding a red pencil (3), a black tray (2)
#: holding a white bottle (4); on the platform 5 a big and 6 a small white bottle; a red box
#: (7) on the left, a blue box (8) on the right.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="tray" color="white" shape="box" x="0.70" y="0.25" z="0.65" size="0.26"/>
  <object id="2" name="tray" color="black" shape="box" x="0.70" y="-0.25" z="0.65" size="0.26"/>
  <object id="3" name="pencil" color="red" shape="cylinder" x="0.70" y="0.25" z="0.67" size="0.15"/>
  <object id="4" name="bottle" color="white" shape="cylinder" x="0.70" y="-0.25" z="0.70" size="0.10"/>
  <object id="5" name="bottle" color="white" shape="cylinder" x="0.40" y="0.10" z="0.72" size="0.20"/>
  <object id="6" name="bottle" color="white" shape="cylinder" x="0.40" y="-0.10" z="0.68" size="0.09"/>
  <object id="7" name="box" color="red" shape="box" x="0.45" y="0.45" z="0.65" size="0.24"/>
  <object id="8" name="box" color="blue" shape="box" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
RED_BOX, BLUE_BOX = 7, 8


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "held"), [("What is in the tray white?", [3]), ("what in tray black?", [4])]
)
def test_the_colour_after_the_container_is_its(
    session_en: SessionFactory, shelf: SemanticMap, say: str, held: list[int]
) -> None:
    (r,) = talk(session_en, say, scene=shelf)
    assert r.act == "inform" and r.answer == {"objects": held}, r.text


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("in box blue put bottle big", {5}, BLUE_BOX),
        ("into box red move the bottle small", {6}, RED_BOX),
    ],
)
def test_the_colour_after_the_place_before_the_verb(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=shelf), moved, to)
