"""After a move (issue 9 §1 corrections, §2 undo): part of it put back, a correction that
moves it again, and a substitute offered with an echo or on a condition, in English. Our own
sentences on ``rows.xml``."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from tests.dialogue.conftest import SessionFactory, talk

# rows.xml: small red apples 1, 2, 3 (front row), green apples 4 (small) and 5 (big), an
# orange 6; brown basket 7 (left), green basket 8 (right), orange box 9 (back)
ROWS = "rows.xml"


@pytest.fixture
def rows() -> object:
    from sortbot import data_dir
    from sortbot.scene import read_map

    return read_map(data_dir() / "scenes" / ROWS)


def _last(replies: list[Reply]) -> tuple[str, list[int], int | None]:
    r = replies[-1]
    assert r.intention is not None, r.text
    return r.intention.act, sorted(r.intention.objects), r.intention.to


# -- part of a move put back ----------------------------------------------------------------

ALL_APPLES = ("put all the apples in the brown basket", "yes")


@pytest.mark.parametrize(
    ("undo", "back"),
    [
        ("put one of them back", 1),
        ("take one back out", 1),
        ("put two of them back", 2),
        ("could you put just one back?", 1),
        ("take three of them back out again", 3),
    ],
)
def test_a_number_put_back_returns_that_many(
    session_en: SessionFactory, rows: object, undo: str, back: int
) -> None:
    act, objects, to = _last(talk(session_en, *ALL_APPLES, undo, scene=rows, learn=False))
    assert act == "return" and to == 7 and len(objects) == back


@pytest.mark.parametrize(
    ("undo", "back"),
    [
        ("put the green ones back", [4, 5]),
        ("put the big one back", [5]),
        ("take the big green apple back out", [5]),
        ("the green ones, put them back", [4, 5]),
        ("put back the red ones", [1, 2, 3]),
    ],
)
def test_what_the_undo_names_is_what_goes_back(
    session_en: SessionFactory, rows: object, undo: str, back: list[int]
) -> None:
    assert _last(talk(session_en, *ALL_APPLES, undo, scene=rows, learn=False)) == (
        "return",
        back,
        7,
    )


def test_what_stays_is_still_what_was_done(session_en: SessionFactory, rows: object) -> None:
    replies = talk(
        session_en, *ALL_APPLES, "put the big one back", "yes", "put them back", scene=rows
    )
    assert _last(replies) == ("return", [1, 2, 3, 4], 7)


# -- a correction right after the move: moved again ------------------------------------------

ORANGE_LEFT = ("put the orange in the brown basket", "yes")


@pytest.mark.parametrize(
    ("correction", "to"),
    [
        ("no, I meant the other basket", 8),
        ("sorry, I meant the green basket", 8),
        ("oops, it should go in the box", 9),
        ("actually, the other side", 8),
        ("no, the right one", 8),
        ("put it in the box instead", 9),
        ("my mistake, the box", 9),
    ],
)
def test_a_correction_after_the_move_moves_it_again(
    session_en: SessionFactory, rows: object, correction: str, to: int
) -> None:
    replies = talk(session_en, *ORANGE_LEFT, correction, scene=rows, learn=False)
    assert replies[-1].act == "confirm", replies[-1].text
    assert _last(replies) == ("sort", [6], to)
    assert "out of the left basket" in replies[-1].text


def test_moved_again_is_what_was_done(session_en: SessionFactory, rows: object) -> None:
    replies = talk(
        session_en,
        *ORANGE_LEFT,
        "no, I meant the other basket",
        "yes",
        "what did you just do?",
        scene=rows,
    )
    assert replies[-1].answer == {"objects": [6]} and "right basket" in replies[-1].text


def test_a_correction_naming_where_it_is_moves_nothing(
    session_en: SessionFactory, rows: object
) -> None:
    r = talk(session_en, *ORANGE_LEFT, "no, the brown basket", scene=rows, learn=False)[-1]
    assert r.intention is None and "already" in r.text, r.text


def test_a_new_request_after_the_move_is_a_new_request(
    session_en: SessionFactory, rows: object
) -> None:
    r = talk(session_en, *ORANGE_LEFT, "now put the big green apple in the box", scene=rows)[-1]
    assert _last([r]) == ("sort", [5], 9)


# -- echo, then a substitute ------------------------------------------------------------------


@pytest.mark.parametrize(
    "answer",
    [
        "no plums? then the orange",
        "ok, the orange instead",
        "if there are no plums, the orange will do",
        "if you don't have any plums then the orange",
        "the orange then, if there are no plums",
        "no plums? fine, an orange instead",
    ],
)
def test_a_substitute_after_the_complaint_is_taken(
    session_en: SessionFactory, rows: object, answer: str
) -> None:
    replies = talk(session_en, "put the plums in the box", answer, scene=rows, learn=False)
    assert replies[0].act == "mismatch"
    assert _last(replies) == ("sort", [6], 9)


@pytest.mark.parametrize(
    "say",
    [
        "if there are no pears, put the orange in the box",
        "put the orange in the box if you can't find a pear",
        "if there is no bowl, put the orange in the box",
    ],
)
def test_a_condition_that_holds_is_acted_on(
    session_en: SessionFactory, rows: object, say: str
) -> None:
    assert _last(talk(session_en, say, scene=rows, learn=False)) == ("sort", [6], 9)


@pytest.mark.parametrize(
    "say",
    [
        "if there are no apples, put the orange in the box",
        "if there is no box, put the orange in the left basket",
        "put the orange in the box if you don't have any red apples",
    ],
)
def test_a_condition_that_does_not_hold_moves_nothing(
    session_en: SessionFactory, rows: object, say: str
) -> None:
    (r,) = talk(session_en, say, scene=rows, learn=False)
    assert r.intention is None and "will not do that" in r.text, r.text


# -- negation, exclusion and number as a demanding user says them ---------------------------


@pytest.mark.parametrize(
    "say",
    [
        "don't put the orange in the box",
        "never put the orange in the box",
        "please don't move the apples",
        "do not take the big green apple",
    ],
)
def test_a_denied_command_moves_nothing(session_en: SessionFactory, rows: object, say: str) -> None:
    (r,) = talk(session_en, say, scene=rows, learn=False)
    assert r.intention is None and r.act == "ask", r.text
    assert "will not" in r.text, r.text


@pytest.mark.parametrize(
    ("say", "taken", "to"),
    [
        ("don't put the orange in the box, put it in the left basket", [6], 7),
        ("do not move the orange into the box; move it into the green basket", [6], 8),
        ("don't take the orange, take the big green apple and put it in the box", [5], 9),
    ],
)
def test_what_a_denied_command_was_about_is_it_in_the_next(
    session_en: SessionFactory, rows: object, say: str, taken: list[int], to: int
) -> None:
    assert _last(talk(session_en, say, scene=rows, learn=False)) == ("sort", taken, to)


@pytest.mark.parametrize(
    ("say", "taken"),
    [
        ("put all the apples in the box except the one on the far right", [1, 2, 4, 5]),
        ("put the apples in the box but not the big one", [1, 2, 3, 4]),
        ("put the red apples in the box except the middle one", [1, 3]),
    ],
)
def test_an_exclusion_after_the_only_container_of_its_kind_is_of_the_objects(
    session_en: SessionFactory, rows: object, say: str, taken: list[int]
) -> None:
    assert _last(talk(session_en, say, scene=rows, learn=False)) == ("sort", taken, 9)


@pytest.mark.parametrize(
    ("say", "taken", "to"),
    [
        ("put the red apples in the box", [1, 2, 3], 9),
        ("move the green apples to the brown basket", [4, 5], 7),
        ("the red apples go in the green basket", [1, 2, 3], 8),
    ],
)
def test_a_definite_plural_is_every_one_that_fits(
    session_en: SessionFactory, rows: object, say: str, taken: list[int], to: int
) -> None:
    assert _last(talk(session_en, say, scene=rows, learn=False)) == ("sort", taken, to)
