"""English dialogue kinds heldout13 showed (issue 9 §1), on a sewing table of our own.

- A how-many question about a container word the scene lacks ("how many laundry bags?"
  beside a box) counts that word's things, none here: the nearest container stands in for
  another container word only as a destination.
- Objects listed after a command, each after ", and" ("put A in X, and B, and C too"), are
  more objects of that command, going where it says; none is dropped with its "and".
- A self-repair that says the whole noun phrase again ("the spool at the front left into the
  basket, oh wait, the blue spool") replaces the withdrawn phrase, its place too; one without
  its noun ("…, sorry, on the right") restates only what it says.
- "A red one" answering which one (or offered after "no green ones?") is a singular
  indefinite, as "a red spool" is: any one of those that fit will do, the robot picks one.
- "I'd like the thimble put away", "I want X set aside": a verb of wanting, its object, and
  a put verb as that object's participle (not a noun "put" to say back).
- A command that breaks off after "in the" ("put the red spool at the far left into the")
  began a destination: the place before it tells which object, and where it goes is asked.
- "The ones at each end", "at both ends": the first and the last of the group along the line
  it stands in; two of them.
- A rank said apart from the colour ("the red one, third from the left") counts along the
  row of that kind, and the one it picks must have the colour; said with the colour ("the
  third red spool from the left") it counts among the red ones.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row, left to right: 1 red, 2 white, 3 red, 4 blue, 5 red spools; back row: 6 big
#: yellow button, 7 small yellow button, 8 a grey thimble; a wicker basket on the left (9), a
#: green box on the right (10), a white bowl at the back (11) holding a spool (12).
_SEWING = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spool" color="red" shape="cylinder" x="0.31" y="0.22" z="0.66" size="0.06"/>
  <object id="2" name="spool" color="white" shape="cylinder" x="0.31" y="0.11" z="0.66" size="0.06"/>
  <object id="3" name="spool" color="red" shape="cylinder" x="0.31" y="0.00" z="0.66" size="0.06"/>
  <object id="4" name="spool" color="blue" shape="cylinder" x="0.31" y="-0.11" z="0.66" size="0.06"/>
  <object id="5" name="spool" color="red" shape="cylinder" x="0.31" y="-0.22" z="0.66" size="0.06"/>
  <object id="6" name="button" color="yellow" shape="cylinder" x="0.47" y="0.15" z="0.64" size="0.05"/>
  <object id="7" name="button" color="yellow" shape="cylinder" x="0.47" y="0.02" z="0.63" size="0.03"/>
  <object id="8" name="thimble" color="grey" shape="cylinder" x="0.47" y="-0.12" z="0.64" size="0.04"/>
  <object id="9" name="basket" color="brown" shape="box" x="0.40" y="0.50" z="0.65" size="0.26"/>
  <object id="10" name="box" color="green" shape="box" x="0.40" y="-0.50" z="0.65" size="0.26"/>
  <object id="11" name="bowl" color="white" shape="cylinder" x="0.78" y="0.00" z="0.65" size="0.28"/>
  <object id="12" name="spool" color="red" shape="cylinder" x="0.78" y="0.03" z="0.66" size="0.06"/>
</semantic_map>
"""
BASKET, BOX, BOWL = 9, 10, 11


@pytest.fixture(scope="module")
def sewing() -> SemanticMap:
    return parse_map(_SEWING)


@pytest.mark.parametrize("asked", ["how many laundry bags are there?", "how many bins are there"])
def test_a_how_many_question_counts_the_container_word_it_says(
    session_en: SessionFactory, sewing: SemanticMap, asked: str
) -> None:
    (reply,) = talk(session_en, asked, scene=sewing)
    assert reply.act == "inform", reply.text
    assert reply.answer == {"count": 0}, reply.text
    assert "no " in reply.text and "basket" not in reply.text, reply.text


