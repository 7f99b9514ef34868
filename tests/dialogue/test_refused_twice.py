"""A proposal refused twice (issue 9 §1, never stuck in a loop): after "no" - "what should I
change?" - an answer that brings the same proposal back, the second "no" asks about the part
the answer did not touch. The container told again and found right means the objects are
wrong ("what kind of object is it?"), not "which container?" once more; an answer about the
objects that changed nothing leaves the container to ask about."""

from __future__ import annotations

from typing import cast

import pytest

from sortbot.reasoning.slots import Slot, about_destination, about_object
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a red cup 1 and a blue cup 2 side by side, a green jar 3 at the back; one tray, on the
#: right (4), and a box on the left (5)
_KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.32" y="0.10" z="0.66" size="0.08"/>
  <object id="2" name="cup" color="blue" shape="cylinder" x="0.32" y="-0.06" z="0.66" size="0.08"/>
  <object id="3" name="jar" color="green" shape="cylinder" x="0.58" y="0.02" z="0.66" size="0.09"/>
  <object id="4" name="tray" color="grey" shape="box" x="0.43" y="-0.51" z="0.65" size="0.22"/>
  <object id="5" name="box" color="brown" shape="box" x="0.43" y="0.51" z="0.65" size="0.22"/>
</semantic_map>
"""
TRAY = 4


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return parse_map(_KITCHEN)


@pytest.mark.parametrize(
    ("say", "told"),
    [
        ("Put the red cup in the tray.", "the tray on the right"),
        ("move the red cup into the tray", "the tray"),
        ("red cup to the tray please", "it's the tray on the right"),
    ],
)
def test_the_container_told_again_asks_about_the_objects(
    session_en: SessionFactory, kitchen: SemanticMap, say: str, told: str
) -> None:
    replies = talk(session_en, say, "no", told, "no", "the blue cup", "yes", scene=kitchen)
    assert [r.act for r in replies[:4]] == ["confirm", "ask", "confirm", "ask"]
    assert about_object(cast(Slot, replies[3].slots[0]))
    assert "container" not in replies[3].text
    assert replies[4].act == "confirm"
    assert moves(replies[5]) == ({2}, {TRAY})


def test_the_objects_told_again_asks_about_the_container(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    replies = talk(
        session_en, "Put the red cup in the tray.", "no", "the red cup", "no", scene=kitchen
    )
    assert replies[3].act == "ask"
    assert about_destination(cast(Slot, replies[3].slots[0]))
