"""Exclusion that combines (issue 9 §2), in English, on a garage table of our own.

- What an exclusion leaves out may be several phrases joined by "and" ("except the red and
  green ones", "but the hammer and the glove"): each is left out, and the reply says each.
- A row said as the objects ("the back row, but not the tape") names every thing in it, as
  "everything in the back row" does.
- An exclusion chained with one more object ("…, then the tape too") goes where it goes.
- Two objects then a bare destination ("the hammer and the tape, bucket please") are two
  tasks for one container.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row (x 0.30) of four wrenches, left to right: red 1, blue 2, green 3, red 4; back row
#: (x 0.60): black hammer 5, yellow tape 6, yellow glove 7, red drill 8; a grey box on the left
#: (9), a blue bucket on the right (10).
_GARAGE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="wrench" color="red" shape="box" x="0.30" y="0.24" z="0.64" size="0.05"/>
  <object id="2" name="wrench" color="blue" shape="box" x="0.30" y="0.08" z="0.64" size="0.05"/>
  <object id="3" name="wrench" color="green" shape="box" x="0.30" y="-0.08" z="0.64" size="0.05"/>
  <object id="4" name="wrench" color="red" shape="box" x="0.30" y="-0.24" z="0.64" size="0.05"/>
  <object id="5" name="hammer" color="black" shape="box" x="0.60" y="0.21" z="0.65" size="0.08"/>
  <object id="6" name="tape" color="yellow" shape="cylinder" x="0.60" y="0.06" z="0.65" size="0.07"/>
  <object id="7" name="glove" color="yellow" shape="box" x="0.60" y="-0.09" z="0.64" size="0.06"/>
  <object id="8" name="drill" color="red" shape="box" x="0.60" y="-0.24" z="0.67" size="0.11"/>
  <object id="9" name="box" color="grey" shape="box" x="0.42" y="0.52" z="0.65" size="0.22"/>
  <object id="10" name="bucket" color="blue" shape="cylinder" x="0.42" y="-0.52" z="0.65" size="0.22"/>
</semantic_map>
"""
BOX, BUCKET = 9, 10


@pytest.fixture(scope="module")
def garage() -> SemanticMap:
    return parse_map(_GARAGE)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("all the wrenches except the red and green ones into the box", ({2}, {BOX})),
        ("every wrench but the blue one and the green one, in the bucket", ({1, 4}, {BUCKET})),
        (
            "everything in the back row except the hammer and the glove into the box",
            ({6, 8}, {BOX}),
        ),
        ("the back row, but not the tape, into the bucket", ({5, 7, 8}, {BUCKET})),
        ("the front row except the blue wrench -> box", ({1, 3, 4}, {BOX})),
        ("wrenches except the red ones -> bucket, then the tape too", ({2, 3, 6}, {BUCKET})),
        ("the hammer and the tape, bucket please", ({5, 6}, {BUCKET})),
        ("the yellow tape and the yellow glove, box please", ({6, 7}, {BOX})),
        ("the yellow glove and the yellow tape into the bucket", ({6, 7}, {BUCKET})),
        ("the red wrench on the left and the black hammer, box please", ({1, 5}, {BOX})),
        ("the red drill and the red wrench on the right into the box", ({8, 4}, {BOX})),
    ],
)
def test_what_is_left_out_and_what_is_added_both_count(
    session_en: SessionFactory, garage: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=garage)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_the_reply_says_each_thing_left_out(
    session_en: SessionFactory, garage: SemanticMap
) -> None:
    first, reply = talk(
        session_en, "everything in the back row except the hammer and the glove", "the box",
        scene=garage,
    )  # fmt: skip
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    assert "hammer" in reply.text and "glove" in reply.text, reply.text
    assert moves(reply) == ({6, 8}, {BOX}), reply.text


def test_a_destination_between_the_exclusion_and_the_and_ends_it(
    session_en: SessionFactory, garage: SemanticMap
) -> None:
    """ "… except the red ones in the box and the tape in the bucket": two commands."""
    (reply,) = talk(
        session_en,
        "put all the wrenches except the red ones in the box and the tape in the bucket",
        scene=garage,
    )
    assert reply.act == "confirm", reply.text
    assert [(set(i.objects), i.to) for i in reply.intentions] == [({2, 3}, BOX), ({6}, BUCKET)]
