"""English kinds heldout40/41 showed (issue 9), on a bar counter of our own.

- "Middle gummy into the back bowl": a word WordNet knows only as an adjective ("gummy",
  sticky) that the scene names things by is those things' noun, as a verb-only word is
  ("the swaddle"); before, it was dropped and "the gummy" was any object.
- "the empty bucket", "the bucket which is empty", "the empty one", "the bucket without the
  bottle": a container told by what is not in it. Before, "empty" and "without" were not
  read and the robot asked which bucket until it gave up.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: gummies red 1, orange 2, green 3 in a row; a lime 4; a corkscrew 5. Silver buckets left 6
#: (a bottle 9 in it) and right 7 (empty); a black tray 8 holding a lime 10.
_BAR = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="gummy" color="red" shape="sphere" x="0.30" y="0.20" z="0.64" size="0.03"/>
  <object id="2" name="gummy" color="orange" shape="sphere" x="0.30" y="0.05" z="0.64" size="0.03"/>
  <object id="3" name="gummy" color="green" shape="sphere" x="0.30" y="-0.10" z="0.64" size="0.03"/>
  <object id="4" name="lime" color="green" shape="sphere" x="0.45" y="0.10" z="0.65" size="0.05"/>
  <object id="5" name="corkscrew" color="silver" shape="box" x="0.45" y="-0.10" z="0.68" size="0.12"/>
  <object id="6" name="bucket" color="silver" shape="cylinder" x="0.35" y="0.52" z="0.65" size="0.22"/>
  <object id="7" name="bucket" color="silver" shape="cylinder" x="0.35" y="-0.52" z="0.65" size="0.22"/>
  <object id="8" name="tray" color="black" shape="box" x="0.75" y="0.40" z="0.65" size="0.30"/>
  <object id="9" name="bottle" color="green" shape="cylinder" x="0.35" y="0.52" z="0.78" size="0.30"/>
  <object id="10" name="lime" color="green" shape="sphere" x="0.75" y="0.40" z="0.68" size="0.05"/>
</semantic_map>
"""
LEFT_BUCKET, RIGHT_BUCKET, TRAY = 6, 7, 8


@pytest.fixture(scope="module")
def bar() -> SemanticMap:
    return parse_map(_BAR)


@pytest.mark.parametrize(
    ("say", "meant"),
    [
        ("Middle gummy into the tray.", {2}),
        ("Put the red gummy in the tray.", {1}),
        ("The green gummy, tray.", {3}),
        ("the leftmost gummy into the tray please", {1}),
    ],
)
def test_an_adjective_the_scene_names_things_by_is_their_noun(
    session_en: SessionFactory, bar: SemanticMap, say: str, meant: set[int]
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=bar)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {TRAY}), proposal.text


def test_all_the_gummies_are_the_things_of_that_name(
    session_en: SessionFactory, bar: SemanticMap
) -> None:
    proposal, done = talk(session_en, "put all the gummies in the tray", "yes", scene=bar)
    assert moves(done) == ({1, 2, 3}, {TRAY}), proposal.text


@pytest.mark.parametrize(
    ("say", "to"),
    [
        ("Put the corkscrew in the empty bucket.", RIGHT_BUCKET),
        ("Put the corkscrew in the bucket which is empty.", RIGHT_BUCKET),
        ("put the corkscrew into the bucket that is empty", RIGHT_BUCKET),
        ("Put the corkscrew in the bucket without the bottle.", RIGHT_BUCKET),
        ("corkscrew to bucket without bottle", RIGHT_BUCKET),
        ("Put the corkscrew in the bucket with the bottle.", LEFT_BUCKET),
        # said apart, after the container: the phrase with "one" tells which
        ("put the corkscrew in the bucket, the empty one", RIGHT_BUCKET),
        ("put the corkscrew in the bucket, the one with the bottle", LEFT_BUCKET),
    ],
)
def test_a_container_told_by_what_is_not_in_it(
    session_en: SessionFactory, bar: SemanticMap, say: str, to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=bar)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({5}, {to}), proposal.text


@pytest.mark.parametrize(
    "answer", ["the empty one", "the empty bucket", "the one without the bottle"]
)
def test_which_bucket_answered_by_what_is_not_in_it(
    session_en: SessionFactory, bar: SemanticMap, answer: str
) -> None:
    question, proposal, done = talk(
        session_en, "put the corkscrew in the bucket", answer, "yes", scene=bar
    )
    assert question.act in ("ask", "mismatch"), question.text
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({5}, {RIGHT_BUCKET}), proposal.text


def test_no_empty_container_of_that_kind_is_said_so(
    session_en: SessionFactory, bar: SemanticMap
) -> None:
    """The tray holds a lime: "the empty tray" fits nothing, and nothing moves."""
    (reply,) = talk(session_en, "put the corkscrew in the empty tray", scene=bar)
    assert reply.act != "confirm", reply.text
    assert not reply.intentions, reply.text


