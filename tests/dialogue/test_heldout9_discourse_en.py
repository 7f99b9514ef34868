"""English discourse kinds heldout9 showed (issue 9 §1), each with sentences of our own on a
desk of our own.

A request put as a question and followed by an afterthought ("could you put it in the far
tray? the one at the back") is no echo of the robot's words: the afterthought adds to it. A
self-repair marker said after a pause counts with a filler between ("the blue mug, oh no, the
red mug"). While the parts of one request ("the eraser and the notebook") are discussed, "both"
or "the two" in the answer counts those parts, it asks for no more of the first one, and the
robot asks where to put *them*. Told there are not enough, or asked how many, a phrase in the
singular ("the one on the table", "the red one then") answers the number: one. A place said
with "is" ("that one's in the bin") says where a thing is, never where to put it; a "one" with a
colour no noun said can have ("the red one" after "the bin") stands for none of them.
"""

from __future__ import annotations

import pytest

from sortbot.dialogue.session import Session
from sortbot.language.base import Language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A desk: 1 red mug, 2 blue mug, 3 black stapler (front row, left to right); 4 blue pen, 5
#: red pen, 6 white eraser (middle row); 7 green notebook (back); two green trays on the right,
#: one at the front (8) and one at the back (9); a grey bin on the left (10) with a red pen in
#: it (11).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="red" shape="cylinder" x="0.30" y="0.22" z="0.67" size="0.10"/>
  <object id="2" name="mug" color="blue" shape="cylinder" x="0.30" y="0.02" z="0.67" size="0.10"/>
  <object id="3" name="stapler" color="black" shape="box" x="0.30" y="-0.18" z="0.66" size="0.12"/>
  <object id="4" name="pen" color="blue" shape="cylinder" x="0.50" y="0.25" z="0.63" size="0.14"/>
  <object id="5" name="pen" color="red" shape="cylinder" x="0.50" y="0.05" z="0.63" size="0.14"/>
  <object id="6" name="eraser" color="white" shape="box" x="0.50" y="-0.15" z="0.63" size="0.05"/>
  <object id="7" name="notebook" color="green" shape="box" x="0.65" y="0.10" z="0.64" size="0.20"/>
  <object id="8" name="tray" color="green" shape="box" x="0.35" y="-0.55" z="0.65" size="0.26"/>
  <object id="9" name="tray" color="green" shape="box" x="0.75" y="-0.50" z="0.65" size="0.26"/>
  <object id="10" name="bin" color="grey" shape="cylinder" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="11" name="pen" color="red" shape="cylinder" x="0.46" y="0.56" z="0.66" size="0.14"/>
</semantic_map>
"""
FRONT_TRAY, BACK_TRAY, BIN = 8, 9, 10


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


# -- a request put as a question, then an afterthought ----------------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("the red mug, would you put it in the far tray? the one at the back.", {1}, BACK_TRAY),
        ("could you move the stapler onto the tray? the front one please", {3}, FRONT_TRAY),
        ("can you put the eraser in a tray? the one in front.", {6}, FRONT_TRAY),
    ],
)
def test_afterthought_after_a_request_put_as_a_question(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, to)


def test_an_echo_question_still_gives_way_to_what_follows(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "No basket? then the bin": the echo is no request, the substitute is."""
    replies = talk(
        session_en, "put the stapler in the basket", "no basket? then the bin", scene=desk
    )
    assert replies[0].act == "mismatch", replies[0].text
    confirmed(replies, {3}, BIN)


# -- a self-repair after a pause and a filler ---------------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("grab the blue mug, oh no, the red mug, and put it in the bin", {1}),
        ("the eraser, um, no, the stapler, into the bin", {3}),
        ("put the notebook, er, wait, the eraser in the bin", {6}),
    ],
)
def test_self_repair_with_a_filler(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, BIN)


def test_repair_without_a_pause_is_no_repair(session_en: SessionFactory, desk: SemanticMap) -> None:
    """ "No" with no pause before it (after a filler or not) repairs nothing: "put the red mug
    in the bin, no" has nothing after it to restate the mug."""
    (reply,) = talk(session_en, "put the red mug in the bin oh no", scene=desk)
    assert reply.intention is None or set(reply.intention.objects) == {1}, reply.text


