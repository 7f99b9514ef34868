"""The parts of one request (issue 9 §1-§2, English and Chinese), on a drawer of our own.

A number said for the parts together answers what was asked: "spoons and forks" - "how many
spoons?" - "all five" with two spoons and three forks is every one of each part, not five
spoons; "all of them" likewise. A phrase with no noun after "and" ("put the white radish and
the red one") is one more object of the kind named before it, not a destination, and
"together" says only that they go to one place."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: 1, 2 spoons; 3, 4, 5 forks; 6 a knife; a white box on the left (7), a red bowl right (8);
#: 9 a red cup and 10 a blue cup.
_DRAWER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spoon" color="silver" shape="box" x="0.35" y="0.20" z="0.63" size="0.15"/>
  <object id="2" name="spoon" color="silver" shape="box" x="0.35" y="0.05" z="0.63" size="0.15"/>
  <object id="3" name="fork" color="silver" shape="box" x="0.50" y="0.20" z="0.63" size="0.15"/>
  <object id="4" name="fork" color="silver" shape="box" x="0.50" y="0.05" z="0.63" size="0.15"/>
  <object id="5" name="fork" color="silver" shape="box" x="0.50" y="-0.10" z="0.63" size="0.15"/>
  <object id="6" name="knife" color="black" shape="box" x="0.35" y="-0.15" z="0.63" size="0.18"/>
  <object id="7" name="box" color="white" shape="box" x="0.42" y="0.55" z="0.65" size="0.26"/>
  <object id="8" name="bowl" color="red" shape="cylinder" x="0.42" y="-0.55" z="0.65" size="0.22"/>
  <object id="9" name="cup" color="red" shape="cylinder" x="0.60" y="0.00" z="0.67" size="0.09"/>
  <object id="10" name="cup" color="blue" shape="cylinder" x="0.60" y="-0.20" z="0.67" size="0.09"/>
</semantic_map>
"""
SPOONS_AND_FORKS, BOX, BOWL = {1, 2, 3, 4, 5}, 7, 8


@pytest.fixture(scope="module")
def drawer() -> SemanticMap:
    return parse_map(_DRAWER)


@pytest.mark.parametrize(
    ("lines", "to"),
    [
        (("spoons and forks please", "all five", "into the white box"), BOX),
        (("spoons and forks please", "all of them", "in the bowl"), BOWL),
        (("forks and spoons", "all five of them", "put them all in the red bowl"), BOWL),
    ],
)
def test_every_one_of_each_part_en(
    session_en: SessionFactory, drawer: SemanticMap, lines: tuple[str, ...], to: int
) -> None:
    replies = talk(session_en, *lines, scene=drawer)
    assert replies[0].act == "ask" and "Obj_qty" in replies[0].slots, replies[0].text
    assert replies[-1].act == "confirm", [r.text for r in replies]
    assert moves(replies[-1]) == (SPOONS_AND_FORKS, {to}), replies[-1].text


@pytest.mark.parametrize("answer", ["五个都要", "全部"])
def test_every_one_of_each_part_zh(
    session_zh: SessionFactory, drawer: SemanticMap, answer: str
) -> None:
    replies = talk(session_zh, "勺子和叉子", answer, "放到白色的盒子里", scene=drawer)
    assert replies[-1].act == "confirm", [r.text for r in replies]
    assert moves(replies[-1]) == (SPOONS_AND_FORKS, {BOX}), replies[-1].text


def test_a_number_of_neither_kind_is_no_count_of_the_parts(
    session_en: SessionFactory, drawer: SemanticMap
) -> None:
    """Four is neither one of each (two) nor every one (five): not taken as all of them."""
    replies = talk(session_en, "spoons and forks please", "four", scene=drawer)
    assert replies[-1].act != "confirm", replies[-1].text
    assert "four" in replies[-1].text or "enough" in replies[-1].text, replies[-1].text


@pytest.mark.parametrize(
    "say",
    [
        "put the blue cup and the red one together",
        "move the blue cup and the red one",
        "could you take the red cup and the blue one, together please",
    ],
)
def test_a_phrase_without_a_noun_after_and_is_one_more_of_that_kind(
    session_en: SessionFactory, drawer: SemanticMap, say: str
) -> None:
    """ "the red one" is the red cup (not the red bowl as the destination); where both go is
    asked once, of them both."""
    replies = talk(session_en, say, "in the white box", scene=drawer)
    assert replies[0].act == "ask" and replies[0].text.endswith("put them?"), replies[0].text
    assert replies[-1].act == "confirm" and moves(replies[-1]) == ({9, 10}, {BOX}), replies[-1].text


def test_a_phrase_after_and_that_names_a_place_still_says_where(
    session_en: SessionFactory, drawer: SemanticMap
) -> None:
    """ "the blue cup and the red cup into the bowl": the place said with the last part is
    where both go."""
    (reply,) = talk(session_en, "put the blue cup and the red cup into the bowl", scene=drawer)
    assert reply.act == "confirm" and moves(reply) == ({9, 10}, {BOWL}), reply.text
