"""Learner English (issue 9): the place said first and the articles left out ("in red box put
small bottles", "into basket move two pencils"): the sorting verb between the place's noun
and a described object is the clause's verb, not a noun of a compound "box put"."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A school desk of our own: 1 a small and 2 a big green bottle, 3 a red and 4 a yellow
#: pencil, 5 a blue ruler; a red box (6) on the left, a brown basket (7) on the right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="bottle" color="green" shape="cylinder" x="0.35" y="0.15" z="0.68" size="0.08"/>
  <object id="2" name="bottle" color="green" shape="cylinder" x="0.35" y="-0.05" z="0.70" size="0.18"/>
  <object id="3" name="pencil" color="red" shape="cylinder" x="0.55" y="0.15" z="0.63" size="0.15"/>
  <object id="4" name="pencil" color="yellow" shape="cylinder" x="0.55" y="-0.05" z="0.63" size="0.15"/>
  <object id="5" name="ruler" color="blue" shape="box" x="0.60" y="-0.20" z="0.63" size="0.30"/>
  <object id="6" name="box" color="red" shape="box" x="0.45" y="0.45" z="0.65" size="0.24"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
BOX, BASKET = 6, 7


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("in red box put small bottle", {1}, BOX),
        ("into basket move two pencils", {3, 4}, BASKET),
        ("in brown basket put blue ruler", {5}, BASKET),
        ("to box place yellow pencil please", {4}, BOX),
    ],
)
def test_the_place_first_then_the_verb(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, to)
