"""English kinds heldout23 showed (issue 9): polite, indirect requests of older users.

- Quantities said in words count: "a couple of", "half a dozen" give the number, and their
  words are never reported as not understood.
- "the jam pot" where the scene has a jam and a bowl: a vessel word the scene does not use,
  after a loose thing's own name, names that thing (never a missing container); "into the
  fruit bowl" and "the apple basket" stay where things go.
- Politeness formulas ("if you'd be so kind", "would you be so kind as to") are no condition.
- "I'd like the jar at the back put away": the participle after the object's place.
- "ought to", "find a place for", "somewhere sensible", "at either end of the row".
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: front row left to right: 1-4 jars (red, red, blue, green), 5 jam, 6 jam; back row: 7 ink,
#: 8 stapler, 9 apple; a white bowl (10) left, a brown basket (11) right, a red box (12) back.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="jar" color="red" shape="cylinder" x="0.30" y="0.24" z="0.66" size="0.07"/>
  <object id="2" name="jar" color="red" shape="cylinder" x="0.30" y="0.12" z="0.66" size="0.07"/>
  <object id="3" name="jar" color="blue" shape="cylinder" x="0.30" y="0.00" z="0.66" size="0.07"/>
  <object id="4" name="jar" color="green" shape="cylinder" x="0.30" y="-0.12" z="0.66" size="0.07"/>
  <object id="5" name="jam" color="red" shape="cylinder" x="0.45" y="0.10" z="0.65" size="0.05"/>
  <object id="6" name="jam" color="orange" shape="cylinder" x="0.45" y="-0.10" z="0.65" size="0.05"/>
  <object id="7" name="ink" color="black" shape="box" x="0.60" y="0.15" z="0.65" size="0.05"/>
  <object id="8" name="stapler" color="black" shape="box" x="0.60" y="0.00" z="0.65" size="0.05"/>
  <object id="9" name="apple" color="green" shape="sphere" x="0.60" y="-0.15" z="0.66" size="0.07"/>
  <object id="10" name="bowl" color="white" shape="cylinder" x="0.40" y="0.52" z="0.65" size="0.22"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.40" y="-0.52" z="0.65" size="0.24"/>
  <object id="12" name="box" color="red" shape="box" x="0.80" y="0.40" z="0.65" size="0.22"/>
</semantic_map>
"""
BOWL, BASKET, BOX = 10, 11, 12


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("A couple of red jars, please.", "Into the bowl."), ({1, 2}, {BOWL})),
        (("Put a couple of the red jars in the basket.",), ({1, 2}, {BASKET})),
        (("a pair of red jars into the box",), ({1, 2}, {BOX})),
    ],
)
def test_a_quantity_in_words_counts(
    session_en: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...], moved: object
) -> None:
    *_, reply = talk(session_en, *lines, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_half_a_dozen_is_six_and_more_than_there_are(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "Half a dozen jars, dear.", scene=shelf)
    assert reply.act == "mismatch", reply.text
    assert "not enough" in reply.text, reply.text
    assert reply.explanation is not None
    assert ("Obj_qty", "6") in reply.explanation.filled, reply.explanation


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Could you put both jam pots into the white bowl?", ({5, 6}, {BOWL})),
        ("the ink bottle into the basket, please", ({7}, {BASKET})),
        ("Put the orange jam dish in the red box.", ({6}, {BOX})),
    ],
)
def test_a_vessel_word_after_a_things_name_is_that_thing(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: object
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_vessel_word_after_a_name_stays_a_destination_where_things_go(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "Put the stapler into the apple bowl.", scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({8}, {BOWL}), reply.text


def test_how_many_counts_the_things_a_vessel_word_names(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "How many jam pots are on the shelf?", scene=shelf)
    assert reply.act == "inform", reply.text
    assert "two" in reply.text, reply.text


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("The stapler, if you'd be so kind.", "Into the red box."), ({8}, {BOX})),
        (("Would you be so kind as to put the ink in the basket?",), ({7}, {BASKET})),
        (("Move the apple for me.", "Into the bowl, if you'd be so kind."), ({9}, {BOWL})),
    ],
)
def test_a_politeness_formula_is_no_condition(
    session_en: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...], moved: object
) -> None:
    *_, reply = talk(session_en, *lines, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_real_condition_is_still_said_back(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(
        session_en, "Put the ink in the box if you'd rather not use the bowl.", scene=shelf
    )
    assert reply.act == "ask", reply.text
    assert "'if'" in reply.text, reply.text


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("I'd like the jam on the left put away.", "Into the basket."), ({5}, {BASKET})),
        (("I'd like the apple at the back put in the bowl.",), ({9}, {BOWL})),
        (
            ("I think the jam on the right ought to go somewhere else.", "The red box."),
            ({6}, {BOX}),
        ),
        (("Could you find a place for the stapler?", "The bowl."), ({8}, {BOWL})),
        (("take off the black stapler from table and put in box",), ({8}, {BOX})),
        (("Put the ink somewhere sensible.", "The brown basket."), ({7}, {BASKET})),
        (
            ("I'd like the jars at either end of the front row moved.", "Into the box."),
            ({1, 4}, {BOX}),
        ),
    ],
)
def test_indirect_requests_name_their_object(
    session_en: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...], moved: object
) -> None:
    *_, reply = talk(session_en, *lines, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_some_leaves_the_number_open(session_en: SessionFactory, shelf: SemanticMap) -> None:
    """ "some jam" (a mass, or a plural said as the singular): how many is asked."""
    (reply,) = talk(session_en, "I'd like some jam moved, please.", scene=shelf)
    assert reply.act == "ask", reply.text
    assert reply.slots == ("Obj_qty",), reply.text


def test_a_plural_of_a_synonym_is_worded_as_said(session_en: SessionFactory) -> None:
    """The map's rolls are a kind of bread to the lexicon: the reply says "rolls"."""
    scene = parse_map(
        _SHELF.replace('name="jam" color="red"', 'name="roll" color="red"').replace(
            'name="jam" color="orange"', 'name="roll" color="orange"'
        )
    )
    (reply,) = talk(session_en, "Put some rolls in the box.", scene=scene)
    assert "rolls" in reply.text and "bread" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Put the jam on the left and the ink into the box.", [({5, 7}, {BOX})]),
        (
            "Could you put the red jar on the right and the apple in the basket?",
            [({2, 9}, {BASKET})],
        ),
        # one ink: "on the left" is where it goes (the bowl on the left)
        ("Put the ink on the left and the stapler into the box.", [({7}, {BOWL}), ({8}, {BOX})]),
    ],
)
def test_a_place_that_tells_the_first_object_apart_is_where_it_is(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: list[object]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert [(set(i.objects), {i.to}) for i in reply.intentions] == moved, reply.text


@pytest.mark.parametrize(
    "lines",
    [
        ("Put the ink and the stapler in the green box.", "The red box."),
        ("Put the ink in the green box and the stapler in the green box.", "the red one"),
        ("The ink and the stapler into the blue box, please.", "Oh, the red box then."),
    ],
)
def test_a_destination_settled_for_one_part_holds_for_the_parts_that_named_it(
    session_en: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...]
) -> None:
    """ "No green box here": the answer settles where both go; the second part is not asked
    about the same missing colour again."""
    first, reply = talk(session_en, *lines, scene=shelf)
    assert first.act == "mismatch", first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({7, 8}, {BOX}), reply.text


def test_a_remark_about_oneself_is_no_part_of_the_answer(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    lines = (
        "Put the stapler in the green box.",
        "The red box, sorry, my eyes aren't what they were.",
    )
    _, reply = talk(session_en, *lines, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({8}, {BOX}), reply.text


def test_a_clause_of_mine_that_names_a_colour_stays(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(
        session_en, "Put the jam in the box, my favourite is the orange one.", scene=shelf
    )
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({6}, {BOX}), reply.text
