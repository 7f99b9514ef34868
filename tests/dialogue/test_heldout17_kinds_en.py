"""English dialogue kinds heldout17 showed (issue 9 §1), on a deli counter of our own.

- A plural WordNet's morphy does not undo ("chilies": -ies on a word in -i, not -y) is the
  singular WordNet has, in a request and in a how-many question.
- Fillers of older, polite speakers: an address ("dear"), a politeness condition ("if it's no
  bother"), a polite opening ("I was wondering if you could"), and whole clauses that are
  asides: a word search ("in the, oh, what do you call it, the crate"), self-talk ("let me
  see."), a tag ("..., will you."). They ask nothing and deny nothing. Alone, "what is it?" is
  still a question.
- "heavy" is a size ("the heavy jar" is the big one).
- "right" before a preposition is emphasis ("the thing right at the back"), not the side.
- "The middle one of the front row" is one thing, as "the middle one" is.
- A cloth the things lie on is the platform ("the loaf on the tablecloth").
- "How many jars?" - "both pieces": a word for any object counts the kind said, it does not
  widen it to everything; a definite plural said last ("jars, please, the white ones") is all.
- A compound WordNet has whose head is the scene's name ("the garlic press" beside a press) is
  that thing, its head a noun even where it could be a verb; "the press thing" is the
  press.
- "Which spoon on the left: the red one or the white one?" - "the red one": that one of those
  offered, where the robot kept the tied place and found no red spoon "on the left".
- "One of the avocados" is any one of them (the robot picks and says which), as "an avocado" is.
- A conjunction broken off by a self-repair ("in the crate and, no wait, in the bucket") belongs
  to what the repair abandons: it joins nothing.
- An afterthought that says a superlative of distance again ("the one closest to you, the near
  one") keeps the superlative, not the whole front side.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row left to right: 1 green avocado (x 0.30, the frontmost), 2 black avocado (x 0.32,
#: the closest to the robot), 3 red chili; 4 big jar, 5 small jar at x 0.45; 6 a loaf at the
#: back, 9 a silver (garlic) press at the back right; spoons red 10 and white 11 on the right tie
#: for the leftmost spoon (same y); a grey crate left (7), a blue bucket right
#: (8).
_DELI = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="avocado" color="green" shape="sphere" x="0.30" y="0.20" z="0.66" size="0.07"/>
  <object id="2" name="avocado" color="black" shape="sphere" x="0.32" y="0.02" z="0.66" size="0.07"/>
  <object id="3" name="chili" color="red" shape="cylinder" x="0.30" y="-0.16" z="0.65" size="0.05"/>
  <object id="4" name="jar" color="white" shape="cylinder" x="0.45" y="0.12" z="0.68" size="0.11"/>
  <object id="5" name="jar" color="white" shape="cylinder" x="0.45" y="-0.08" z="0.66" size="0.07"/>
  <object id="6" name="loaf" color="brown" shape="box" x="0.60" y="0.00" z="0.67" size="0.09"/>
  <object id="9" name="press" color="silver" shape="box" x="0.62" y="-0.20" z="0.66" size="0.08"/>
  <object id="10" name="spoon" color="red" shape="box" x="0.45" y="-0.33" z="0.63" size="0.04"/>
  <object id="11" name="spoon" color="white" shape="box" x="0.62" y="-0.33" z="0.63" size="0.04"/>
  <object id="7" name="crate" color="grey" shape="box" x="0.42" y="0.52" z="0.65" size="0.22"/>
  <object id="8" name="bucket" color="blue" shape="box" x="0.42" y="-0.52" z="0.65" size="0.22"/>
</semantic_map>
"""
CRATE, BUCKET = 7, 8