@pytest.mark.parametrize(
    ("say", "to"),
    [
        # a place set off by a pause after the container, with or without its article
        ("put the corkscrew in the silver bucket, on the right", RIGHT_BUCKET),
        ("put the corkscrew in the silver bucket, on left", LEFT_BUCKET),
        # a bare side right after the container that follows the thing
        ("corkscrew, bucket, right", RIGHT_BUCKET),
        ("put the corkscrew in the silver bucket, left", LEFT_BUCKET),
        # a learner's "of" for "on"
        ("put the corkscrew into bucket of right side", RIGHT_BUCKET),
        ("Put the corkscrew in the bucket of the left side.", LEFT_BUCKET),
    ],
)
def test_a_place_said_after_the_container(
    session_en: SessionFactory, bar: SemanticMap, say: str, to: int
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=bar)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({5}, {to}), proposal.text


@pytest.mark.parametrize("answer", ["sorry, silver bucket, on left", "into bucket of left side"])
def test_which_bucket_answered_with_a_place_after_it(
    session_en: SessionFactory, bar: SemanticMap, answer: str
) -> None:
    question, proposal, done = talk(
        session_en, "put the corkscrew in the bucket", answer, "yes", scene=bar
    )
    assert proposal.act == "confirm", (question.text, proposal.text)
    assert moves(done) == ({5}, {LEFT_BUCKET}), proposal.text


def test_the_middle_one_of_a_group_is_still_a_group(
    session_en: SessionFactory, bar: SemanticMap
) -> None:
    proposal, done = talk(
        session_en, "put the middle one of the gummies in the tray", "yes", scene=bar
    )
    assert moves(done) == ({2}, {TRAY}), proposal.text


#: an ice-cream counter without sprinkles: a marshmallow white 1, pink 2; a brown box 3
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="marshmallow" color="white" shape="box" x="0.40" y="0.10" z="0.65" size="0.04"/>
  <object id="2" name="marshmallow" color="pink" shape="box" x="0.40" y="-0.10" z="0.65" size="0.04"/>
  <object id="3" name="box" color="brown" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""


def test_a_plural_that_alone_names_a_thing_is_that_thing(session_en: SessionFactory) -> None:
    """ "Sprinkles" is a food only in the plural (a "sprinkle" is light rain): asked about,
    there are none; asked for, the robot says there are none and keeps the destination for
    the substitute (before, the word was taken for rain: "I can only help with objects")."""
    counter = parse_map(_COUNTER)
    (count,) = talk(session_en, "How many sprinkles?", scene=counter)
    assert count.act == "inform", count.text
    assert "no sprinkles" in count.text and "sprinkleses" not in count.text, count.text
    complaint, proposal, done = talk(
        session_en,
        "Sprinkles, box.",
        "no sprinkles? marshmallows then. both.",
        "yes",
        scene=counter,
    )
    assert complaint.act == "mismatch", complaint.text
    assert moves(done) == ({1, 2}, {3}), proposal.text


@pytest.mark.parametrize("say", ["The nearer gummy, tray.", "put the closer gummy into the tray"])
def test_nearer_is_by_distance_from_the_robot(
    session_en: SessionFactory, bar: SemanticMap, say: str
) -> None:
    """The gummies stand in a row as far forward as each other: "nearer", like "closer", is
    the one nearest the robot (2, y 0.05), not "at the front" (a tie; before, the robot asked)."""
    proposal, done = talk(session_en, say, "yes", scene=bar)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({2}, {TRAY}), proposal.text


#: a craft table: sticks red 1 (left) and green 2 (right), cans blue 3 and grey 4 at the back,
#: a lemon 5; a brown basket 6
_CRAFT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="stick" color="red" shape="box" x="0.35" y="0.10" z="0.65" size="0.08"/>
  <object id="2" name="stick" color="green" shape="box" x="0.35" y="-0.10" z="0.65" size="0.08"/>
  <object id="3" name="can" color="blue" shape="cylinder" x="0.55" y="0.10" z="0.68" size="0.10"/>
  <object id="4" name="can" color="grey" shape="cylinder" x="0.55" y="-0.10" z="0.68" size="0.10"/>
  <object id="5" name="lemon" color="yellow" shape="sphere" x="0.45" y="0.00" z="0.65" size="0.05"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    ("say", "meant"),
    [
        ("Stick on the left into the basket.", {1}),
        ("stick on the right, basket", {2}),
        ("Can on the left into the basket.", {3}),
        ("Can on the right, basket.", {4}),
    ],
)
def test_a_bare_name_that_is_also_a_verb_opens_a_terse_command(
    session_en: SessionFactory, say: str, meant: set[int]
) -> None:
    """The scene has sticks and cans: said first with nothing after it to act on, the word
    is the thing (before, "stick" was the verb and "can" the modal, and nothing was
    understood)."""
    proposal, done = talk(session_en, say, "yes", scene=parse_map(_CRAFT))
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {6}), proposal.text


@pytest.mark.parametrize(
    "say", ["stick the lemon in the basket", "Can you put the lemon in the basket?"]
)
def test_the_verb_stays_where_it_acts_on_something(session_en: SessionFactory, say: str) -> None:
    proposal, done = talk(session_en, say, "yes", scene=parse_map(_CRAFT))
    assert moves(done) == ({5}, {6}), proposal.text


def test_a_bare_side_before_the_container_is_the_things(
    session_en: SessionFactory, bar: SemanticMap
) -> None:
    proposal, done = talk(session_en, "gummy, left, into the tray", "yes", scene=bar)
    assert moves(done) == ({1}, {TRAY}), proposal.text
