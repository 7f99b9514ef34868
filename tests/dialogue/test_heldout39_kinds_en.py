"""English kinds heldout39 showed (issue 9): a distracted parent, whose sentences trail off
and start again, on a table of our own.

- "the yellow bin, put the red spool in the yellow bin": a container said on its own before
  a command that puts a thing into it again (or into "it") is the destination said first, not
  a thing to move.
- "the red tin, the paprika, put it in the green box": a vessel word the table has no such
  thing of, said right before a thing it can hold, is what that thing comes in (as "the
  paprika tin" is); a colour the thing cannot have keeps them apart.
- "the sponge, in the, in the... oh where", "the stapler, where's it go, er": a where-question
  the user asks of a thing just named, and leaves unanswered, asks where it is to go: the
  robot asks for the destination, it does not tell where the thing stands.
- "the headlamp next to the orange tray, put it somewhere": a landmark said of a thing before
  the verb that puts it tells the thing; it is no destination.
- "the right one, by the foil": a place said with a landmark is judged among things of the
  kind, as said without it; the one it picks must stand so to the landmark too.
- "in front of it, I mean": "it" after a relation is the landmark said before; "put it in
  the basket next to it" is the basket next to the thing put there.
- "oh, the other one's in the basket? just the one then": a statement said with a rise is a
  reason beside the answer, as "the other one's in the basket" is.
- "the tray, no basket, the tray": the phrase said again after "no" and a bare noun is
  meant; the noun between is denied.
- "the green caddy, not the one in the basket, that one goes on the tray": a "one" said with
  where it goes is a thing, never the container said before it.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row mugs white 1 / white 2 / white 3 / blue 4; row 2 red spool 5, red paprika 6;
#: row 3 yellow sponges 7 (left) and 15 (right), black stapler 8 by the green box, red stapler
#: 14; grey rag 9 behind sponge 15. Yellow bins front left 10 (holding a red spool 16) and
#: front right 11, a green box back right 12, an orange tray back left 13.
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="white" shape="cylinder" x="0.30" y="0.24" z="0.67" size="0.08"/>
  <object id="2" name="mug" color="white" shape="cylinder" x="0.30" y="0.08" z="0.67" size="0.08"/>
  <object id="3" name="mug" color="white" shape="cylinder" x="0.30" y="-0.08" z="0.67" size="0.08"/>
  <object id="4" name="mug" color="blue" shape="cylinder" x="0.30" y="-0.26" z="0.67" size="0.08"/>
  <object id="5" name="spool" color="red" shape="cylinder" x="0.46" y="0.28" z="0.66" size="0.06"/>
  <object id="6" name="paprika" color="red" shape="cylinder" x="0.46" y="0.00" z="0.66" size="0.07"/>
  <object id="7" name="sponge" color="yellow" shape="box" x="0.62" y="0.34" z="0.66" size="0.08"/>
  <object id="15" name="sponge" color="yellow" shape="box" x="0.62" y="0.15" z="0.66" size="0.08"/>
  <object id="8" name="stapler" color="black" shape="box" x="0.62" y="-0.20" z="0.66" size="0.10"/>
  <object id="14" name="stapler" color="red" shape="box" x="0.46" y="-0.22" z="0.66" size="0.10"/>
  <object id="9" name="rag" color="grey" shape="box" x="0.72" y="0.15" z="0.66" size="0.09"/>
  <object id="10" name="bin" color="yellow" shape="cylinder" x="0.34" y="0.52" z="0.65" size="0.24"/>
  <object id="11" name="bin" color="yellow" shape="cylinder" x="0.34" y="-0.52" z="0.65" size="0.24"/>
  <object id="12" name="box" color="green" shape="box" x="0.78" y="-0.40" z="0.65" size="0.24"/>
  <object id="13" name="tray" color="orange" shape="box" x="0.80" y="0.42" z="0.65" size="0.26"/>
  <object id="16" name="spool" color="red" shape="cylinder" x="0.34" y="0.52" z="0.66" size="0.06"/>
</semantic_map>
"""
LEFT_BIN, RIGHT_BIN, BOX, TRAY = 10, 11, 12, 13


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("lines", "meant", "to"),
    [
        (("the yellow bin, put the red spool in the yellow bin", "the left one"), {5}, LEFT_BIN),
        (("the green box, put the black stapler in it",), {8}, BOX),
        (("the left bin, put the paprika in the bin",), {6}, LEFT_BIN),
        (("the orange tray... put the rag in the orange tray",), {9}, TRAY),
    ],
)
def test_a_container_said_first_is_the_destination(
    session_en: SessionFactory,
    kitchen: SemanticMap,
    lines: tuple[str, ...],
    meant: set[int],
    to: int,
) -> None:
    *_, proposal, done = talk(session_en, *lines, "yes", scene=kitchen)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {to}), proposal.text


