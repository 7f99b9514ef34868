"""English kinds heldout24 showed (issue 9): non-native English and terse natives.

- An ordinal right after the verb, the article left out ("take third cup from right ..."),
  counts as "the third cup" does.
- A phrase that restates the object after a pause ("move mug, the red one on the left") is a
  description of its own: its place is the thing's, not where it goes.
- A colour said alone answers ("white", "ah no, black"); a colour word whose first WordNet
  noun sense is a person is never a person spoken to. Said twice ("grey, the grey bucket") it
  is one phrase.
- A learner's superlative of two words ("the cup most near to you", "the most far cup") is the
  superlative ("nearest", "farthest").
- An adjective inside "find somewhere ... for" ("somewhere tidy for the blue cup") keeps the
  "for" that names the object.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: one row of cups at x 0.60, left to right: 1 red, 2 white, 3 blue, 4 red (the blue one is
#: nearest the robot, at y -0.02); back row: 5 red mug left, 6 red mug right, 7 white mug;
#: jugs: 8 white, 9 black; roses at the front, left to right: 12 red, 13 white, 14 pink ("rose"
#: is also a verb's past). A white box (10) front left, a grey bucket (11) back right.
_CAFE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.60" y="0.30" z="0.66" size="0.08"/>
  <object id="2" name="cup" color="white" shape="cylinder" x="0.60" y="0.14" z="0.66" size="0.08"/>
  <object id="3" name="cup" color="blue" shape="cylinder" x="0.60" y="-0.02" z="0.66" size="0.08"/>
  <object id="4" name="cup" color="red" shape="cylinder" x="0.60" y="-0.18" z="0.66" size="0.08"/>
  <object id="5" name="mug" color="red" shape="cylinder" x="0.75" y="0.25" z="0.66" size="0.09"/>
  <object id="6" name="mug" color="red" shape="cylinder" x="0.75" y="-0.10" z="0.66" size="0.09"/>
  <object id="7" name="mug" color="white" shape="cylinder" x="0.75" y="0.05" z="0.66" size="0.09"/>
  <object id="8" name="jug" color="white" shape="cylinder" x="0.45" y="0.05" z="0.70" size="0.15"/>
  <object id="9" name="jug" color="black" shape="cylinder" x="0.45" y="-0.15" z="0.70" size="0.15"/>
  <object id="10" name="box" color="white" shape="box" x="0.35" y="0.52" z="0.65" size="0.24"/>
  <object id="12" name="rose" color="red" shape="cylinder" x="0.30" y="0.20" z="0.70" size="0.15"/>
  <object id="13" name="rose" color="white" shape="cylinder" x="0.30" y="0.05" z="0.70" size="0.15"/>
  <object id="14" name="rose" color="pink" shape="cylinder" x="0.30" y="-0.10" z="0.70" size="0.15"/>
  <object id="11" name="bucket" color="grey" shape="cylinder" x="0.80" y="-0.50" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX, BUCKET = 10, 11


@pytest.fixture(scope="module")
def cafe() -> SemanticMap:
    return parse_map(_CAFE)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put second rose from left in the box", ({13}, {BOX})),
        ("take third rose from left into bucket", ({14}, {BUCKET})),
        ("take third cup from right into the box", ({2}, {BOX})),
        ("move first mug from the right to the box", ({6}, {BOX})),
    ],
)
def test_an_ordinal_after_the_verb_counts(
    session_en: SessionFactory, cafe: SemanticMap, say: str, moved: object
) -> None:
    (reply,) = talk(session_en, say, scene=cafe)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put mug, the red one on the left", {5}),
        ("put the mug, the red one on the right", {6}),
        ("place cup, the red one at the left", {1}),
        ("move mug, the red one on the left", {5}),
    ],
)
def test_a_restated_object_keeps_its_place(
    session_en: SessionFactory, cafe: SemanticMap, say: str, moved: set[int]
) -> None:
    first, reply = talk(session_en, say, "the bucket", scene=cafe)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {BUCKET}), reply.text


def test_a_place_said_with_the_verb_still_says_where_it_goes(
    session_en: SessionFactory, cafe: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the white jug on the left", scene=cafe)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({8}, {BOX}), reply.text


@pytest.mark.parametrize("answer", ["white", "ah no, white", "oh, white", "no, black"])
def test_a_colour_alone_answers(session_en: SessionFactory, cafe: SemanticMap, answer: str) -> None:
    first, reply = talk(session_en, "the green jug into the box", answer, scene=cafe)
    assert first.act == "mismatch", first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({8 if "white" in answer else 9}, {BOX}), reply.text


def test_a_colour_said_twice_is_one_phrase(session_en: SessionFactory, cafe: SemanticMap) -> None:
    first, reply = talk(
        session_en, "the blue cup into the red bucket", "oh, grey, the grey bucket", scene=cafe
    )
    assert first.act == "mismatch", first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3}, {BUCKET}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the cup most near to you, put in the box", ({3}, {BOX})),
        ("put the most close cup in the bucket", ({3}, {BUCKET})),
        ("the most big jug into the box", None),  # both jugs one size: which one is asked
    ],
)
def test_most_and_an_adjective_is_its_superlative(
    session_en: SessionFactory, cafe: SemanticMap, say: str, moved: object
) -> None:
    (reply,) = talk(session_en, say, scene=cafe)
    if moved is None:
        assert "most" not in reply.text and reply.act != "fail", reply.text
        return
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "Could you find somewhere tidy for the blue cup?",
        "find somewhere sensible for the blue cup",
        "please find a good spot for the blue cup",
    ],
)
def test_an_adjective_inside_find_somewhere_for(
    session_en: SessionFactory, cafe: SemanticMap, say: str
) -> None:
    first, reply = talk(session_en, say, "the box", scene=cafe)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    assert moves(reply) == ({3}, {BOX}), reply.text
