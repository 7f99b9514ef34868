"""How many are in a container said with a colour or size it does not have ("how many are in
the green crate?" where the one crate is grey; heldout40 h40-en-4-021 "How many in the blue
box?", h40-en-2-049 "... in the red tray?"): a crate stands there, so the word that tells it
apart slipped, and the robot says there is no green crate and asks which it means, then
counts in the one named. Before, it answered "nothing in one", as it still does where no
container of that kind stands at all ("how many are in the jar?")."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

#: a grey crate 1 holding two pears 3, 4; a red bowl 2 holding a lemon 5; an apple 6 on the table
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="crate" color="grey" shape="box" x="0.40" y="0.35" z="0.65" size="0.26"/>
  <object id="2" name="bowl" color="red" shape="cylinder" x="0.40" y="-0.35" z="0.65" size="0.20"/>
  <object id="3" name="pear" color="green" shape="sphere" x="0.38" y="0.32" z="0.70" size="0.07"/>
  <object id="4" name="pear" color="yellow" shape="sphere" x="0.42" y="0.38" z="0.70" size="0.07"/>
  <object id="5" name="lemon" color="yellow" shape="sphere" x="0.40" y="-0.35" z="0.70" size="0.06"/>
  <object id="6" name="apple" color="red" shape="sphere" x="0.30" y="0.00" z="0.67" size="0.08"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "answer", "count"),
    [
        ("how many are in the green crate?", "the grey crate", 2),
        ("How many pears in the blue crate", "sorry, the grey one", 2),
        ("how many things are in the white bowl?", "oh, the red bowl", 1),
    ],
)
def test_the_robot_asks_which_and_counts_in_it(
    session_en: SessionFactory, table: SemanticMap, say: str, answer: str, count: int
) -> None:
    asked, told = talk(session_en, say, answer, scene=table)
    assert asked.act == "mismatch", asked.text
    assert told.act == "inform" and told.answer == {"count": count}, told.text


def test_a_kind_the_table_lacks_holds_none(session_en: SessionFactory, table: SemanticMap) -> None:
    (told,) = talk(session_en, "how many are in the jar?", scene=table)
    assert told.act == "inform" and told.answer == {"count": 0}, told.text


def test_of_several_of_the_kind_none_of_that_colour_holds_none(session_en: SessionFactory) -> None:
    two = parse_map(_TABLE.replace('name="bowl" color="red"', 'name="crate" color="red"'))
    (told,) = talk(session_en, "how many are in the green crate?", scene=two)
    assert told.act == "inform" and told.answer == {"count": 0}, told.text
