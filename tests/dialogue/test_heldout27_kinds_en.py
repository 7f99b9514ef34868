"""English kinds heldout27 showed (issue 9 §1): tired night-shift workers and tourists, terse,
typo'd, questions before the request, on a café counter of our own.

- "mugs into the tray" - "how many?" - "two": a number alone, answering how many of a kind
  said with no number and no article, is as indefinite as "a mug": any two mugs will do, and
  the robot says which it took. A word for several kinds ("blue stuff") still asks which.
- "any scones left? put the leftmost one in the box", "do you have a lemon? put it in the
  box": a question whether the table has a thing, then a request whose object names no thing,
  is a request for the thing asked about.
- "blue stuff, not the napkin": a word for several kinds before ", not" names several, so
  what follows is left out of them (it had been taken as the one thing wanted).
- "the small silver spoon, no, the silver one": a self-repair that says again only part of
  what was said, unchanged, withdraws the rest ("small"): two silver spoons, which one?
- "tray, put the lemon there": a container said first, then "there" alone, is the destination.
- Chat spelling and slips: "n" is "and", "r" is "are"; an adverb of the word lists
  mistyped ("whereever", "anywere") is that adverb, not a word said back.
- "how many robots are there?": toy robots, none here (the robot calls itself no object only
  when addressed: "robot, how many spoons are there?").
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row, left to right: mugs red 1, blue 2, red 3, white 4; row 2: spoons big silver 5,
#: small silver 6, small blue 7, a blue napkin 8; row 3: scones 9, 10 (brown), a yellow lemon
#: 11. A black tray front left 12, a white box back right 13.
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="red" shape="cylinder" x="0.30" y="0.24" z="0.67" size="0.09"/>
  <object id="2" name="mug" color="blue" shape="cylinder" x="0.30" y="0.08" z="0.67" size="0.09"/>
  <object id="3" name="mug" color="red" shape="cylinder" x="0.30" y="-0.08" z="0.67" size="0.09"/>
  <object id="4" name="mug" color="white" shape="cylinder" x="0.30" y="-0.24" z="0.67" size="0.09"/>
  <object id="5" name="spoon" color="silver" shape="box" x="0.45" y="0.20" z="0.63" size="0.18"/>
  <object id="6" name="spoon" color="silver" shape="box" x="0.45" y="0.05" z="0.63" size="0.11"/>
  <object id="7" name="spoon" color="blue" shape="box" x="0.45" y="-0.10" z="0.63" size="0.11"/>
  <object id="8" name="napkin" color="blue" shape="box" x="0.45" y="-0.25" z="0.63" size="0.12"/>
  <object id="9" name="scone" color="brown" shape="sphere" x="0.60" y="0.15" z="0.66" size="0.08"/>
  <object id="10" name="scone" color="brown" shape="sphere" x="0.60" y="0.00" z="0.66" size="0.08"/>
  <object id="11" name="lemon" color="yellow" shape="sphere" x="0.60" y="-0.15" z="0.66" size="0.07"/>
  <object id="12" name="tray" color="black" shape="box" x="0.35" y="0.52" z="0.65" size="0.26"/>
  <object id="13" name="box" color="white" shape="box" x="0.78" y="-0.45" z="0.65" size="0.26"/>
</semantic_map>
"""
TRAY, BOX = 12, 13


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "count", "kind"),
    [
        ("mugs into the tray", "two", {1, 2, 3, 4}),
        ("spoons in the tray pls", "two", {5, 6, 7}),
        ("mugs to the tray", "just one", {1, 2, 3, 4}),
    ],
)
def test_a_count_answering_how_many_of_a_kind_takes_any(
    session_en: SessionFactory, counter: SemanticMap, say: str, count: str, kind: set[int]
) -> None:
    asked, proposal = talk(session_en, say, count, scene=counter)
    assert asked.act == "ask" and asked.slots == ("Obj_qty",), asked.text
    assert proposal.act == "confirm", proposal.text
    objects, to = moves(proposal)
    n = 1 if count == "just one" else 2
    assert len(objects) == n and objects <= kind and to == {TRAY}, proposal.text
    assert "I'll take" in proposal.text  # it says which it chose


