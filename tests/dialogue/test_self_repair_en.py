"""Self-repair inside one English utterance (issue 9 §1, corrections replace), on a bakery
table of our own: what the user breaks off is withdrawn and the repair said in its place.

- A repair that is a clause of its own (a question, or a verb and what it is about) restarts
  the sentence: "how many muffins— sorry, how many bagels?" asks about the bagels.
- "just"/"only" after the editing term keeps only the repair of a list being said: "the roll
  and the bagel... no, only the bagel"; a list broken off at its "and" ("a white muffin and—
  well, just a white one") is no list.
- A hesitation ("er", "um") before a phrase of the same role restates it ("in the tray— er,
  the basket"); before a clause that goes on with what was said ("the bagel, um, put it in
  the basket") it withdraws nothing.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: muffins white 1 (left) and brown 2; a bagel 3; a white roll 4 at the back; a brown basket
#: on the left (5), a grey tray on the right (6) holding a brown muffin 7.
_BAKERY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="muffin" color="white" shape="cylinder" x="0.31" y="0.21" z="0.66" size="0.07"/>
  <object id="2" name="muffin" color="brown" shape="cylinder" x="0.31" y="0.04" z="0.66" size="0.07"/>
  <object id="3" name="bagel" color="brown" shape="cylinder" x="0.33" y="-0.14" z="0.65" size="0.09"/>
  <object id="4" name="roll" color="white" shape="sphere" x="0.58" y="0.02" z="0.66" size="0.08"/>
  <object id="5" name="basket" color="brown" shape="box" x="0.43" y="0.51" z="0.65" size="0.22"/>
  <object id="6" name="tray" color="grey" shape="box" x="0.43" y="-0.51" z="0.65" size="0.22"/>
  <object id="7" name="muffin" color="brown" shape="cylinder" x="0.43" y="-0.51" z="0.68" size="0.07"/>
</semantic_map>
"""
BASKET, TRAY = 5, 6


@pytest.fixture(scope="module")
def bakery() -> SemanticMap:
    return parse_map(_BAKERY)


@pytest.mark.parametrize(
    ("say", "count"),
    [
        ("How many muffins, sorry, how many bagels are on the table?", 1),
        ("how many rolls— no wait, how many muffins are there on the table", 2),
        ("Is there a— uh, how many bagels do you see?", 1),
    ],
)
def test_a_question_said_again_is_the_question(
    session_en: SessionFactory, bakery: SemanticMap, say: str, count: int
) -> None:
    (reply,) = talk(session_en, say, scene=bakery)
    assert reply.act == "inform" and reply.answer is not None, reply.text
    assert reply.answer["count"] == count, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put the roll— no, sorry, move the bagel onto the tray", ({3}, {TRAY})),
        ("the muffin on the left into— I mean, put the roll in the basket", ({4}, {BASKET})),
        ("the roll and the bagel... no, only the bagel, into the basket", ({3}, {BASKET})),
        ("the bagel and the roll— oops, just the roll, onto the tray", ({4}, {TRAY})),
        ("a white muffin and— well, just a white one, onto the tray", ({1}, {TRAY})),
        ("the bagel and, um... only the bagel. into the basket", ({3}, {BASKET})),
        ("put the bagel in the tray— er, the basket", ({3}, {BASKET})),
        ("the roll, uh, the white roll, in the basket, I mean— the brown basket", ({4}, {BASKET})),
    ],
)
def test_what_the_repair_says_replaces_what_was_broken_off(
    session_en: SessionFactory, bakery: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=bakery)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_only_the_repaired_part_is_asked_about(
    session_en: SessionFactory, bakery: SemanticMap
) -> None:
    first, reply = talk(
        session_en, "The bagel and the roll... no, no, just the roll. Tidy it away.", "the tray",
        scene=bakery,
    )  # fmt: skip
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    assert moves(reply) == ({4}, {TRAY}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "The bagel, um, would you put it in the basket",
        "the bagel... er, put it in the basket please",
        "Bagel, well, put that in the basket",
    ],
)
def test_a_clause_that_goes_on_with_what_was_said_withdraws_nothing(
    session_en: SessionFactory, bakery: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=bakery)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3}, {BASKET}), reply.text


def test_no_repair_without_something_withdrawn(
    session_en: SessionFactory, bakery: SemanticMap
) -> None:
    """ "ok, no, …": nothing named before the editing term, the utterance is read as it is."""
    (reply,) = talk(session_en, "ok, no, how many muffins are on the table?", scene=bakery)
    assert reply.act == "inform" and reply.answer == {"count": 2}, reply.text