# -- "both" counts the parts of one request -----------------------------------------------------
@pytest.mark.parametrize(
    "answer",
    ["both of them into the bin", "both in the bin", "put the two of them in the bin",
     "all of them into the bin"],
)  # fmt: skip
def test_both_counts_the_parts_named(
    session_en: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    replies = talk(session_en, "the eraser and the notebook", answer, scene=desk)
    assert replies[0].text.endswith("put them?"), replies[0].text
    confirmed(replies, {6, 7}, BIN)


def test_more_than_the_parts_is_still_a_number(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """Three, after two things were named, is no count of them: it is said back as a change."""
    replies = talk(session_en, "the eraser and the notebook", "three into the bin", scene=desk)
    assert replies[-1].act != "confirm", replies[-1].text


def test_one_thing_is_put_as_it(session_en: SessionFactory, desk: SemanticMap) -> None:
    (reply,) = talk(session_en, "the eraser please", scene=desk)
    assert "it?" in reply.text, reply.text


# -- a singular phrase answers "how many?" ------------------------------------------------------
@pytest.mark.parametrize(
    "answer", ["the one on the table", "ok, the one on the table then", "fine, the red one"]
)
def test_the_one_answers_not_enough(
    session_en: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    """Two red pens asked for, one on the desk and one in the bin: "the one on the table"."""
    replies = talk(session_en, "put two red pens in the front tray", answer, scene=desk)
    assert replies[0].act == "mismatch" and replies[0].slots == ("Obj_qty",), replies[0].text
    confirmed(replies, {5}, FRONT_TRAY)


def test_the_ones_is_no_number(session_en: SessionFactory, desk: SemanticMap) -> None:
    """ "The ones on the table" is still several: no number of one is made of it."""
    replies = talk(session_en, "put two red pens in the front tray", "the ones on the table",
                   scene=desk)  # fmt: skip
    assert replies[-1].act != "confirm", replies[-1].text


# -- "that one's in the bin": where a thing is, never where it goes ----------------------------
@pytest.mark.parametrize(
    "answer",
    [
        "sorry, that one's in the bin. the blue mug then",
        "oh it is in the bin. ok the blue one then",
        "right, it's in the bin, so the blue mug",
    ],
)
def test_a_place_said_with_is_is_no_destination(
    session_en: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    replies = talk(session_en, "put the black mug in the front tray", answer, scene=desk)
    assert replies[0].act == "mismatch", replies[0].text
    confirmed(replies, {2}, FRONT_TRAY)


def test_what_is_in_a_container_is_taken_from_there(english: Language, desk: SemanticMap) -> None:
    """ "The red pen is in the bin" says where that pen is; "it should be in the bin" (no
    finite "is") still says where it goes."""
    vocab = Session(desk, english, CaseBase.load(english)).vocab
    stated = english.parse("the red pen is in the bin", vocab)
    assert stated.dest.empty and stated.obj.within is not None, stated
    assert stated.obj.within.name == "bin" and stated.obj.color == "red"
    meant = english.parse("it should be in the bin", vocab)
    assert meant.dest.name == "bin", meant


# -- "X, not Y": what the second phrase names is left out of the first --------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("the mugs, not the blue one, into the bin", {1}, BIN),
        ("put the pens in the back tray, not the red one", {4}, BACK_TRAY),
        # a nameless phrase that leaves out one of the containers named is about them
        ("put the mugs in a tray, not the back one", {1, 2}, FRONT_TRAY),
        ("put the mugs in the front tray, not in the back tray", {1, 2}, FRONT_TRAY),
    ],
)
def test_not_after_a_phrase_leaves_out(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, to)


def test_not_after_a_bare_plural(session_en: SessionFactory, desk: SemanticMap) -> None:
    """ "Mugs, not the one on the left": the one on the right, then where it goes."""
    replies = talk(session_en, "mugs, not the one on the left", "the bin", scene=desk)
    confirmed(replies, {2}, BIN)


# -- a where-question the user answers at once ----------------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("the stapler, where should it go... the bin.", {3}, BIN),
        ("the green notebook, hmm, where does it belong? in the back tray", {7}, BACK_TRAY),
        ("the eraser - where shall I put it? the front tray", {6}, FRONT_TRAY),
    ],
)
def test_a_question_answered_at_once_is_a_request(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, to)


def test_a_where_question_is_still_a_question(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "Where is the stapler? in the bin?" asks where it is (no placing verb): it is answered."""
    (reply,) = talk(session_en, "where is the stapler? on the left?", scene=desk)
    assert reply.act == "inform" and reply.answer == {"objects": [3]}, reply.text


# -- "in there, the grey one": the container pointed at ---------------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("put the stapler in there, the grey one", {3}, BIN),
        ("the eraser goes in there, the green one at the back.", {6}, BACK_TRAY),
    ],
)
def test_the_one_after_there_is_the_container(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, to)


def test_the_one_after_there_that_fits_the_object_is_the_object(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "Put the mugs in there, the blue one": a blue mug (no blue container): where is asked."""
    (reply,) = talk(session_en, "put the mugs in there, the blue one", scene=desk)
    assert reply.act == "ask" and reply.slots[0].startswith("Des"), reply.text


# -- "whatever's on the far left": the thing there, no choice left to the robot ----------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("whatever's on the far left of the front row goes in the bin", {1}, BIN),
        ("Whatever is at the back goes into the front tray.", {7}, FRONT_TRAY),
    ],
)
def test_whatever_is_there_is_the_object(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, to)


def test_whatever_alone_is_still_a_free_choice(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "Which tray?" - "whatever": the robot picks one."""
    replies = talk(session_en, "put the stapler in a tray", "whatever", scene=desk)
    assert replies[-1].act == "confirm", replies[-1].text


def test_the_confirmation_says_where_the_object_is_taken_from(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """The red pen in the bin, not the one on the desk: the confirmation says "from the bin"."""
    (reply,) = talk(
        session_en, "take the red pen from the bin and put it in the front tray", scene=desk
    )
    assert reply.intention is not None and reply.intention.objects == (11,), reply.text
    assert "red pen from the bin" in reply.text, reply.text
    (table,) = talk(session_en, "put the blue pen in the front tray", scene=desk)
    assert " from " not in table.text, table.text
