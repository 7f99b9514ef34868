"""Two English discourse kinds (issue 9 §1), on a fruit crate table of our own.

- A remark closed by a question tag ("oh, they're yellow, aren't they.") asks the robot
  nothing: the question or request said after it, naming what it is about, is what the user
  wants. When that request needs the remark ("…, isn't it. Put it in the box": "it"), the
  remark stays.
- A denial that echoes the robot's complaint ("there is no green bowl" - "hm, no green one.
  the white bowl then") answers it; it leaves nothing out of the request.
- A container said first, then a request whose destination points back at it ("the crate,
  please— put the lemon in it", "That bowl: the plums go in there") is the destination; a
  thing said first ("the lemon— put it in the crate") is still the object.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: yellow lemons 1 (left) and 2; a purple plum 3, a red plum 4; a green pear 5; a wooden crate
#: on the left (6), a white bowl on the right (7).
_CRATES = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="lemon" color="yellow" shape="sphere" x="0.32" y="0.18" z="0.66" size="0.07"/>
  <object id="2" name="lemon" color="yellow" shape="sphere" x="0.32" y="0.02" z="0.66" size="0.07"/>
  <object id="3" name="plum" color="purple" shape="sphere" x="0.47" y="-0.06" z="0.66" size="0.06"/>
  <object id="4" name="plum" color="red" shape="sphere" x="0.47" y="-0.22" z="0.66" size="0.06"/>
  <object id="5" name="pear" color="green" shape="sphere" x="0.60" y="0.10" z="0.67" size="0.08"/>
  <object id="6" name="crate" color="brown" shape="box" x="0.42" y="0.52" z="0.65" size="0.22"/>
  <object id="7" name="bowl" color="white" shape="cylinder" x="0.42" y="-0.52" z="0.65" size="0.22"/>
</semantic_map>
"""
CRATE, BOWL = 6, 7


@pytest.fixture(scope="module")
def crates() -> SemanticMap:
    return parse_map(_CRATES)


@pytest.mark.parametrize(
    ("first", "then", "objects"),
    [
        ("Where is the orange lemon?", "Ah, they're yellow, aren't they. Where are the lemons?",
         {1, 2}),
        ("Where is the blue plum?", "oh it's purple, isn't it? where is the purple plum then",
         {3}),
        ("Where is the red pear?", "Ah, it's green, right? Where's the green pear?", {5}),
        ("Where is the orange lemon?", "Oh, those are yellow, aren't they? So where are the"
         " lemons?", {1, 2}),
        ("Where is the orange lemon?", "they're yellow, right. where are the lemons then",
         {1, 2}),
    ],
)  # fmt: skip
def test_the_question_after_a_tagged_remark_is_answered(
    session_en: SessionFactory, crates: SemanticMap, first: str, then: str, objects: set[int]
) -> None:
    complaint, reply = talk(session_en, first, then, scene=crates)
    assert complaint.act == "mismatch", complaint.text
    assert reply.act == "inform" and reply.answer is not None, reply.text
    assert set(reply.answer["objects"]) == objects, reply.text


def test_a_request_after_a_tagged_remark_is_the_request(
    session_en: SessionFactory, crates: SemanticMap
) -> None:
    (reply,) = talk(session_en, "It's a nice pear, isn't it. Put the red plum in the bowl.",
                    scene=crates)  # fmt: skip
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({4}, {BOWL}), reply.text


def test_a_remark_the_request_points_back_at_stays(
    session_en: SessionFactory, crates: SemanticMap
) -> None:
    (reply,) = talk(session_en, "That's a pear, isn't it. Put it in the crate.", scene=crates)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({5}, {CRATE}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("The crate, please— put the pear in it.", ({5}, {CRATE})),
        ("that white bowl: the red plum goes in there", ({4}, {BOWL})),
        ("the bowl on the right, um, could you put the purple plum into it", ({3}, {BOWL})),
        ("The crate. Put the pear on top of it, please.", ({5}, {CRATE})),
        # a thing said first is still the object
        ("the pear— put it in the crate", ({5}, {CRATE})),
    ],
)
def test_a_container_said_first_is_where_the_request_points(
    session_en: SessionFactory, crates: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=crates)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    ("say", "answer", "moved"),
    [
        ("put the red plum in the green bowl", "ah, no green one. the white one then",
         ({4}, {BOWL})),
        ("all the lemons but the one on the left, in the green crate",
         "oh right, no green crate, the brown one please", ({2}, {CRATE})),
        ("every plum except the purple one into the black bowl", "hmm no black bowl... the white"
         " bowl", ({4}, {BOWL})),
        ("every plum but the purple one, in the green one", "hm, no green one. the white bowl"
         " then", ({4}, {BOWL})),
    ],
)  # fmt: skip
def test_a_denial_that_echoes_the_complaint_keeps_the_request(
    session_en: SessionFactory,
    crates: SemanticMap,
    say: str,
    answer: str,
    moved: tuple[set[int], set[int]],
) -> None:
    """ "There is no green bowl" - "ah, no green one. the white one then": the denial echoes
    what the robot said is missing; it leaves nothing out of the request (its exclusion
    stays), and what follows it answers."""
    complaint, reply = talk(session_en, say, answer, scene=crates)
    assert complaint.act == "mismatch", complaint.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
