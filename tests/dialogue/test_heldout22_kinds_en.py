"""Kinds of English input seen in heldout22 (issue 9 §1), on a desk of our own: a closing
remark ("and then that's it, that's all") says the request is over and counts nothing."""

from __future__ import annotations

import re

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

# a row of four markers (x 0.30): red 1 (left), blue 2, red 3, blue 4 (right); a grey stapler 5
# and a silver spoon 6 behind them; a black mug 7 and two yellow erasers (8, 9) at the back; two green bins at the back, left
# (11) and right (12), and two green bins at the front, left (13) and right (14)
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="marker" color="red" shape="cylinder" x="0.30" y="0.24" z="0.64" size="0.12"/>
  <object id="2" name="marker" color="blue" shape="cylinder" x="0.30" y="0.08" z="0.64" size="0.12"/>
  <object id="3" name="marker" color="red" shape="cylinder" x="0.30" y="-0.08" z="0.64" size="0.12"/>
  <object id="4" name="marker" color="blue" shape="cylinder" x="0.30" y="-0.24" z="0.64" size="0.12"/>
  <object id="5" name="stapler" color="grey" shape="box" x="0.46" y="0.10" z="0.65" size="0.14"/>
  <object id="6" name="spoon" color="silver" shape="cylinder" x="0.46" y="-0.10" z="0.63" size="0.15"/>
  <object id="7" name="mug" color="black" shape="cylinder" x="0.60" y="0.00" z="0.67" size="0.10"/>
  <object id="8" name="eraser" color="yellow" shape="box" x="0.60" y="-0.16" z="0.63" size="0.06"/>
  <object id="9" name="eraser" color="yellow" shape="box" x="0.60" y="-0.30" z="0.63" size="0.06"/>
  <object id="11" name="bin" color="green" shape="box" x="0.72" y="0.45" z="0.65" size="0.22"/>
  <object id="12" name="bin" color="green" shape="box" x="0.72" y="-0.45" z="0.65" size="0.22"/>
  <object id="13" name="bin" color="green" shape="box" x="0.32" y="0.50" z="0.65" size="0.22"/>
  <object id="14" name="bin" color="green" shape="box" x="0.32" y="-0.50" z="0.65" size="0.22"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        (
            "Put the leftmost marker in the bin at the front left, and then that's it, that's all.",
            {1},
        ),
        ("The blue marker on the right into the front left bin. That's all for now.", {4}),
        (
            "Could you put the red marker on the right in the front left bin, that's everything.",
            {3},
        ),
        ("the second marker from the left into the front left bin, and that's all", {2}),
    ],
)
def test_a_closing_remark_counts_nothing(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    """ "that's all" closing a request is no "all": one thing is moved, not every one."""
    (reply,) = talk(session_en, say, scene=desk, learn=False)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {13})


@pytest.mark.parametrize(
    ("say", "bin_"),
    [
        ("Take the mug and then put it in the bin at the back on the right.", 12),
        ("Put the stapler in the bin on the left at the back, please.", 11),
        ("The spoon goes in the bin at the front on the right.", 14),
        ("Put the mug in the back bin on the right.", 12),
    ],
)
def test_two_directions_after_a_container_say_which_one(
    session_en: SessionFactory, desk: SemanticMap, say: str, bin_: int
) -> None:
    """ "the bin at the back on the right": both places describe the container (a corner),
    though a put-verb was said (a place after a container is no second destination)."""
    (reply,) = talk(session_en, say, scene=desk, learn=False)
    assert reply.act == "confirm", reply.text
    assert moves(reply)[1] == {bin_}


def test_further_from_you_is_by_distance(session_en: SessionFactory, desk: SemanticMap) -> None:
    """ "the one further from you" / "closer to the robot": the farther / nearer of those
    meant, by distance from the robot (the two blue markers stand in one row)."""
    far = talk(session_en, "the blue marker into the front left bin", "the one further from you",
               scene=desk, learn=False)  # fmt: skip
    assert far[0].act == "mismatch", far[0].text
    assert moves(far[-1]) == ({4}, {13}), far[-1].text
    near = talk(session_en, "the blue marker into the front left bin",
                "the one nearer to the robot", scene=desk, learn=False)  # fmt: skip
    assert moves(near[-1]) == ({2}, {13}), near[-1].text


