"""English kinds heldout26 showed (issue 9 §1, location that combines): engineers' precise
spatial instructions, on a kitchen bench of our own.

- "the second row from the back": rows counted from the side said after the row's rank.
- "the leftmost thing, the big red spatula": a phrase whose noun names any thing, followed by
  one that names the thing, is that thing where the first phrase says it is.
- "the green ladle, second row, third from the left": a rank said with the row, past the end
  of the thing's kind there, is the place in the row, whatever stands in it.
- "the staple second from the left": a noun WordNet also has as an adjective ("staple",
  "spare") is the noun before an ordinal that counts from a side.
- "every silver part": "part", like "piece", is a word for any thing.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row, left to right: funnels red 1, blue 2, staples silver 3, gold 4, white whisk 5;
#: row 2: jugs big 6, small 7 (white), green ladle 8, grey sieve 9; row 3: spatulas big red
#: 10, small red 11, small yellow 12, silver grater 13; back row: grey whisk 14, green funnel
#: 15. Grey bins front left 16 and back left 17, a white box back right 18.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="funnel" color="red" shape="cylinder" x="0.30" y="0.24" z="0.66" size="0.07"/>
  <object id="2" name="funnel" color="blue" shape="cylinder" x="0.30" y="0.12" z="0.66" size="0.07"/>
  <object id="3" name="staple" color="silver" shape="box" x="0.30" y="0.00" z="0.64" size="0.03"/>
  <object id="4" name="staple" color="gold" shape="box" x="0.30" y="-0.12" z="0.64" size="0.03"/>
  <object id="5" name="whisk" color="white" shape="cylinder" x="0.30" y="-0.24" z="0.66" size="0.08"/>
  <object id="6" name="jug" color="white" shape="cylinder" x="0.45" y="0.20" z="0.70" size="0.14"/>
  <object id="7" name="jug" color="white" shape="cylinder" x="0.45" y="0.05" z="0.67" size="0.09"/>
  <object id="8" name="ladle" color="green" shape="cylinder" x="0.45" y="-0.10" z="0.67" size="0.12"/>
  <object id="9" name="sieve" color="grey" shape="cylinder" x="0.45" y="-0.25" z="0.66" size="0.10"/>
  <object id="10" name="spatula" color="red" shape="box" x="0.60" y="0.20" z="0.67" size="0.15"/>
  <object id="11" name="spatula" color="red" shape="box" x="0.60" y="0.05" z="0.66" size="0.10"/>
  <object id="12" name="spatula" color="yellow" shape="box" x="0.60" y="-0.10" z="0.66" size="0.10"/>
  <object id="13" name="grater" color="silver" shape="box" x="0.60" y="-0.25" z="0.68" size="0.12"/>
  <object id="14" name="whisk" color="grey" shape="cylinder" x="0.72" y="0.15" z="0.66" size="0.08"/>
  <object id="15" name="funnel" color="green" shape="cylinder" x="0.72" y="0.00" z="0.66" size="0.07"/>
  <object id="16" name="bin" color="grey" shape="cylinder" x="0.35" y="0.55" z="0.65" size="0.24"/>
  <object id="17" name="bin" color="grey" shape="cylinder" x="0.78" y="0.45" z="0.65" size="0.24"/>
  <object id="18" name="box" color="white" shape="box" x="0.78" y="-0.45" z="0.65" size="0.26"/>
</semantic_map>
"""
FRONT_BIN, BACK_BIN, BOX = 16, 17, 18


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("the leftmost one in the second row from the back into the box", 10, BOX),
        ("put the sieve in the third row from the back in the box", 9, BOX),
        ("the rightmost thing in the second row from the front goes in the box", 9, BOX),
        (
            "In the second row from the back, the leftmost thing, the big red spatula, goes into the box.",
            10,
            BOX,
        ),
        (
            "the thing on the far left of the back row, the grey whisk, into the back bin",
            14,
            BACK_BIN,
        ),
        ("the green ladle, second row, third from the left, into the box", 8, BOX),
        ("the grater, third row, fourth from the left, into the box", 13, BOX),
        ("The staple second from the left, into the box.", 4, BOX),
        ("put the staple second from the right in the front row in the box", 3, BOX),
    ],
)
def test_a_place_said_in_parts_picks_the_one_meant(
    session_en: SessionFactory, bench: SemanticMap, say: str, meant: int, to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=bench)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({meant}, {to}), proposal.text


def test_a_rank_the_row_does_not_have_is_no_thing(
    session_en: SessionFactory, bench: SemanticMap
) -> None:
    """ "the ladle, second row, fifth from the left": the row has four things; nothing is
    picked, the robot says so."""
    (reply,) = talk(
        session_en, "the ladle, second row, fifth from the left, into the box", scene=bench
    )
    assert reply.act != "confirm", reply.text


def test_a_part_is_any_thing(session_en: SessionFactory, bench: SemanticMap) -> None:
    (reply,) = talk(session_en, "every silver part on the table goes in the box", scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3, 13}, {BOX}), reply.text
