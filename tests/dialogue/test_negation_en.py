"""A phrase said only under negation is never taken as what the user asks for (issue 9 §2:
a word that changes the meaning is never ignored): "not the red ones" alone leaves the red
ones out, and a negated destination is not the destination."""

from __future__ import annotations

import pytest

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
    _, r = talk(session_en, "put a small apple in the right basket", answer)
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
