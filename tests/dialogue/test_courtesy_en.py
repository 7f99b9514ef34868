"""What polite, talkative users wrap an English request in (issue 9 §1, ``dialogue.asides``),
on a workshop shelf of our own.

- A courtesy condition that names nothing of the scene ("if it isn't too much bother", "if I
  may ask") is no condition; one that does ("if it's red") is still said back.
- A remark beside the request ("My neighbour is painting his fence, so …", "It's for the
  birthday cake.") is not read for things the user wants; a statement that names the scene's
  things is not dropped.
- A question about things, then a request that points back at them ("Do you see the blue
  jar? Could you put it in the basket?"), is that request.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a blue jar 1 and a green jar 2 (left to right); a red tin 3, a yellow tin 4 and a white
#: tin 5 in a row behind them; a brown basket on the left (6), a grey box on the right (7).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="jar" color="blue" shape="cylinder" x="0.33" y="0.12" z="0.665" size="0.08"/>
  <object id="2" name="jar" color="green" shape="cylinder" x="0.33" y="-0.08" z="0.665" size="0.08"/>
  <object id="3" name="tin" color="red" shape="cylinder" x="0.52" y="0.16" z="0.66" size="0.07"/>
  <object id="4" name="tin" color="yellow" shape="cylinder" x="0.52" y="0.00" z="0.66" size="0.07"/>
  <object id="5" name="tin" color="white" shape="cylinder" x="0.52" y="-0.16" z="0.66" size="0.07"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.42" y="0.52" z="0.65" size="0.22"/>
  <object id="7" name="box" color="gray" shape="box" x="0.42" y="-0.52" z="0.65" size="0.22"/>
</semantic_map>
"""
BASKET, BOX = 6, 7


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("If it isn't too much bother, could you put the red tin in the basket?", ({3}, {BASKET})),
        ("Put the green jar in the box, if that's not too much to ask.", ({2}, {BOX})),
        ("I'd like the yellow tin in the basket, please, if it's not too heavy for you.",
         ({4}, {BASKET})),
        ("I'd be grateful if you'd put the white tin into the box.", ({5}, {BOX})),
        ("the blue jar into the basket if you would", ({1}, {BASKET})),
        ("I wonder if you could put the second tin from the left into the box.", ({4}, {BOX})),
        ("I'd be so grateful if you'd move the green jar to the basket.", ({2}, {BASKET})),
    ],
)  # fmt: skip
def test_a_courtesy_condition_is_no_condition(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_condition_on_the_scene_is_still_said_back(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "Put the tins in the basket if they are red.", scene=shelf)
    assert reply.act == "ask" and "'if'" in reply.text, reply.text
    assert not reply.intentions


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("My neighbour is painting his fence this week, so could you put the red tin in the"
         " basket?", ({3}, {BASKET})),
        ("Put the yellow tin in the box. It's for the birthday cake.", ({4}, {BOX})),
        ("The children have finished their homework, so would you put the blue jar in the"
         " basket?", ({1}, {BASKET})),
        ("My knee isn't what it used to be. Could you put the white tin into the box?",
         ({5}, {BOX})),
    ],
)  # fmt: skip
def test_a_remark_beside_the_request_is_not_read_for_things(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_statement_about_the_scene_is_no_remark(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    """ "The red tin is not for the basket": it names the scene, so it is read (and its "not"
    said back), not dropped."""
    (reply,) = talk(session_en, "The red tin isn't for the basket. Put the tins in the box.",
                    scene=shelf)  # fmt: skip
    assert moves(reply) != ({3, 4, 5}, {BOX}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Do you see the blue jar? Could you put it in the basket?", ({1}, {BASKET})),
        ("Is that a yellow tin at the back? Would you put it in the box, please.",
         ({4}, {BOX})),
        ("Can you see the second tin from the left? I'd like that one in the basket.",
         ({4}, {BASKET})),
        # an "okay" opening the request agrees with what the robot will answer: still a request
        ("How many tins are on the shelf? Okay, all of them into the box.", ({3, 4, 5}, {BOX})),
        ("Which jar is the blue one? OK, move it to the basket.", ({1}, {BASKET})),
    ],
)  # fmt: skip
def test_a_question_then_a_request_pointing_back_is_the_request(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_question_alone_is_still_answered(session_en: SessionFactory, shelf: SemanticMap) -> None:
    (reply,) = talk(session_en, "Do you see the blue jar? Where is it?", scene=shelf)
    assert reply.act == "inform", reply.text


def test_a_question_then_a_complaint_is_still_the_question(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "Where would the green jar be? I can't find it anywhere.",
                    scene=shelf)  # fmt: skip
    assert reply.act == "inform", reply.text
    assert not reply.intentions
