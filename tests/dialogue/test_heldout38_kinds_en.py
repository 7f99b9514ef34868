"""English kinds heldout37/38 showed (issue 9): an expert's terse commands and an elderly
user's long ones, on a bench of our own.

- "everything in row 2 except the clamp, left bin": a number said right after "row" or
  "column" is the row's rank, as "the second row" is (before, "2" was read as a count of its
  own and the row was dropped, so the place after it was lost too).
- "Of the two silver bangles, dear, the smaller bangle, please": the group said first, in an
  of-phrase, narrows the phrase after it (its colour kept) as "the smaller of the two silver
  bangles" does.
- "Could I have clamps put in the box?": after an auxiliary a word's "-s" form is a noun's
  plural, no verb (before, "clamps" was tagged the verb "clamp" and nothing was understood).
- "Not yellow? Red, then, dear — the red spool on the right": a "then" set off by commas after a lone
  word closes it ("in that case"), no second command; "put X in Y, then, Z in W" stays two.
- "The ring nearest to me — er, nearest to you, I mean, dear — the gold ring": an editing
  term that closes a repair set off by dashes confirms it; the phrase after the dash goes on
  with the one repaired (before, it replaced the repaired place).
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row: red spools big 1, small 2; row 2: smallest, blue spool 3, silver clamp 4, red thimble 5; row 3:
#: green spool 6, gold clamp 7. A brown bin left 8, one right 9, a white box 10.
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spool" color="red" shape="cylinder" x="0.30" y="0.15" z="0.66" size="0.06"/>
  <object id="2" name="spool" color="red" shape="cylinder" x="0.30" y="-0.15" z="0.65" size="0.04"/>
  <object id="3" name="spool" color="blue" shape="cylinder" x="0.45" y="0.20" z="0.65" size="0.03"/>
  <object id="4" name="clamp" color="silver" shape="box" x="0.45" y="0.00" z="0.66" size="0.08"/>
  <object id="5" name="thimble" color="red" shape="cylinder" x="0.45" y="-0.20" z="0.65" size="0.03"/>
  <object id="6" name="spool" color="green" shape="cylinder" x="0.60" y="0.15" z="0.66" size="0.06"/>
  <object id="7" name="clamp" color="gold" shape="box" x="0.60" y="-0.15" z="0.66" size="0.08"/>
  <object id="8" name="bin" color="brown" shape="box" x="0.80" y="0.42" z="0.65" size="0.26"/>
  <object id="9" name="bin" color="brown" shape="box" x="0.80" y="-0.42" z="0.65" size="0.26"/>
  <object id="10" name="box" color="white" shape="box" x="0.33" y="0.47" z="0.65" size="0.22"/>
</semantic_map>
"""
LEFT_BIN, BOX = 8, 10


@pytest.fixture(scope="module")
def craft_table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("Everything in row 2 except the clamp, left bin.", {3, 5}, LEFT_BIN),
        ("Everything in row 2, left bin.", {3, 4, 5}, LEFT_BIN),
        ("put the spool in row three into the white box", {6}, BOX),
        ("the clamp in row 2 into the box", {4}, BOX),
        ("Everything in row 3 except the spools, white box.", {7}, BOX),
    ],
)
def test_a_number_after_row_is_the_rows_rank(
    session_en: SessionFactory, craft_table: SemanticMap, say: str, meant: set[int], to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=craft_table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {to}), proposal.text


@pytest.mark.parametrize(
    "say",
    [
        "Of the two red spools, dear, the smaller spool, please — into the white box.",
        "Of the red spools, the smaller one into the white box.",
        "the smaller of the two red spools into the white box",
    ],
)
def test_a_group_said_first_narrows_the_phrase_after_it(
    session_en: SessionFactory, craft_table: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=craft_table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({2}, {BOX}), proposal.text


@pytest.mark.parametrize(
    "say",
    [
        "Could I have clamps put in the white box, dear?",
        "Can I have clamps moved to the white box?",
    ],
)
def test_a_plural_after_have_is_the_thing_not_a_verb(
    session_en: SessionFactory, craft_table: SemanticMap, say: str
) -> None:
    reply, proposal, done = talk(session_en, say, "both", "yes", scene=craft_table)
    assert reply.act == "ask", reply.text  # how many clamps
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({4, 7}, {BOX}), proposal.text


def test_a_then_after_a_lone_word_is_in_that_case(
    session_en: SessionFactory, craft_table: SemanticMap
) -> None:
    complaint, proposal, done = talk(
        session_en,
        "the yellow spool into the white box, please",
        "Not yellow? Red, then, dear — the red spool on the right.",
        "yes",
        scene=craft_table,
    )
    assert complaint.act == "mismatch", complaint.text
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({2}, {BOX}), proposal.text


def test_a_then_after_a_command_still_joins_two(
    session_en: SessionFactory, craft_table: SemanticMap
) -> None:
    proposal, done = talk(
        session_en,
        "put the blue spool in the white box, then, the gold clamp in the left bin",
        "yes",
        scene=craft_table,
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({3, 7}, {BOX, LEFT_BIN}), proposal.text


@pytest.mark.parametrize(
    "say",
    [
        "The clamp nearest to me — er, nearest to you, I mean, dear — the clamp, into the white box.",
        "The clamp farthest from you — no, sorry, nearest to you, I mean — the clamp, into the white box.",
        # every dash the tokenizer knows sets the part off alike: the horizontal bar, the
        # figure dash, the minus sign, a run of hyphens
        "The clamp nearest to me \u2015 er, nearest to you, I mean, dear \u2015 the clamp, into the white box.",
        "The clamp nearest to me \u2012 er, nearest to you, I mean, dear \u2012 the clamp, into the white box.",
        "The clamp nearest to me \u2212 er, nearest to you, I mean, dear \u2212 the clamp, into the white box.",
        "The clamp nearest to me --- er, nearest to you, I mean, dear --- the clamp, into the white box.",
    ],
)
def test_a_repair_closed_inside_dashes_keeps_its_place(
    session_en: SessionFactory, craft_table: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=craft_table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({4}, {BOX}), proposal.text