def test_a_how_many_question_about_a_container_there_counts_it(
    session_en: SessionFactory, sewing: SemanticMap
) -> None:
    (reply,) = talk(session_en, "how many boxes are there?", scene=sewing)
    assert reply.act == "inform" and reply.answer == {"count": 1}, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put the thimble in the box, and the big button, and the white spool too", {8, 6, 2}),
        ("put the thimble in the box, and the blue spool", {8, 4}),
        ("move the blue spool into the box, and the white one too", {4, 2}),
        ("the thimble into the box, and the small button too, everything into the box", {8, 7}),
    ],
)
def test_objects_listed_after_and_join_the_command_before(
    session_en: SessionFactory, sewing: SemanticMap, say: str, moved: set[int]
) -> None:
    (reply,) = talk(session_en, say, scene=sewing)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {BOX}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        # the spool first said is on the left; the blue one is not: its place goes too
        ("put the spool on the left into the basket, oh wait, the blue spool, sorry", {4}),
        ("move the red spool on the left to the basket - I mean the blue spool", {4}),
        ("put the button on the right in the basket, no wait, the big button", {6}),
        # no noun said again: the place alone is restated, the rest of the phrase stands
        ("put the big button on the right, sorry, on the left, in the basket", {6}),
    ],
)
def test_a_repair_saying_the_noun_again_replaces_the_whole_phrase(
    session_en: SessionFactory, sewing: SemanticMap, say: str, moved: set[int]
) -> None:
    (reply,) = talk(session_en, say, scene=sewing)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {BASKET}), reply.text


@pytest.mark.parametrize(
    ("first", "answer"),
    [
        ("put the green spool in the box", "no green? a red one then"),
        ("put the green spool in the box", "ok, a red one"),
        ("put the spool in the box", "a red one"),
    ],
)
def test_a_one_with_a_is_any_one_that_fits(
    session_en: SessionFactory, sewing: SemanticMap, first: str, answer: str
) -> None:
    asked, reply = talk(session_en, first, answer, scene=sewing)
    assert asked.act in ("ask", "mismatch"), asked.text
    assert reply.act == "confirm", reply.text
    (moved,), to = moves(reply)
    assert moved in {1, 3, 5} and to == {BOX}, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "I'd like the thimble put away.",
        "I want the grey thimble set aside",
        "we need the thimble put away",
    ],
)
def test_a_wish_with_a_participle_is_a_request(
    session_en: SessionFactory, sewing: SemanticMap, say: str
) -> None:
    """ "I'd like X put away": X is what to move; "put" is the participle, no noun to say
    back; where it goes is asked."""
    (reply,) = talk(session_en, say, scene=sewing)
    assert reply.act == "ask", reply.text
    assert reply.slots == ("Des_name", "Des_location"), reply.text


def test_a_wish_with_a_participle_and_a_destination_is_complete(
    session_en: SessionFactory, sewing: SemanticMap
) -> None:
    (reply,) = talk(session_en, "I'd like the big button put in the basket", scene=sewing)
    assert reply.act == "confirm" and moves(reply) == ({6}, {BASKET}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("put the red spool on the far right in the", {5}),
        ("Put the red spool at the far left into the", {1}),
    ],
)
def test_a_destination_broken_off_leaves_the_place_to_the_object(
    session_en: SessionFactory, sewing: SemanticMap, say: str, moved: set[int]
) -> None:
    asked, reply = talk(session_en, say, "the basket", scene=sewing)
    assert asked.act == "ask" and asked.slots == ("Des_name", "Des_location"), asked.text
    assert reply.act == "confirm" and moves(reply) == (moved, {BASKET}), reply.text


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("spools into the box", "two, the ones at each end"), {1, 5}),
        (("spools into the box", "just the ones at both ends"), {1, 5}),
        (("put the red spools at both ends in the box",), {1, 5}),
        (("move the spools on the two ends to the box",), {1, 5}),
    ],
)
def test_the_ones_at_each_end_are_the_first_and_the_last(
    session_en: SessionFactory, sewing: SemanticMap, lines: tuple[str, ...], moved: set[int]
) -> None:
    *_, reply = talk(session_en, *lines, scene=sewing)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {BOX}), reply.text
    assert "at each end" in reply.text, reply.text


def test_a_question_about_each_end_of_a_row_names_its_two_ends(
    session_en: SessionFactory, sewing: SemanticMap
) -> None:
    (reply,) = talk(session_en, "what is at each end of the back row?", scene=sewing)
    assert reply.act == "inform", reply.text
    assert "button" in reply.text and "thimble" in reply.text, reply.text
    assert "small" not in reply.text, reply.text  # the small button stands between them


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("put the spool in the box", "the red one, third from the left"), {3}),
        (("put the red spool, third from the left, in the box",), {3}),
        (("put the third red spool from the left in the box",), {5}),
        (("put the spool in the box", "the third red one from the left"), {5}),
    ],
)
def test_a_rank_said_apart_counts_along_the_row_of_its_kind(
    session_en: SessionFactory, sewing: SemanticMap, lines: tuple[str, ...], moved: set[int]
) -> None:
    *_, reply = talk(session_en, *lines, scene=sewing)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {BOX}), reply.text
