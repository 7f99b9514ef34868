"""English dialogue kinds heldout15 showed (issue 9 §1-§2), on a beach shelf of our own.

- A word that is a colour and a thing ("coral", "orange") names the thing when a verb of
  putting follows it ("the coral goes in the basket") or when it opens a terse command before
  a preposition ("orange into the box").
- A thing said after a self-repair that follows the destination ("orange into the box,
  actually make that the pear") replaces the thing, its colour too, not the destination; the
  destination stays.
- "actually no" withdraws what was said before it ("in the basket, actually no, in the box").
- An arrow says where things go ("every shell but the big one -> basket").
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: 1 pink coral; 2 big, 3 small, 4 small white shells (front row, left to right); 5 an
#: orange (the fruit, orange); 6 a green pear; a blue basket on the left (7), a red box on the
#: right (8).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="coral" color="pink" shape="box" x="0.50" y="0.15" z="0.67" size="0.08"/>
  <object id="2" name="shell" color="white" shape="box" x="0.32" y="0.18" z="0.66" size="0.08"/>
  <object id="3" name="shell" color="white" shape="box" x="0.32" y="0.00" z="0.64" size="0.04"/>
  <object id="4" name="shell" color="white" shape="box" x="0.32" y="-0.18" z="0.64" size="0.04"/>
  <object id="5" name="orange" color="orange" shape="sphere" x="0.50" y="-0.02" z="0.67" size="0.08"/>
  <object id="6" name="pear" color="green" shape="sphere" x="0.50" y="-0.20" z="0.67" size="0.08"/>
  <object id="7" name="basket" color="blue" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
  <object id="8" name="box" color="red" shape="box" x="0.40" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""
BASKET, BOX = 7, 8


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the coral goes in the basket", ({1}, {BASKET})),
        ("orange into the box", ({5}, {BOX})),
        ("orange into the box, actually make that the pear", ({6}, {BOX})),
        ("the coral to the basket. no wait, the pear", ({6}, {BASKET})),
        ("put the pear in the basket, actually no, in the box", ({6}, {BOX})),
        ("every shell but the big one -> basket", ({3, 4}, {BASKET})),
        ("all the shells except the big one => box", ({3, 4}, {BOX})),
    ],
)
def test_a_terse_or_repaired_command_reaches_its_outcome(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_what_an_exclusion_leaves_out_keeps_its_number(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    """One big shell is left out: "except the big shell", not "the big shells"."""
    (reply,) = talk(session_en, "put every shell except the big one in the box", scene=shelf)
    assert "except the big shell " in reply.text, reply.text


@pytest.mark.parametrize("answer", ["the small ones", "just the small ones", "small ones"])
def test_a_plural_group_answering_how_many_is_all_of_it(
    session_en: SessionFactory, shelf: SemanticMap, answer: str
) -> None:
    """ "Shells into the box" - "how many?" - "just the small ones": both small shells."""
    first, reply = talk(session_en, "shells into the box", answer, scene=shelf)
    assert first.act == "ask" and first.slots == ("Obj_qty",), first.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3, 4}, {BOX}), reply.text


def test_a_scene_name_of_four_letters_or_more_is_mended(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_en, "the big shel into the basket", scene=shelf)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {BASKET}), reply.text
