"""A colour word that is also a thing's name, restated right after by a phrase naming the
scene's things in that colour (heldout37 h37-en-1-045: "the yellow — no, no, the orange —
the small orange marigold into the box"): with no orange fruit on the table, "the orange"
is the colour the next phrase says again, not a thing the table lacks. Before, the robot
said there was no orange and listed the table."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: marigolds big orange 1, small orange 2, small yellow 3; a box 4
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="marigold" color="orange" shape="sphere" x="0.35" y="0.20" z="0.68" size="0.12"/>
  <object id="2" name="marigold" color="orange" shape="sphere" x="0.35" y="0.00" z="0.66" size="0.08"/>
  <object id="3" name="marigold" color="yellow" shape="sphere" x="0.35" y="-0.20" z="0.66" size="0.08"/>
  <object id="4" name="box" color="brown" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""
#: the same with an orange (the fruit) 5 on the table
_WITH_FRUIT = _BENCH.replace(
    "</semantic_map>",
    '  <object id="5" name="orange" color="orange" shape="sphere" x="0.50" y="0.10" z="0.67" size="0.08"/>\n</semantic_map>',
)


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    "say",
    [
        "Could you put the yellow — no, no, the orange — the small orange marigold into the box?",
        "put the orange — the small orange marigold into the box",
        "put the orange, the small orange marigold, into the box",
    ],
)
def test_a_colour_restated_by_the_next_phrase_is_that_colour(
    session_en: SessionFactory, bench: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=bench)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({2}, {4}), proposal.text


def test_the_fruit_said_alone_is_still_missing(
    session_en: SessionFactory, bench: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the orange in the box", scene=bench)
    assert reply.act == "mismatch" and not reply.intentions, reply.text


def test_with_the_fruit_on_the_table_the_word_names_it(session_en: SessionFactory) -> None:
    proposal, done = talk(
        session_en, "put the orange in the box", "yes", scene=parse_map(_WITH_FRUIT)
    )
    assert moves(done) == ({5}, {4}), proposal.text
