"""English kinds heldout25 showed (issue 9 §1, corrections replace): busy parents interrupted
by their children and correcting themselves, on a nursery shelf of our own.

- A number said as the repair ("... actually make that three", "no, actually, just one")
  counts the things, never the destination; editing terms said one after another ("no,
  actually,") are one marker.
- "the blue rattle — no wait, the other one —": another thing of that kind, not the one
  withdrawn (its colour goes with it).
- A phrase broken off for another is no list ("Put bibs — no, rattles — in the bin"), nor is
  a sentence that says the object again after "No," ("The pink bib. No, the blue rattle.").
- An interruption set off by dashes that calls someone by name or tells what another person
  does, and names nothing on the table ("— Ben, shoes! —", "— hold on, Oscar's climbing
  again —"), is no part of the request.
- "for the party": what the request is for names no thing and is no word to say back; an
  unknown noun there still is ("for the florp").
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row, left to right: crayons red 1, red 2, blue 3, red 4, green 5; row 2: rattles
#: yellow 6, blue 7, bibs white 8, pink 9; row 3: green beaker 10, silver spoon 11, red mitten
#: 12. White baskets front left 13 and front right 14, a blue tray back left 15 holding a
#: yellow rattle 17, a grey bin back right 16.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="crayon" color="red" shape="cylinder" x="0.30" y="0.24" z="0.64" size="0.05"/>
  <object id="2" name="crayon" color="red" shape="cylinder" x="0.30" y="0.12" z="0.64" size="0.05"/>
  <object id="3" name="crayon" color="blue" shape="cylinder" x="0.30" y="0.00" z="0.64" size="0.05"/>
  <object id="4" name="crayon" color="red" shape="cylinder" x="0.30" y="-0.12" z="0.64" size="0.05"/>
  <object id="5" name="crayon" color="green" shape="cylinder" x="0.30" y="-0.24" z="0.64" size="0.05"/>
  <object id="6" name="rattle" color="yellow" shape="cylinder" x="0.45" y="0.20" z="0.66" size="0.08"/>
  <object id="7" name="rattle" color="blue" shape="cylinder" x="0.45" y="0.05" z="0.66" size="0.08"/>
  <object id="8" name="bib" color="white" shape="box" x="0.45" y="-0.10" z="0.64" size="0.10"/>
  <object id="9" name="bib" color="pink" shape="box" x="0.45" y="-0.25" z="0.64" size="0.10"/>
  <object id="10" name="beaker" color="green" shape="cylinder" x="0.60" y="0.15" z="0.67" size="0.09"/>
  <object id="11" name="spoon" color="silver" shape="box" x="0.60" y="0.00" z="0.64" size="0.12"/>
  <object id="12" name="mitten" color="red" shape="box" x="0.60" y="-0.15" z="0.64" size="0.10"/>
  <object id="13" name="basket" color="white" shape="box" x="0.35" y="0.55" z="0.65" size="0.24"/>
  <object id="14" name="basket" color="white" shape="box" x="0.35" y="-0.55" z="0.65" size="0.24"/>
  <object id="15" name="tray" color="blue" shape="box" x="0.78" y="0.45" z="0.65" size="0.26"/>
  <object id="16" name="bin" color="grey" shape="cylinder" x="0.78" y="-0.45" z="0.65" size="0.24"/>
  <object id="17" name="rattle" color="yellow" shape="cylinder" x="0.78" y="0.45" z="0.66" size="0.08"/>
</semantic_map>
"""
LEFT_BASKET, RIGHT_BASKET, TRAY, BIN = 13, 14, 15, 16
RED_CRAYONS = {1, 2, 4}


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    "say",
    [
        "Two red crayons into the grey bin... actually make that three.",
        "Put two red crayons in the bin — sorry, three.",
    ],
)
def test_a_number_said_as_the_repair_counts_the_things(
    session_en: SessionFactory, shelf: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (RED_CRAYONS, {BIN}), reply.text


def test_editing_terms_one_after_another_are_one_repair(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(
        session_en, "Put two red crayons in the bin, no, actually, just one.", scene=shelf
    )
    assert reply.act == "confirm", reply.text
    taken, to = moves(reply)
    assert len(taken) == 1 and taken <= RED_CRAYONS and to == {BIN}, reply.text


def test_the_other_one_as_a_repair_is_not_the_one_withdrawn(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    """The other loose rattle (the yellow one in the tray is no candidate)."""
    (reply,) = talk(
        session_en,
        "Put the blue rattle — no wait, the other one — in the left basket.",
        scene=shelf,
    )
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({6}, {LEFT_BASKET}), reply.text


def test_a_phrase_broken_off_for_another_is_no_list(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    asked, reply = talk(session_en, "Put bibs — no, rattles — in the bin.", "both", scene=shelf)
    assert asked.act == "ask" and asked.slots == ("Obj_qty",), asked.text
    assert "rattles" in asked.text, asked.text
    assert moves(reply) == ({6, 7}, {BIN}), reply.text


def test_a_sentence_that_says_the_object_again_after_no_replaces_it(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    asked, reply = talk(session_en, "The pink bib. No, the blue rattle.", "the bin", scene=shelf)
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({7}, {BIN}), reply.text


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("Put the beaker and the spoon — Ben, shoes! — in the blue tray.",), ({10, 11}, {TRAY})),
        (("The mitten — hold on, Oscar's climbing again — the mitten.", "the bin"), ({12}, {BIN})),
        (("Put the beaker — oh hold on, he's crying — in the bin.",), ({10}, {BIN})),
        (("Put the spoon in the bin — Lily, hands in your lap.",), ({11}, {BIN})),
    ],
)
def test_an_interruption_to_someone_else_is_no_part_of_the_request(
    session_en: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...], moved: object
) -> None:
    *_, reply = talk(session_en, *lines, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_what_the_request_is_for_is_no_word_to_say_back(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    complaint, asked, reply = talk(
        session_en, "Three mittens, um, for the party.", "just the one then", "the bin", scene=shelf
    )
    assert complaint.act == "mismatch" and complaint.slots == ("Obj_qty",), complaint.text
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert moves(reply) == ({12}, {BIN}), reply.text


def test_an_unknown_noun_in_a_purpose_is_still_said_back(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "the spoon for the florp", scene=shelf)
    assert "'florp'" in reply.text, reply.text