def test_a_vessel_said_before_a_thing_is_what_it_comes_in(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    proposal, done = talk(
        session_en, "the red tin, the paprika, put it in the green box", "yes", scene=kitchen
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({6}, {BOX}), proposal.text


def test_a_vessel_of_a_colour_the_thing_lacks_is_not_it(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    (reply,) = talk(session_en, "the blue tin, the paprika, put it in the green box", scene=kitchen)
    assert reply.act == "mismatch", reply.text
    assert "tin" in reply.text, reply.text


@pytest.mark.parametrize(
    ("say", "meant"),
    [
        ("the rag, in the, in the... oh where", {9}),
        ("the paprika, where's it go, er", {6}),
        ("the one behind the right sponge, where does it go?", {9}),
    ],
)
def test_wondering_where_a_thing_goes_leaves_its_destination_open(
    session_en: SessionFactory, kitchen: SemanticMap, say: str, meant: set[int]
) -> None:
    where, proposal, done = talk(session_en, say, "the orange tray", "yes", scene=kitchen)
    assert where.act == "ask", where.text
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {TRAY}), proposal.text


@pytest.mark.parametrize("say", ["where is the rag?", "the rag, where is it?"])
def test_asking_where_a_thing_stands_is_still_answered(
    session_en: SessionFactory, kitchen: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=kitchen)
    assert reply.act == "inform", reply.text


def test_a_landmark_before_the_verb_tells_the_thing(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    where, proposal, done = talk(
        session_en,
        "the stapler next to the green box, put it somewhere",
        "the orange tray",
        "yes",
        scene=kitchen,
    )
    assert where.act == "ask", where.text
    assert moves(done) == ({8}, {TRAY}), proposal.text


@pytest.mark.parametrize(
    "lines",
    [
        ("the right sponge by the rag into the green box",),
        ("the sponge next to the kettle, um", "the right one, by the rag", "the green box"),
    ],
)
def test_a_place_said_with_a_landmark_is_judged_among_its_kind(
    session_en: SessionFactory, kitchen: SemanticMap, lines: tuple[str, ...]
) -> None:
    *_, proposal, done = talk(session_en, *lines, "yes", scene=kitchen)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({15}, {BOX}), proposal.text


def test_it_after_a_relation_is_the_landmark_said_before(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    wrong, proposal, done = talk(
        session_en,
        "the white mug behind the spool, into the green box",
        "in front of it I mean, the white one in front",
        "yes",
        scene=kitchen,
    )
    assert wrong.act == "mismatch", wrong.text
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1}, {BOX}), proposal.text


def test_the_container_next_to_it_is_next_to_the_thing_put_there(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    proposal, done = talk(
        session_en, "the blue mug, put it in the bin next to it", "yes", scene=kitchen
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({4}, {RIGHT_BIN}), proposal.text


def test_a_statement_said_with_a_rise_is_a_reason(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    few, proposal, done = talk(
        session_en,
        "both red spools into the green box",
        "oh the other one's in the bin? just the one then",
        "yes",
        scene=kitchen,
    )
    assert few.act == "mismatch", few.text
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({5}, {BOX}), proposal.text


def test_the_phrase_said_again_after_no_and_a_noun_is_meant(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    missing, proposal, done = talk(
        session_en,
        "put the paprika in the basket",
        "the tray, no basket, the tray",
        "yes",
        scene=kitchen,
    )
    assert missing.act == "mismatch", missing.text
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({6}, {TRAY}), proposal.text


def test_a_one_said_with_where_it_goes_is_a_thing(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    proposal, done = talk(
        session_en,
        "the red spool on the table, not the one in the bin, that one goes on the tray",
        "yes",
        scene=kitchen,
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({5}, {TRAY}), proposal.text


def test_it_after_a_relation_is_the_landmark_said_before_in_the_same_breath(
    session_en: SessionFactory, kitchen: SemanticMap
) -> None:
    proposal, done = talk(
        session_en,
        "hang on... the one behind the right sponge. not the sponge, the thing behind it. "
        "green box.",
        "yes",
        scene=kitchen,
    )
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({9}, {BOX}), proposal.text
