""" "All but N" (issue 9 §2, heldout38: a terse expert user): a bare number left out of all of a
kind leaves that many fewer of the loose things that fit, any of them, in a request or as the
answer to how many (leaving none, the robot asks how many). Before, the number was dropped and
every one of them was moved.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: four toggles in a row 1-4 (blue, brown, blue, blue), a silver awl 5; a green bowl on the
#: right (6) already holding a brown toggle 7; a pink box on the left (8).
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="toggle" color="blue" shape="cylinder" x="0.32" y="0.21" z="0.65" size="0.05"/>
  <object id="2" name="toggle" color="brown" shape="cylinder" x="0.32" y="0.07" z="0.65" size="0.05"/>
  <object id="3" name="toggle" color="blue" shape="cylinder" x="0.32" y="-0.07" z="0.65" size="0.05"/>
  <object id="4" name="toggle" color="blue" shape="cylinder" x="0.32" y="-0.21" z="0.65" size="0.05"/>
  <object id="5" name="awl" color="silver" shape="cylinder" x="0.50" y="0.00" z="0.65" size="0.10"/>
  <object id="6" name="bowl" color="green" shape="box" x="0.40" y="-0.48" z="0.65" size="0.18"/>
  <object id="7" name="toggle" color="brown" shape="cylinder" x="0.40" y="-0.48" z="0.65" size="0.05"/>
  <object id="8" name="box" color="pink" shape="box" x="0.40" y="0.48" z="0.65" size="0.18"/>
</semantic_map>
"""
BOWL, BOX = 6, 8


@pytest.fixture(scope="module")
def toggles() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "count"),
    [
        ("Toggles, all but one, into the box.", 3),
        ("Toggles into the box, all but one.", 3),
        ("Put all the toggles except two into the box.", 2),
        ("The blue toggles, all but 1, into the box.", 2),
    ],
)
def test_all_but_a_number(
    session_en: SessionFactory, toggles: SemanticMap, say: str, count: int
) -> None:
    (reply,) = talk(session_en, say, scene=toggles)
    assert reply.act == "confirm", reply.text
    objects, to = moves(reply)
    assert to == {BOX} and len(objects) == count, reply.text
    assert objects <= {1, 2, 3, 4}, reply.text  # loose toggles only, never the one in the bowl


def test_all_but_one_answers_how_many(session_en: SessionFactory, toggles: SemanticMap) -> None:
    replies = talk(session_en, "Blue toggles into the box.", "all but one.", scene=toggles)
    objects, to = moves(replies[-1])
    assert to == {BOX} and len(objects) == 2 and objects <= {1, 3, 4}, [r.text for r in replies]


def test_leaving_out_every_one_moves_nothing(
    session_en: SessionFactory, toggles: SemanticMap
) -> None:
    (reply,) = talk(session_en, "The blue toggles, all but three, into the box.", scene=toggles)
    assert reply.act == "ask" and "Obj_qty" in reply.slots and not reply.intentions, reply.text


def test_a_thing_left_out_is_no_number(session_en: SessionFactory, toggles: SemanticMap) -> None:
    (reply,) = talk(
        session_en, "The toggles, all but the one in the bowl, into the box.", scene=toggles
    )
    assert moves(reply) == ({1, 2, 3, 4}, {BOX}), reply.text
