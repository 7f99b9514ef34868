"""Request frames (issue 9; outside testers keep finding new ways of asking): a question, a
suggestion or a wish around a plain request asks for the same thing ("Might the brown biscuit
go somewhere?", "Would it be possible for … to go in …?", "What if … went into …?", "What
about putting …?", "…, no rush.", "…, that would be great."). Before, these were said back
as a condition, read as a question about the box, or not read at all. A real condition and
a negation still are not acted on."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: biscuits brown 1 and orange 2, a small green stove 3, a big silver stove 4, a green
#: teapot 5; a basket 6 (holding a red cup 8), a box 7
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="biscuit" color="brown" shape="box" x="0.35" y="0.20" z="0.65" size="0.06"/>
  <object id="2" name="biscuit" color="orange" shape="box" x="0.35" y="0.05" z="0.65" size="0.06"/>
  <object id="3" name="stove" color="green" shape="box" x="0.50" y="0.15" z="0.67" size="0.09"/>
  <object id="4" name="stove" color="silver" shape="box" x="0.50" y="-0.05" z="0.70" size="0.18"/>
  <object id="5" name="teapot" color="green" shape="sphere" x="0.60" y="-0.20" z="0.68" size="0.12"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.70" y="-0.45" z="0.65" size="0.26"/>
  <object id="7" name="box" color="white" shape="box" x="0.70" y="0.45" z="0.65" size="0.26"/>
  <object id="8" name="cup" color="red" shape="cylinder" x="0.70" y="-0.45" z="0.66" size="0.08"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("Would it be possible for the orange biscuit to go in the basket?", 2, 6),
        ("Is it possible for the orange biscuit to go into the box?", 2, 7),
        ("Is there any chance you could move the orange biscuit to the basket?", 2, 6),
        ("What if the orange biscuit went into the box?", 2, 7),
        ("What if we put the brown biscuit in the basket?", 1, 6),
        ("I'd prefer it if the orange biscuit went in the basket.", 2, 6),
        ("What about putting the brown biscuit into the box?", 1, 7),
        ("How about putting the green stove in the basket?", 3, 6),
        ("Put the orange biscuit in the basket, no rush.", 2, 6),
        ("If possible, could the brown biscuit go into the box, no hurry?", 1, 7),
        ("Put the green stove in the box, take your time.", 3, 7),
        ("If you could put the green stove in the basket, that would be great.", 3, 6),
        ("If you could put the orange biscuit in the box, that'd be lovely.", 2, 7),
    ],
)
def test_a_framed_request_is_the_request(
    session_en: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    (reply,) = talk(session_en, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "Might the orange biscuit go somewhere?",
        "Could the orange biscuit go somewhere?",
        "Can the orange biscuit go away?",
    ],
)
def test_a_framed_request_with_no_place_asks_where(
    session_en: SessionFactory, counter: SemanticMap, say: str
) -> None:
    asked, done = talk(session_en, say, "the box", scene=counter)
    assert asked.act == "ask" and "Des_name" in asked.slots, asked.text
    assert done.act == "confirm" and moves(done) == ({2}, {7}), done.text


@pytest.mark.parametrize(
    "say",
    [
        "What if I put the orange biscuit in the basket myself?",
        "Put the orange biscuit in the basket if the teapot is empty.",
        "If the basket is empty, put the orange biscuit in it.",
        "What if the orange biscuit is in the basket?",
        "What if the basket is full?",
        "What if it is in the box?",
    ],
)
def test_a_real_condition_is_still_said_back(
    session_en: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=counter)
    assert not reply.intentions and "'if'" in reply.text.lower(), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "The orange biscuit shouldn't go in the basket, no rush.",
        "I'd rather the orange biscuit didn't go in the basket.",
        "What about not putting the orange biscuit in the basket?",
    ],
)
def test_a_negated_frame_moves_nothing_there(
    session_en: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=counter)
    assert 6 not in moves(reply)[1], reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("The orange biscuit goes somewhere on the right.", 2, 6),
        ("The green teapot should go on the left.", 5, 7),
        ("The big silver stove can go somewhere on the left.", 4, 7),
        ("The brown biscuit goes on the right, please.", 1, 6),
        ("The brown biscuit on the left goes on the right.", 1, 6),
    ],
)
def test_a_place_after_a_placing_verb_is_where_it_goes(
    session_en: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    """ "The X goes (somewhere) on the right": the thing is the verb's subject, the place
    after the verb is its destination, never where the thing is ("no X on the right")."""
    (reply,) = talk(session_en, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("Why not put the orange biscuit in the basket?", 2, 6),
        ("Why don't you put the green stove into the box?", 3, 7),
        ("Why don't we move the green teapot to the basket?", 5, 6),
        ("Won't you put the brown biscuit in the box, please?", 1, 7),
        ("Can't you put the orange biscuit in the basket?", 2, 6),
        ("Couldn't you move the big silver stove into the box?", 4, 7),
        ("Wouldn't it be better to put the green teapot in the box?", 5, 7),
        ("Don't you think the brown biscuit should go in the basket?", 1, 6),
        ("You couldn't put the green stove in the basket, could you?", 3, 6),
    ],
)
def test_a_negative_question_proposes_the_request(
    session_en: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    """ "Why not …?", "won't you …?", "you couldn't …, could you?": the negation is the
    question's, a polite push, not the request's (before: "Okay, I will not do that")."""
    (reply,) = talk(session_en, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "Why didn't you put the orange biscuit in the basket?",
        "You wouldn't put the orange biscuit in the basket, would you?",
        "You won't put the orange biscuit in the basket, will you?",
        "You couldn't put the orange biscuit in the basket.",
        "Let's not put the orange biscuit in the basket.",
        "Maybe don't put the orange biscuit in the basket.",
        "The orange biscuit doesn't belong in the basket.",
        "I don't want the orange biscuit in the basket.",
    ],
)
def test_a_negation_around_a_request_still_moves_nothing_there(
    session_en: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=counter)
    assert 6 not in moves(reply)[1], reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("Is it ok if the orange biscuit goes into the box?", 2, 7),
        ("Is it alright if the green teapot goes in the basket?", 5, 6),
        ("Would you mind if the brown biscuit went in the box?", 1, 7),
        ("Do you mind if we put the green stove in the basket?", 3, 6),
        ("Mind if the big silver stove goes in the box?", 4, 7),
        ("Would it be okay if you moved the orange biscuit to the basket?", 2, 6),
    ],
)
def test_asking_leave_for_a_move_is_the_request(
    session_en: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    """ "Is it ok if the X goes in Y?", "do you mind if we …?": asking leave for the move
    asks for it (before, the 'if' was said back)."""
    (reply,) = talk(session_en, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "Do you mind if I put the orange biscuit in the basket myself?",
        "Is it ok if the basket is full?",
        "Would you mind if the teapot is still in the box?",
    ],
)
def test_asking_leave_for_something_else_is_still_said_back(
    session_en: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=counter)
    assert not reply.intentions and "'if'" in reply.text.lower(), reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("The green teapot should be on the left.", 5, 7),
        ("The orange biscuit ought to be somewhere on the right.", 2, 6),
        ("I'd like the green stove to end up on the right.", 3, 6),
        ("The brown biscuit should end up on the left, please.", 1, 7),
        ("I'd like the biscuits to end up on the left.", None, 7),
    ],
)
def test_a_place_a_thing_is_to_end_in_is_where_it_goes(
    session_en: SessionFactory, counter: SemanticMap, say: str, thing: int | None, to: int
) -> None:
    """ "The X should be / end up on the left": the place of the state it is to end in is its
    destination (before, the place was the thing's and the robot asked where it goes)."""
    (reply,) = talk(session_en, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing} if thing else {1, 2}, {to}), reply.text


def test_a_thing_said_to_be_somewhere_is_still_where_it_is(
    session_en: SessionFactory, counter: SemanticMap
) -> None:
    """ "… is on the right" (a finite "be") still says where the thing is."""
    (reply,) = talk(session_en, "The big one is on the right, put it in the box.", scene=counter)
    assert moves(reply) == ({4}, {7}), reply.text
