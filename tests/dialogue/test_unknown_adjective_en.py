"""An adjective the robot cannot read, said of the object (issue 9, charter: a word that
changes the meaning is said back, never ignored).

- When the noun it modifies (or "thing", "one") fits several objects, the word might be what
  picks one: the reply names it and asks which, listing the choices; nothing moves. Said of
  all that fit in the plural ("the florpy toothbrushes"), it asks which ones.
- When the rest of what was said singles one out (one cup on the table, or a place said
  with it, or as many as there are: "both"), the word cannot change which is meant: the
  robot acts, with no remark.
- Words of feeling ("lovely", "silly") and the words it reads (colour, size, place) are no
  such word.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: two toothbrushes (white left, blue right), one red cup, one yellow sponge; a white bowl
#: on the left, a brown basket on the right.
_SINK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="toothbrush" color="white" shape="box" x="0.30" y="0.20" z="0.66" size="0.07"/>
  <object id="2" name="toothbrush" color="blue" shape="box" x="0.30" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.45" y="-0.10" z="0.66" size="0.07"/>
  <object id="4" name="sponge" color="yellow" shape="box" x="0.55" y="0.10" z="0.65" size="0.05"/>
  <object id="10" name="bowl" color="white" shape="cylinder" x="0.40" y="0.52" z="0.65" size="0.22"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.40" y="-0.52" z="0.65" size="0.24"/>
</semantic_map>
"""
BOWL, BASKET = 10, 11


@pytest.fixture(scope="module")
def sink() -> SemanticMap:
    return parse_map(_SINK)


@pytest.mark.parametrize(
    ("say", "word"),
    [
        ("Put the florpy toothbrush in the basket.", "florpy"),
        ("put a grotty toothbrush into the bowl", "grotty"),
        ("Move the shiny thing to the basket, please.", "shiny"),
    ],
)
def test_an_unread_adjective_among_several_is_said_back_and_asks_which(
    session_en: SessionFactory, sink: SemanticMap, say: str, word: str
) -> None:
    (reply,) = talk(session_en, say, scene=sink)
    assert reply.act != "confirm", reply.text
    assert not reply.intentions, reply.text
    assert f"'{word}'" in reply.text, reply.text
    assert "white toothbrush" in reply.text and "blue toothbrush" in reply.text, reply.text


def test_an_unread_adjective_on_one_with_no_noun_is_said_back(
    session_en: SessionFactory, sink: SemanticMap
) -> None:
    (reply,) = talk(session_en, "Could you put the wooden one into the bowl?", scene=sink)
    assert not reply.intentions, reply.text
    assert "'wooden'" in reply.text, reply.text


def test_the_answer_to_which_one_then_picks(session_en: SessionFactory, sink: SemanticMap) -> None:
    first, reply = talk(session_en, "put the florpy toothbrush in the basket", "the blue one",
                        scene=sink)  # fmt: skip
    assert "'florpy'" in first.text, first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {BASKET}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Put the florpy cup in the bowl.", ({3}, {BOWL})),  # one cup: nothing to pick
        ("the florpy toothbrush on the left into the basket", ({1}, {BASKET})),
    ],
)
def test_one_fitting_acts_with_no_remark(
    session_en: SessionFactory, sink: SemanticMap, say: str, moved: object
) -> None:
    (reply,) = talk(session_en, say, scene=sink)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
    assert "understand" not in reply.text, reply.text


@pytest.mark.parametrize(
    "say",
    ["Put the lovely toothbrush in the basket.", "put the silly toothbrush in the bowl"],
)
def test_a_word_of_feeling_is_no_unread_word(
    session_en: SessionFactory, sink: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=sink)
    assert "understand" not in reply.text, reply.text
    assert "which one" in reply.text, reply.text


def test_an_unread_word_of_the_destination_is_not_the_objects(
    session_en: SessionFactory, sink: SemanticMap
) -> None:
    (reply,) = talk(session_en, "put the blue toothbrush in the florpy basket", scene=sink)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {BASKET}), reply.text


@pytest.mark.parametrize(
    "say", ["put the florpy toothbrushes in the basket", "Put all the shiny things in the bowl."]
)
def test_all_that_fit_said_in_the_plural_asks_which_ones(
    session_en: SessionFactory, sink: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=sink)
    assert not reply.intentions, reply.text
    assert "understand '" in reply.text and "which ones" in reply.text, reply.text


def test_as_many_as_there_are_acts(session_en: SessionFactory, sink: SemanticMap) -> None:
    (reply,) = talk(session_en, "put both florpy toothbrushes in the basket", scene=sink)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1, 2}, {BASKET}), reply.text
