"""Requests typed in a hurry on a phone (issue 9, heldout33's kinds, with a scene of our own).

- Texting shorthand reads as the words it stands for everywhere, also where the dialogue
  splits a request into its parts ("n" joins two things as "and" does) or reads an answer
  ("all of em"); "2" before "the" or "u" is "to".
- A slip of typing is the word meant ("moev", "evry … exept", "i ment", "wite"), and the
  confirmation names what was taken, so the user can object.
- A colour word that is the name of things on the table ("cream") names them where it ends
  the phrase ("the white cream").
- A real word the robot does not know is still a thing not on the table ("the kiwis"), and a
  slip near two words alike is said back, nothing guessed.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a bathroom shelf: a red mug (1) and a blue one (2) at the left; a green cup (3) and a grey
#: one (4) in the middle; a big white cream (5) at the right and a small yellow one (6) at the
#: left; a white towel (7) at the back; a box (10) at the front right, a bucket (11) at the
#: back right.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="red" shape="cylinder" x="0.30" y="0.30" z="0.66" size="0.08"/>
  <object id="2" name="mug" color="blue" shape="cylinder" x="0.45" y="0.30" z="0.66" size="0.08"/>
  <object id="3" name="cup" color="green" shape="cylinder" x="0.40" y="0.05" z="0.66" size="0.07"/>
  <object id="4" name="cup" color="grey" shape="cylinder" x="0.40" y="-0.15" z="0.66" size="0.07"/>
  <object id="5" name="cream" color="white" shape="cylinder" x="0.60" y="-0.10" z="0.66" size="0.10"/>
  <object id="6" name="cream" color="yellow" shape="cylinder" x="0.60" y="0.10" z="0.66" size="0.06"/>
  <object id="7" name="towel" color="white" shape="box" x="0.70" y="0.20" z="0.66" size="0.12"/>
  <object id="10" name="box" color="white" shape="box" x="0.35" y="-0.50" z="0.65" size="0.24"/>
  <object id="11" name="bucket" color="grey" shape="cylinder" x="0.80" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX, BUCKET = 10, 11


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("lines", "moved", "to", "named"),
    [
        (("red mug n blue mug in the box pls",), {1, 2}, BOX, "blue mug"),
        (("moev the mug closest 2 u 2 the bucket",), {1}, BUCKET, "mug"),
        (("evry cup exept the green one in the bucket",), {4}, BUCKET, "except"),
        (("put the mugs in the box, i ment the bucket",), {1, 2}, BUCKET, "bucket"),
        (("the wite cream into the box thx",), {5}, BOX, "white cream"),
        (("the white cream into the bucket",), {5}, BUCKET, "white cream"),
        (("cups into the bucket", "all of em"), {3, 4}, BUCKET, "two cups"),
    ],
)
def test_hurried_typing_is_read_as_meant(
    session_en: SessionFactory,
    shelf: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
    named: str,
) -> None:
    reply = talk(session_en, *lines, scene=shelf)[-1]
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {to}), reply.text
    assert named in reply.text  # what was taken is said, so the user can object


def test_whats_on_the_table_rn(session_en: SessionFactory, shelf: SemanticMap) -> None:
    reply = talk(session_en, "whats on the table rn", scene=shelf)[-1]
    assert reply.act == "inform", reply.text
    assert reply.answer is not None and set(reply.answer["objects"]) == {1, 2, 3, 4, 5, 6, 7}


@pytest.mark.parametrize(
    ("say", "word"),
    [
        ("put the kiwis in the box", "kiwi"),  # a real word: no such thing here
        ("the bleck mug in the box", "bleck"),  # black or block: nothing black here, not guessed
    ],
)
def test_a_word_not_known_is_said_back(
    session_en: SessionFactory, shelf: SemanticMap, say: str, word: str
) -> None:
    reply = talk(session_en, say, scene=shelf)[-1]
    assert reply.act != "confirm" and not reply.intentions, reply.text
    assert word in reply.text
