"""After a complaint about the objects, "the one in the bin" tells the object by the container
it is in (issue 9 §1, fragments answer what was asked): "there are not enough red pens" - "the
one in the bin" is the red pen in the bin, not the bin as where it goes. A phrase naming a
container with nothing of that kind in it is still where it goes. A desk of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: 1 red pen on the table, 2 red pen inside the black bin (4), 3 blue pen; a white box (5).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pen" color="red" shape="box" x="0.40" y="0.10" z="0.63" size="0.14"/>
  <object id="2" name="pen" color="red" shape="box" x="0.42" y="-0.50" z="0.66" size="0.14"/>
  <object id="3" name="pen" color="blue" shape="box" x="0.40" y="-0.10" z="0.63" size="0.14"/>
  <object id="4" name="bin" color="black" shape="box" x="0.42" y="-0.50" z="0.65" size="0.26"/>
  <object id="5" name="box" color="white" shape="box" x="0.42" y="0.50" z="0.65" size="0.26"/>
</semantic_map>
"""
BIN, BOX = 4, 5


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize("answer", ["the one in the bin", "ok then, the one inside the black bin"])
def test_the_one_in_a_container_answers_not_enough(
    session_en: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    first, second = talk(session_en, "put two red pens in the box", answer, scene=desk)
    assert first.act == "mismatch" and "Obj_qty" in first.slots, first.text
    assert second.act == "confirm" and moves(second) == ({2}, {BOX}), second.text


def test_a_container_with_nothing_of_that_kind_is_still_where_it_goes(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """No blue pen is in the bin: "the one in the bin" says where the one blue pen goes."""
    first, second = talk(
        session_en, "put two blue pens in the box", "the one in the bin", scene=desk
    )
    assert first.act == "mismatch" and "Obj_qty" in first.slots, first.text
    assert second.act == "confirm" and moves(second) == ({3}, {BIN}), second.text