def test_choices_that_read_the_same_are_told_apart(
    session_en: SessionFactory, session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """Offered things or containers that one place word would describe alike ("at the front
    right" twice, "the bin" twice) are told by where they stand among themselves."""
    (ask,) = talk(session_en, "Put the mug in the bin", scene=desk, learn=False)
    offered = ask.text.split(":", 1)[1]
    parts = [p.strip(" ?,") for p in offered.replace(", or ", ", ").split(", ")]
    assert len(parts) == 4 and len(set(parts)) == 4, ask.text
    _, second = talk(session_en, "the eraser into the front left bin",
                         "the one at the front", scene=desk, learn=False)  # fmt: skip
    assert "on the left" in second.text and "on the right" in second.text, second.text
    assert "(x " not in second.text, second.text
    (zh,) = talk(session_zh, "把杯子放到垃圾桶里", scene=desk, learn=False)
    offered_zh = re.findall(r"([^：、？]+?)的垃圾桶", zh.text.split("：", 1)[-1])
    assert len(offered_zh) == 4 and len(set(offered_zh)) == 4, zh.text


@pytest.mark.parametrize(
    "say",
    [
        "The grey stapler and the spoon, both into the front left bin.",
        "Put the stapler and the black mug both in the front left bin.",
        "The red marker on the left and the spoon, the two of them into the front left bin.",
    ],
)
def test_both_after_two_joined_things_counts_the_two(
    session_en: SessionFactory, desk: SemanticMap, say: str
) -> None:
    """ "A and B, both into X": "both" counts the two things joined, one of each; it is no
    "two" of the second (there is one spoon, one mug)."""
    (reply,) = talk(session_en, say, scene=desk, learn=False)
    assert reply.act == "confirm", reply.text
    objects, to = moves(reply)
    assert len(objects) == 2 and to == {13}, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        (
            "The marker second from the left— no, third— the third one, into the front left bin.",
            {3},
        ),
        ("Put the second marker from the right, sorry, the first, in the front left bin.", {4}),
        ("The red marker on the left— no, the other end, in the front left bin.", {3}),
        ("The blue marker on the right, sorry, the other side, into the front left bin.", {2}),
        ("The marker on the far left— no, the other end, the far right, front left bin.", {4}),
    ],
)
def test_a_place_repaired_mid_sentence(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    """A rank said again after a self-repair replaces the rank and keeps the side it counts
    from ("second from the left— no, third"); "the other end" is the opposite side of the
    one withdrawn."""
    (reply,) = talk(session_en, say, scene=desk, learn=False)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {13}), reply.text


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("Put the shiny thing in the front left bin.", "the spoon"), {6}),
        (("Put that in the front left bin for me, the sparkly thing.", "the black mug"), {7}),
        (("Could you drop the glossy thing into the front left bin", "the stapler"), {5}),
    ],
)
def test_a_thing_with_an_adjective_the_robot_lacks_is_one_thing(
    session_en: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: set[int]
) -> None:
    """ "the shiny thing": an adjective that names no colour, size or place keeps the
    phrase singular and definite: one thing, and the robot asks which (not how many)."""
    replies = talk(session_en, *lines, scene=desk, learn=False)
    assert replies[0].act == "mismatch" and replies[0].slots[0].startswith("Obj_"), replies[0].text
    assert "Obj_qty" not in replies[0].slots, replies[0].text
    assert replies[-1].act == "confirm", replies[-1].text
    assert moves(replies[-1]) == (moved, {13})


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("The leftmost marker and the blue one next to it, into the front left bin.", {1, 2}),
        ("The rightmost marker and the red one beside it, into the front left bin.", {3, 4}),
        ("The spoon and the blue marker in front of it, into the front left bin.", {6, 4}),
        ("The grey stapler and the marker in front of it, into the front left bin.", {5, 2}),
        ("The stapler and the mug behind it, into the front left bin.", {5, 7}),
    ],
)
def test_a_landmark_pointing_back_at_the_first_of_two_things(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    """ "A and the B next to it": "it" is A, the landmark B is told by; "next to" is a
    place, no "next" that starts another command."""
    (reply,) = talk(session_en, say, scene=desk, learn=False)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (moved, {13}), reply.text
