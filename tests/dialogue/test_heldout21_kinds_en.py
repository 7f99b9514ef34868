"""English dialogue kinds heldout21 showed (issue 9 §2), on a kitchen bench of our own.

- A sentence that names only one more object and closes with "too", "as well" or "also",
  said after a whole command ("Whisk into the orange bin. The ladle too."), adds that object
  to the command, as ", and the ladle too" does; it is never dropped.
- A headless ordinal ("the third from the right", no noun, no "one") is one object, and a row
  said first ("In the front row, the third from the right goes ...") narrows it: the row's
  "in" makes no destination of them.
- "What's in that one?" with no container said before points at some container, as "what's
  in it?" does: the robot asks which, and answers about the one named.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row left to right: 1 whisk, 2 ladle, 3 grater, 4 spatula; back row: 5 tongs,
#: 6 sieve, 7 peeler; a blue tray (8) left, an orange bin (9) right.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="whisk" color="silver" shape="box" x="0.32" y="0.24" z="0.64" size="0.05"/>
  <object id="2" name="ladle" color="black" shape="box" x="0.31" y="0.08" z="0.64" size="0.05"/>
  <object id="3" name="grater" color="silver" shape="box" x="0.30" y="-0.08" z="0.64" size="0.05"/>
  <object id="4" name="spatula" color="red" shape="box" x="0.31" y="-0.24" z="0.64" size="0.05"/>
  <object id="5" name="tongs" color="black" shape="box" x="0.58" y="0.16" z="0.64" size="0.05"/>
  <object id="6" name="sieve" color="white" shape="box" x="0.59" y="-0.02" z="0.64" size="0.05"/>
  <object id="7" name="peeler" color="green" shape="box" x="0.60" y="-0.20" z="0.64" size="0.05"/>
  <object id="8" name="tray" color="blue" shape="box" x="0.45" y="0.52" z="0.65" size="0.22"/>
  <object id="9" name="bin" color="orange" shape="box" x="0.45" y="-0.52" z="0.65" size="0.22"/>
</semantic_map>
"""
TRAY, BIN = 8, 9
#: the same bench with a lemon (10) in the bin
_FILLED = _BENCH.replace(
    '  <object id="9"',
    '  <object id="10" name="lemon" color="yellow" shape="sphere" x="0.45" y="-0.52"'
    ' z="0.70" size="0.05"/>\n  <object id="9"',
)


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Whisk into the orange bin. The ladle too.", ({1, 2}, {BIN})),
        ("Put the sieve on the blue tray. The peeler as well.", ({6, 7}, {TRAY})),
        ("put the tongs in the bin. the grater also", ({5, 3}, {BIN})),
        ("The spatula into the tray! The whisk too.", ({4, 1}, {TRAY})),
    ],
)
def test_a_sentence_of_one_more_object_adds_it_to_the_command(
    session_en: SessionFactory, bench: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_sentence_that_names_no_object_adds_nothing(
    session_en: SessionFactory, bench: SemanticMap
) -> None:
    """ "Too bad." closes with no object: the command before it stands alone."""
    (reply,) = talk(session_en, "Put the tongs in the bin. Too bad.", scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({5}, {BIN}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("In the back row, the second from the left goes in the blue tray.", ({6}, {TRAY})),
        ("In the front row, the third from the right goes in the orange bin.", ({2}, {BIN})),
        ("in the front row, the second one from the left into the tray", ({2}, {TRAY})),
        ("in the back row, the first from the right into the bin", ({7}, {BIN})),
        ("put the second from the left in the back row in the tray", ({6}, {TRAY})),
        ("the second from the left goes in the bin", ({5}, {BIN})),
    ],
)
def test_a_headless_ordinal_names_one_object_of_the_row(
    session_en: SessionFactory, bench: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    ("ask", "answer", "inside"),
    [
        ("What's in that one?", "the orange bin", [10]),
        ("what is inside this one?", "the blue tray", []),
    ],
)
def test_what_is_in_that_one_asks_which_container(
    session_en: SessionFactory, ask: str, answer: str, inside: list[int]
) -> None:
    which, told = talk(session_en, ask, answer, scene=parse_map(_FILLED))
    assert which.act == "ask" and "Des_location" in which.slots, which.text
    assert told.act == "inform" and told.answer is not None, told.text
    assert told.answer["objects"] == inside, told.text
