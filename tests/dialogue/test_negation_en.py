"""A phrase said only under negation is never taken as what the user asks for (issue 9 §2:
a word that changes the meaning is never ignored): "not the red ones" alone leaves the red
ones out, and a negated destination is not the destination."""

from __future__ import annotations

import pytest

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, talk

# platform.xml: 1 big red apple, 2 small red apples (2, 3), 2 small green apples (4, 5),
# baskets 6 (left) and 7 (right)
RED = {1, 2, 3}


@pytest.mark.parametrize("answer", ["not the red one", "not a red one", "not the red ones"])
def test_a_negated_colour_after_a_where_question_names_the_rest(
    session_en: SessionFactory, answer: str
) -> None:
    _, r = talk(session_en, "where is the apple?", answer)
    assert "red" not in r.text and "green" in r.text, r.text


@pytest.mark.parametrize("answer", ["not a red one", "not the red one"])
def test_a_negated_colour_answering_which_one_leaves_those_out(
    session_en: SessionFactory, answer: str
) -> None:
    _, r = talk(session_en, "put the small apple in the right basket", answer)
    assert "red" not in r.text and "green" in r.text, r.text


@pytest.mark.parametrize(
    "answer", ["not the red ones", "don't take the red ones", "not the big one"]
)
def test_a_negated_answer_to_how_many_is_never_what_is_taken(
    session_en: SessionFactory, answer: str
) -> None:
    replies = talk(session_en, "grab the apples", answer, "put them in the left basket")
    for r in replies:
        assert r.act != "execute"
        said = r.intention.objects if r.intention is not None else ()
        assert not set(said) & ({1} if "big" in answer else RED), (answer, r.text)


def test_a_negated_destination_at_confirmation_is_no_confirmation_of_it(
    session_en: SessionFactory,
) -> None:
    first, r = talk(
        session_en,
        "grab two small green apples and put them into the left basket",
        "no, not the left basket",
    )
    assert first.act == "confirm" and first.intention is not None and first.intention.to == 6
    assert not (r.act == "confirm" and r.intention is not None and r.intention.to == 6), r.text


@pytest.mark.parametrize(
    "answer", ["anywhere but the left basket", "not in the left basket", "not the left basket"]
)
def test_a_container_left_out_is_no_destination(session_en: SessionFactory, answer: str) -> None:
    """ "Where?" - "anywhere but the left basket": the other basket, said in the proposal
    (the robot chooses, as for "anywhere"), and the left basket never."""
    _, r = talk(session_en, "grab two small green apples", answer)
    assert r.act == "confirm" and r.intention is not None, r.text
    assert r.intention.to == 7 and "except" not in r.text, r.text


THREE_BASKETS = """<semantic_map frame="robot">
  <object id="1" name="apple" color="green" shape="sphere" size="0.08" x="0.30" y="-0.27" z="0.665"/>
  <object id="2" name="plum" color="purple" shape="sphere" size="0.055" x="0.60" y="0.22" z="0.6525"/>
  <object id="3" name="orange" color="orange" shape="sphere" size="0.09" x="0.34" y="0.16" z="0.67"/>
  <object id="4" name="orange" color="orange" shape="sphere" size="0.065" x="0.34" y="0.02" z="0.6575"/>
  <object id="10" name="basket" color="orange" shape="box" size="0.28" x="0.42" y="0.47" z="0.65"/>
  <object id="11" name="basket" color="green" shape="box" size="0.26" x="0.78" y="0.00" z="0.65"/>
  <object id="12" name="basket" color="brown" shape="box" size="0.28" x="0.42" y="-0.47" z="0.65"/>
</semantic_map>"""


@pytest.mark.parametrize(
    ("say", "offered", "never"),
    [
        ("put the apple in the basket that isn't green", "the left basket or the right", "middle"),
        ("put the apple in a basket which is not orange", "the middle basket or the right", "left"),
    ],
)
def test_a_negated_clause_leaves_its_container_out(
    session_en: SessionFactory, say: str, offered: str, never: str
) -> None:
    (r,) = talk(session_en, say, scene=parse_map(THREE_BASKETS))
    assert r.act == "ask" and offered in r.text and never not in r.text, r.text


def test_a_negated_clause_leaves_its_objects_out(session_en: SessionFactory) -> None:
    r, done = talk(
        session_en,
        "put the orange that is not big in the green basket",
        "yes",
        scene=parse_map(THREE_BASKETS),
    )
    assert done.intention is not None and list(done.intention.objects) == [4], (r.text, done.text)


def test_a_nameless_exclusion_after_the_destination_is_a_container(
    session_en: SessionFactory,
) -> None:
    """ "into any basket except the green one": the one is a basket (said after it), while in
    "all the oranges except the big one into …" it is an orange."""
    scene = parse_map(THREE_BASKETS)
    (r,) = talk(session_en, "put the apple into any basket except the green one", scene=scene)
    assert "middle" not in r.text, r.text
    assert r.act != "confirm" or (r.intention is not None and r.intention.to != 11), r.text
    first, done = talk(
        session_en,
        "put all the oranges except the big one into the green basket",
        "yes",
        scene=scene,
    )
    assert done.intention is not None, first.text
    assert (list(done.intention.objects), done.intention.to) == ([4], 11), first.text
