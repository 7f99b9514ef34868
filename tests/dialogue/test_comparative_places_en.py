"""A comparative place word read as itself, not as its lemma (issue 9, heldout37); a count
echoed, then one thing pointed at (heldout32).

"Of the two stakes, dear, the nearer stake, please": "nearer" is the comparative of "nearest",
as "closer" is of "closest" (by distance from the arm); its lemma "near" is the front half of
the table. Two stakes as far forward as each other were a tie ("I cannot tell which stake is
at the front"); the one nearer the arm is meant.

"Scoops, both of them." with one scoop, then "both? there's just the one, then that one": the
echoed "both?" was taken again (the robot gave up); what follows the echo says one thing, as
"just the one then" does.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: two stakes side by side at x 0.62: 1 far to the left (y 0.27), 2 near the middle (y 0.07,
#: nearer the arm); a kneeler 3 at the front, a box 4
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="stake" color="green" shape="cylinder" x="0.62" y="0.27" z="0.72" size="0.20"/>
  <object id="2" name="stake" color="green" shape="cylinder" x="0.62" y="0.07" z="0.72" size="0.20"/>
  <object id="3" name="kneeler" color="blue" shape="box" x="0.35" y="-0.13" z="0.71" size="0.18"/>
  <object id="4" name="box" color="orange" shape="box" x="0.34" y="-0.52" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    "say",
    [
        "Of the two stakes, dear, the nearer stake, please, into the orange box.",
        "the nearer stake into the box",
        "put the stake that's nearer into the box",
        "the closer stake into the box",
    ],
)
def test_nearer_is_by_distance(session_en: SessionFactory, bench: SemanticMap, say: str) -> None:
    reply = talk(session_en, say, scene=bench)[-1]
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {4}), reply.text


@pytest.mark.parametrize(
    "answer",
    ["both? there's just the one, then that one", "both? then that one", "two? that one then"],
)
def test_a_count_echoed_then_one_pointed_at(
    session_en: SessionFactory, bench: SemanticMap, answer: str
) -> None:
    complaint, *_, reply = talk(
        session_en, "Kneelers, both of them.", answer, "the box", scene=bench
    )
    assert complaint.act == "mismatch" and complaint.slots == ("Obj_qty",), complaint.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3}, {4}), reply.text