def test_a_count_of_several_kinds_still_asks_which(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    """ "blue stuff" is a mug, a spoon or a napkin: which two is the user's to say."""
    _, which = talk(session_en, "blue stuff into the tray", "two", scene=counter)
    assert which.act == "mismatch", which.text


def test_the_definite_plural_then_a_count_still_asks_which(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    """ "the mugs" are all of them; "two" then leaves which two open."""
    replies = talk(session_en, "the mugs into the tray", "two", scene=counter)
    assert replies[-1].act == "mismatch", [r.text for r in replies]


def test_a_count_for_one_of_several_commands_still_asks_which(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    """ "mugs and the lemon": a "no" to the plan calls both off, so the robot does not choose
    the mugs on its own."""
    replies = talk(session_en, "mugs and the lemon into the tray", "two", scene=counter)
    assert replies[0].slots == ("Obj_qty",), replies[0].text
    assert replies[-1].act == "mismatch", [r.text for r in replies]


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("any scones left? put the leftmost one in the box", 9, BOX),
        ("do you have a lemon? put it in the box", 11, BOX),
        ("got a napkin? it goes in the tray", 8, TRAY),
    ],
)
def test_a_question_what_is_there_then_a_request_for_it(
    session_en: SessionFactory, counter: SemanticMap, say: str, meant: int, to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=counter)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({meant}, {to}), proposal.text


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("tray at the front, put the lemon there", {11}, TRAY),
        ("the white box, put the napkin there", {8}, BOX),
        ("the lemon n the napkin in the box pls", {8, 11}, BOX),
    ],
)
def test_terse_requests_are_read_whole(
    session_en: SessionFactory, counter: SemanticMap, say: str, meant: set[int], to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=counter)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {to}), proposal.text


@pytest.mark.parametrize("said", ["the lemon, whereever", "the lemon, anywere"])
def test_a_mistyped_adverb_is_no_word_said_back(
    session_en: SessionFactory, counter: SemanticMap, said: str
) -> None:
    (reply,) = talk(session_en, said, scene=counter)
    assert reply.act == "ask" and "Des_name" in reply.slots, reply.text


def test_robots_asked_about_are_things(session_en: SessionFactory, counter: SemanticMap) -> None:
    (reply,) = talk(session_en, "how many robots are there", scene=counter)
    assert reply.act == "inform" and reply.answer == {"count": 0}, reply.text
    (reply,) = talk(session_en, "robot, how many spoons are there?", scene=counter)
    assert reply.act == "inform" and reply.answer == {"count": 3}, reply.text


def test_a_word_for_several_kinds_then_not_leaves_out(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    proposal, done = talk(
        session_en, "blue stuff, not the napkin, into the tray", "yes", scene=counter
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({2, 7}, {TRAY}), proposal.text


def test_a_repair_saying_again_part_withdraws_the_rest(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    (which,) = talk(
        session_en, "put the small silver spoon, no, the silver one in the tray", scene=counter
    )
    assert which.act == "mismatch", which.text
    (big,) = talk(
        session_en, "put the small silver spoon, no, the big one in the tray", scene=counter
    )
    assert big.act == "confirm" and moves(big) == ({5}, {TRAY}), big.text


def test_just_one_answering_how_many_takes_any_but_asks_within_a_plan(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    _, one = talk(session_en, "mugs into the tray", "just one", scene=counter)
    assert one.act == "confirm" and "I'll take" in one.text, one.text
    replies = talk(session_en, "mugs and the lemon into the tray", "just one", scene=counter)
    assert replies[-1].act == "mismatch", [r.text for r in replies]