@pytest.fixture(scope="module")
def deli() -> SemanticMap:
    return parse_map(_DELI)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put all the avocadoes in the crate", ({1, 2}, {CRATE})),
        ("the chilies go in the bucket", ({3}, {BUCKET})),
        ("the loaf into the bucket, dear.", ({6}, {BUCKET})),
        ("the black avocado in the crate, if it's no bother", ({2}, {CRATE})),
        ("I was wondering if you could put the loaf into the crate.", ({6}, {CRATE})),
        ("the chili, in the, oh, what do you call it, the bucket.", ({3}, {BUCKET})),
        ("let me see. the green avocado into the bucket.", ({1}, {BUCKET})),
        ("put the loaf in the crate, will you.", ({6}, {CRATE})),
        ("the heavy jar into the crate", ({4}, {CRATE})),
        ("the avocado closest to you, the near one, into the bucket", ({2}, {BUCKET})),
        ("the avocado, the one right at the front, into the crate", ({1}, {CRATE})),
        ("put the loaf on the tablecloth into the crate", ({6}, {CRATE})),
        ("put the middle one of the front row into the bucket", ({2}, {BUCKET})),
        ("put the garlic press in the crate", ({9}, {CRATE})),
        ("the press thing into the bucket", ({9}, {BUCKET})),
    ],
)
def test_a_polite_or_wandering_request_reaches_its_outcome(
    session_en: SessionFactory, deli: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=deli)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    ("say", "count"), [("how many chilies are there?", 1), ("how many avocados?", 2)]
)
def test_how_many_of_a_plural_morphy_does_not_undo(
    session_en: SessionFactory, deli: SemanticMap, say: str, count: int
) -> None:
    (reply,) = talk(session_en, say, scene=deli)
    assert reply.act == "inform" and reply.answer is not None, reply.text
    assert reply.answer["count"] == count, reply.text


def test_a_word_search_alone_is_still_a_question(
    session_en: SessionFactory, deli: SemanticMap
) -> None:
    """Only beside other words is "what is it" an aside; alone the robot does not confirm."""
    (reply,) = talk(session_en, "what is it?", scene=deli)
    assert reply.act != "confirm", reply.text


@pytest.mark.parametrize(
    "say",
    ["The loaf, dear.", "Now then, where was I. The loaf, please.", "Oh dear, the loaf. Um."],
)
def test_an_object_said_with_fillers_asks_where_it_goes(
    session_en: SessionFactory, deli: SemanticMap, say: str
) -> None:
    """Self-talk and an address neither ask a question nor hide the object named."""
    (reply,) = talk(session_en, say, scene=deli)
    assert reply.act == "ask" and "Des_name" in reply.slots, reply.text


def test_both_pieces_counts_the_kind_asked_about(
    session_en: SessionFactory, deli: SemanticMap
) -> None:
    first, reply = talk(session_en, "I'd like jars in the bucket.", "Both pieces.", scene=deli)
    assert first.act == "ask" and first.slots == ("Obj_qty",), first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({4, 5}, {BUCKET}), reply.text


def test_a_definite_plural_said_last_is_all_of_them(
    session_en: SessionFactory, deli: SemanticMap
) -> None:
    first, reply = talk(session_en, "Jars, please, the white ones.", "the crate", scene=deli)
    assert first.act == "ask" and "Obj_qty" not in first.slots, first.text
    assert moves(reply) == ({4, 5}, {CRATE}), reply.text


def test_a_colour_picks_one_of_the_tied_objects_offered(
    session_en: SessionFactory, deli: SemanticMap
) -> None:
    first, reply = talk(
        session_en, "put the spoon on the left in the bucket", "the red one", scene=deli
    )
    assert first.act == "mismatch" and "Obj_location" in first.slots, first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({10}, {BUCKET}), reply.text


def test_one_of_a_plural_is_any_of_them(session_en: SessionFactory, deli: SemanticMap) -> None:
    (reply,) = talk(session_en, "put one of the avocados in the crate", scene=deli)
    assert reply.act == "confirm", reply.text
    objects, to = moves(reply)
    assert len(objects) == 1 and objects <= {1, 2} and to == {CRATE}, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "put the loaf in the crate and, no wait, in the bucket",
        "the loaf into the crate and - sorry - into the bucket",
    ],
)
def test_a_conjunction_broken_off_by_a_repair_joins_nothing(
    session_en: SessionFactory, deli: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=deli)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({6}, {BUCKET}), reply.text
