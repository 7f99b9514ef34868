"""English kinds heldout29 and heldout30 showed (issue 9): learners and impatient experts.

- "Right" before a relation only stresses it ("the cup right behind the blue one", "right in
  front of"): it is no side of the table; after an article it still is ("the one on the right
  behind the box").
- "More" before a place word is its comparative, as learners say it ("the mug more close to
  you" = closer); not before a size ("more small ones" are others).
- A sentence after the command that leaves a thing where it is ("…. Leave the blue ones.",
  "the blue ones can stay where they are") is what the command leaves out; said again after
  "except the blue ones", it changes nothing.
- "And also" between two things joins them as "and" does; a bare noun said with a bare
  destination ("cup to box": the articles dropped) is one thing.
- A remark beside a request ("hang on, I'm writing.", "quick one:", "I wonder,", "I'm all
  right, thank you.", "my back isn't what it was, so …", "It always goes in a box.") is no
  part of it, also when the request has no verb
  ("the red mug, box").
- A put verb right after its object, as learners order it ("red mug put there"), is the verb.
- A size left out leaves out only what is known to be of it: the one jar is neither big nor
  small ("the jar that isn't heavy").
- Said before the answer to a complaint, a remark closed by a tag ("Black? Oh, it's white, is
  it — the white box, then") or a question that only asks again what the table lacks ("is
  there no yellow one? Then …") is no part of it; a doubt settled between dashes ("— or is
  it red? No, no, it's blue —", "— oh, it's red, isn't it —") is a self-repair.
- A rejected phrase said after the thing it contrasts with ("the blue cup, not the big one")
  leaves that one out of the thing's kind; it is no correction withdrawing a word.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a column of three mugs at y 0.30, front to back: red 1, blue 2, blue 3 (3 big); a row of
#: two cups at x 0.40, as far forward as each other: green 4 on the left (the nearer to the
#: robot's base), green 5 on the right; one white jar (6); a box (10) at the front right, a
#: bucket (11) at the back right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="red" shape="cylinder" x="0.30" y="0.30" z="0.66" size="0.08"/>
  <object id="2" name="mug" color="blue" shape="cylinder" x="0.45" y="0.30" z="0.66" size="0.08"/>
  <object id="3" name="mug" color="blue" shape="cylinder" x="0.60" y="0.30" z="0.66" size="0.12"/>
  <object id="4" name="cup" color="green" shape="cylinder" x="0.40" y="0.05" z="0.66" size="0.07"/>
  <object id="5" name="cup" color="green" shape="cylinder" x="0.40" y="-0.15" z="0.66" size="0.07"/>
  <object id="6" name="jar" color="white" shape="cylinder" x="0.60" y="-0.10" z="0.66" size="0.10"/>
  <object id="10" name="box" color="white" shape="box" x="0.35" y="-0.50" z="0.65" size="0.24"/>
  <object id="11" name="bucket" color="grey" shape="cylinder" x="0.80" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""
BOX, BUCKET = 10, 11


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the mug right behind the red one, into the box", {2}),
        ("the mug right behind the small blue one into the box", {3}),
    ],
)
def test_right_before_a_relation_only_stresses_it(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    reply = talk(session_en, say, scene=desk)[-1]
    assert reply.act == "confirm", reply.text
    assert moves(reply)[0] == moved, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the cup more close to you, of the two, put in box", {4}),
        ("green cup more near to you put in bucket", {4}),
    ],
)
def test_more_and_a_place_word_is_its_comparative(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    (reply,) = talk(session_en, say, scene=desk)
    assert reply.act == "confirm", reply.text
    assert moves(reply)[0] == moved, reply.text


def test_more_and_a_size_word_is_no_comparative(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put more small ones in the box", scene=desk)
    assert reply.act != "confirm", reply.text


@pytest.mark.parametrize(
    "say",
    [
        "box: the blue mug, not the big one",
        "put the blue mug in the box, not the big one",
        "the blue mug, not the big mug, into the box",
    ],
)
def test_a_rejected_phrase_after_its_thing_leaves_one_of_its_kind_out(
    session_en: SessionFactory, desk: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=desk)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {BOX}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "put all the mugs in the box. Leave the blue ones.",
        "put all the mugs in the box, the blue ones can stay",
        "Could you put all the mugs into the box, please? The blue ones can stay where they are.",
        "put all the mugs except the blue ones in the box. The blue ones can stay where they are.",
        "put all the mugs except the blue ones in the box. Leave the blue mugs.",
    ],
)
def test_a_thing_left_where_it_is_after_the_command_is_left_out(
    session_en: SessionFactory, desk: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=desk)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1}, {BOX}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "the red mug and also the small blue mug into box",
        "the red mug, and also the small blue mug into the box",
        "the red mug and then the small blue mug into the box",
    ],
)
def test_and_also_between_two_things_joins_them(
    session_en: SessionFactory, desk: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=desk)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1, 2}, {BOX}), reply.text


def test_a_bare_noun_said_with_a_bare_destination_is_one(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    first, second = talk(session_en, "cup to box", "the left one", scene=desk)
    assert first.act == "mismatch" and first.slots, first.text  # which one, not how many
    assert "how many" not in first.text.lower(), first.text
    assert second.act == "confirm", second.text
    assert moves(second) == ({4}, {BOX}), second.text


def test_a_bare_noun_said_with_a_destination_of_its_own_article_is_asked_about(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    (reply,) = talk(session_en, "cup to the box", scene=desk)
    assert reply.act == "ask" and reply.slots == ("Obj_qty",), reply.text


@pytest.mark.parametrize(
    ("say", "act"),
    [
        ("hang on, I'm writing. the red mug, box", "confirm"),
        ("hang on a sec, I'm on the phone. put the red mug in the box", "confirm"),
        ("My back isn't what it was, so could you put the red mug in the box?", "confirm"),
        ("quick one: how many mugs are on the table?", "inform"),
        ("Would you put the red mug in the box, please? It always goes in a box.", "confirm"),
        ("I wonder, would you mind — I'd like the red mug in the box, please.", "confirm"),
    ],
)
def test_a_remark_beside_the_request_is_no_part_of_it(
    session_en: SessionFactory, desk: SemanticMap, say: str, act: str
) -> None:
    (reply,) = talk(session_en, say, scene=desk)
    assert reply.act == act, reply.text
    if act == "confirm":
        assert moves(reply) == ({1}, {BOX}), reply.text
    else:
        assert "three" in reply.text, reply.text


def test_all_right_said_of_oneself_is_no_quantity_and_no_side(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    (reply,) = talk(
        session_en, "I'm all right, thank you. How many cups are there on the table?", scene=desk
    )
    assert reply.act == "inform", reply.text
    assert "two" in reply.text, reply.text


def test_a_size_left_out_keeps_the_one_thing_of_its_kind(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the jar that isn't heavy in the box", scene=desk)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({6}, {BOX}), reply.text


def test_a_tagged_remark_before_the_answer_to_a_complaint_is_no_part_of_it(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    first, second = talk(
        session_en,
        "could you put the red mug in the black box, please?",
        "Black? Oh, it's white, is it — the white box, then.",
        scene=desk,
    )
    assert first.act == "mismatch", first.text
    assert second.act == "confirm", second.text
    assert moves(second) == ({1}, {BOX}), second.text


def test_a_question_that_echoes_the_complaint_asks_nothing_new(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    first, second = talk(
        session_en,
        "put the yellow mug in the box",
        "Oh, is there no yellow one? Then it must be the red mug, I'm sorry.",
        scene=desk,
    )
    assert first.act == "mismatch", first.text
    assert second.act == "confirm", second.text
    assert moves(second) == ({1}, {BOX}), second.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the small blue mug — oh, or is it red? No, no, it's blue — put it in the box", {2}),
        ("could you put the green mug — oh, it's red, isn't it — into the box?", {1}),
    ],
)
def test_a_doubt_settled_in_mid_sentence_is_a_self_repair(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    (reply,) = talk(session_en, say, scene=desk)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {BOX}), reply.text


@pytest.mark.parametrize("say", ["red mug put there", "red mug put... eh... put there"])
def test_a_put_verb_after_its_object_is_the_verb(
    session_en: SessionFactory, desk: SemanticMap, say: str
) -> None:
    first, second = talk(session_en, say, "in the box", scene=desk)
    assert first.act == "ask" and first.slots and "Des_name" in first.slots, first.text
    assert second.act == "confirm", second.text
    assert moves(second) == ({1}, {BOX}), second.text
