"""A "then" that closes a phrase ("the red one then, the cup": "in that case") joins no two
commands: what follows the pause says more of the same thing (issue 9 §1, echo then
replacement; heldout34 h34-en-2-025 lost the colour of "the orange one then, the fruit")."""

from __future__ import annotations

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.40" y="0.20" z="0.62" size="0.06"/>
  <object id="2" name="plate" color="red" shape="box" x="0.45" y="-0.05" z="0.62" size="0.10"/>
  <object id="3" name="cup" color="blue" shape="cylinder" x="0.50" y="-0.20" z="0.62" size="0.06"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
</semantic_map>
"""


def test_a_closing_then_keeps_one_phrase(session_en: SessionFactory) -> None:
    kitchen: SemanticMap = parse_map(KITCHEN)
    replies = talk(
        session_en,
        "put the green cup in the basket",
        "no green one? the red one then, the cup",
        scene=kitchen,
    )
    assert replies[-1].act == "confirm", replies[-1].text
    assert moves(replies[-1]) == ({1}, {10}), replies[-1].text


def test_then_between_two_commands_still_joins_them(session_en: SessionFactory) -> None:
    kitchen: SemanticMap = parse_map(KITCHEN)
    (reply,) = talk(
        session_en, "put the red cup in the basket, then the plate in the basket", scene=kitchen
    )
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1, 2}, {10}), reply.text
