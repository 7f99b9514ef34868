"""A request passed on from someone else (issue 9 §1, heldout19's parents and children), on a toy
shelf of our own: "Grandma says …", "my daughter wants …", "the teacher told us to …" open
with a person, whom the robot never looks for on the table; what follows is the request. A
thing the scene has keeps its name even where WordNet first knows it as a person (a toy
"soldier").
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: balls red 1 / blue 2, a brown teddy 3, a pink toy soldier 6; a green bin on the
#: left (4), a white box on the right (5)
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="ball" color="red" shape="sphere" x="0.33" y="0.16" z="0.66" size="0.07"/>
  <object id="2" name="ball" color="blue" shape="sphere" x="0.33" y="-0.06" z="0.66" size="0.07"/>
  <object id="3" name="teddy" color="brown" shape="box" x="0.48" y="0.08" z="0.69" size="0.14"/>
  <object id="6" name="soldier" color="pink" shape="box" x="0.48" y="-0.14" z="0.68" size="0.12"/>
  <object id="4" name="bin" color="green" shape="box" x="0.42" y="0.52" z="0.65" size="0.22"/>
  <object id="5" name="box" color="white" shape="box" x="0.42" y="-0.52" z="0.65" size="0.24"/>
</semantic_map>
"""
BIN, BOX = 4, 5


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Grandma says the red ball goes in the bin.", ({1}, {BIN})),
        ("my mummy wants the blue ball in the box", ({2}, {BOX})),
        ("The nanny told me to put the teddy into the bin", ({3}, {BIN})),
        ("ok. our kid says that the blue ball goes in the bin", ({2}, {BIN})),
        ("the soldier goes in the box", ({6}, {BOX})),
    ],
)
def test_a_request_passed_on(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the red ball in the bin, kiddo.", ({1}, {BIN})),
        ("the blue ball in the box son", ({2}, {BOX})),
        ("yes sweetie, the teddy goes in the box", ({3}, {BOX})),
    ],
)
def test_a_person_spoken_to_is_an_address(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_person_after_a_preposition_is_said_back(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    """ "next to the nanny": a place by someone the robot cannot see is no address."""
    (reply,) = talk(session_en, "put the red ball next to the nanny", scene=shelf)
    assert not reply.intentions and "nanny" in reply.text, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Ball in the bin! no sweetie, say which one... the blue ball in the box.", ({2}, {BOX})),
        ("Put the teddy in the bin. No wait, the red ball in the bin.", ({1}, {BIN})),
    ],
)
def test_a_request_said_again_after_no_replaces_the_one_before(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert [(set(i.objects), i.to) for i in reply.intentions] == [
        (moved[0], next(iter(moved[1])))
    ], reply.text


def test_a_second_sentence_without_no_is_one_more_command(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(
        session_en, "Put the teddy in the bin. Then the red ball in the box.", scene=shelf
    )
    assert [(i.objects, i.to) for i in reply.intentions] == [((3,), BIN), ((1,), BOX)]
