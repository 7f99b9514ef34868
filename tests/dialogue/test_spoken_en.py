"""English as people say it (issue 9 §1), on ``shades.xml``: a fruit named before a verb of
putting, the table as where a thing is, a container word for the object, a correction of a
where-question, and look-alike colours the scene keeps apart. Sentences of our own, not the
held-out ones."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import APPLE_LINE, SessionFactory, talk

# shades.xml: cups 1 teal, 2 turquoise, 3 scarlet (front row), 4 crimson; 5 a lime (the
# fruit), 6 a lime-coloured ball; cans 7 navy, 8 blue; 9 an orange; kiwi 10 in the bowl,
# kiwi 11 on the table; basket 12 (left), box 13 (right), orange bowl 14 (back)
BASKET, BOX, BOWL = 12, 13, 14


@pytest.fixture(scope="module")
def shades() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "shades.xml")


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.intention is not None, last.text
    return sorted(last.intention.objects), last.intention.to


# -- a fruit that is also a colour, before a verb of putting ------------------------------


@pytest.mark.parametrize(
    ("say", "to"),
    [
        ("I'd like the orange put in the basket.", BASKET),
        ("I want the orange moved to the box", BOX),
        ("the orange goes in the bowl", BOWL),
        ("Have the orange put in the box, please.", BOX),
        ("the orange belongs in the basket", BASKET),
        ("Could you get the orange placed in the bowl?", BOWL),
        ("I need the orange dropped into the box on the right", BOX),
    ],
)
def test_a_fruit_before_a_verb_of_putting_is_the_fruit(
    session_en: SessionFactory, shades: SemanticMap, say: str, to: int
) -> None:
    replies = talk(session_en, say, scene=shades, learn=False)
    assert _moved(replies) == ([9], to)
    assert "orange object" not in replies[-1].text


def test_a_colour_before_a_container_stays_its_colour(
    session_en: SessionFactory, shades: SemanticMap
) -> None:
    assert _moved(talk(session_en, "put the lime in the orange bowl", scene=shades)) == (
        [5],
        BOWL,
    )


# -- "on the table": where the thing is, when the destination comes later ------------------


@pytest.mark.parametrize(
    "say",
    [
        "Put the kiwi on the table into the basket.",
        "move the kiwi that's on the table to the basket",
        "the kiwi on the table goes into the basket",
        "take the kiwi lying on the table and put it in the basket",
        "grab the kiwi on the platform and drop it into the basket",
        "the kiwi from the table into the basket, please",
    ],
)
def test_the_table_said_with_the_object_is_where_it_is(
    session_en: SessionFactory, shades: SemanticMap, say: str
) -> None:
    assert _moved(talk(session_en, say, scene=shades, learn=False)) == ([11], BASKET)


# -- a container word for the object: the destination said later stands --------------------


@pytest.mark.parametrize(
    ("say", "word"),
    [
        ("Put the glass on the tray.", "glass"),
        ("put the jar into the box", "jar"),
        ("move the vase to the basket", "vase"),
        ("put the bucket in the bowl", "bucket"),
        ("drop the jug into the box", "jug"),
    ],
)
def test_a_container_word_before_the_destination_is_the_object(
    session_en: SessionFactory, shades: SemanticMap, say: str, word: str
) -> None:
    (r,) = talk(session_en, say, scene=shades, learn=False)
    assert r.act == "mismatch" and r.slots[0] == "Obj_name", r.text
    assert f"no {word}" in r.text, r.text


@pytest.mark.parametrize(
    ("say", "answer", "to"),
    [
        ("put the jar into the box", "no jar? the lime then", BOX),
        ("move the vase to the basket", "no vase? ok, the lime instead", BASKET),
        ("put the bucket in the bowl", "then the lime", BOWL),
    ],
)
def test_the_substitute_goes_where_the_first_was_to_go(
    session_en: SessionFactory, shades: SemanticMap, say: str, answer: str, to: int
) -> None:
    assert _moved(talk(session_en, say, answer, scene=shades, learn=False)) == ([5], to)


# -- a where-question corrected ------------------------------------------------------------


@pytest.mark.parametrize(
    ("ask", "answer", "found"),
    [
        ("Where's the purple one?", "sorry, I mean the orange", [9]),
        ("where is the pink ball?", "sorry, I mean the ball", [6]),
        ("where's the white can?", "oh, I meant the navy one", [7]),
        ("where is the yellow kiwi?", "I mean the one on the table", [11]),
        ("where's the black lime?", "the lime, sorry", [5]),
        ("where is the blue cup?", "sorry, the teal one", [1]),
    ],
)
def test_a_correction_of_a_where_question_replaces_what_nothing_fitted(
    session_en: SessionFactory, shades: SemanticMap, ask: str, answer: str, found: list[int]
) -> None:
    first, r = talk(session_en, ask, answer, scene=shades, learn=False)
    assert first.act == "mismatch", first.text
    assert r.act == "inform" and r.answer == {"objects": found}, r.text


# -- look-alike colours: the scene's values decide ------------------------------------------


@pytest.mark.parametrize(
    ("say", "taken"),
    [
        ("put the teal cup in the basket", [1]),
        ("put the turquoise cup in the basket", [2]),
        ("move the scarlet cup to the basket", [3]),
        ("the crimson cup goes in the basket", [4]),
        ("put the navy can in the basket", [7]),
        ("put the navy blue can in the basket", [7]),
        ("put the blue can in the basket", [8]),
        ("put the lime ball in the basket", [6]),
        ("put the lime green ball in the basket", [6]),
        ("put the lime one in the basket", [6]),
        ("put the lime in the basket", [5]),
        ("put the teal one in the basket", [1]),
    ],
)
def test_look_alike_colours_are_told_apart_by_the_scene(
    session_en: SessionFactory, shades: SemanticMap, say: str, taken: list[int]
) -> None:
    assert _moved(talk(session_en, say, scene=shades, learn=False)) == (taken, BASKET)


@pytest.mark.parametrize(("say", "shades_said"), [("red", ("scarlet", "crimson"))])
def test_the_general_colour_asks_which_shade(
    session_en: SessionFactory, shades: SemanticMap, say: str, shades_said: tuple[str, str]
) -> None:
    first, r = talk(
        session_en, f"put the {say} cup in the box", "the crimson one", scene=shades, learn=False
    )
    assert first.act == "mismatch" and all(s in first.text for s in shades_said), first.text
    assert _moved([first, r]) == ([4], BOX)


def test_a_cyan_cup_is_either_shade(session_en: SessionFactory, shades: SemanticMap) -> None:
    first, r = talk(
        session_en, "put the cyan cup in the box", "the turquoise one", scene=shades, learn=False
    )
    assert "teal cup" in first.text and "turquoise cup" in first.text, first.text
    assert _moved([first, r]) == ([2], BOX)


# -- "middle" within the group named, when another word narrowed it -----------------------


@pytest.mark.parametrize(
    "lines",
    [
        ("put the red apple in the basket", "the small one, the middle one of the red ones"),
        ("put the small red apple in the middle into the basket",),
        ("put the small one in the middle of the red apples into the basket",),
        ("the red apple in the basket", "the small one in the middle"),
        ("put the middle one of the small apples in the basket",),
    ],
)
def test_the_middle_is_judged_within_the_group_named(
    session_en: SessionFactory, line: SemanticMap, lines: tuple[str, ...]
) -> None:
    assert _moved(talk(session_en, *lines, scene=line, learn=False)) == ([3], 6)


def test_a_middle_outside_what_was_said_is_asked_about(
    session_en: SessionFactory, line: SemanticMap
) -> None:
    # the big apples (1, 5) have no middle, and the middle of all five is a small one
    (r,) = talk(session_en, "put the big apple in the middle into the box", scene=line)
    assert r.act == "mismatch" and r.intention is None, r.text


# -- how many in a container the scene lacks: none ------------------------------------------


@pytest.mark.parametrize(
    ("ask", "word"),
    [
        ("How many in the bowl?", "bowl"),
        ("how many apples are in the bucket?", "bucket"),
        ("how many things are there in the jar?", "jar"),
        ("how many apples are in the cupboard?", "cupboard"),
        ("and how many green apples are inside the tray?", "tray"),
    ],
)
def test_how_many_in_an_absent_container_is_none(
    session_en: SessionFactory, line: SemanticMap, ask: str, word: str
) -> None:
    (r,) = talk(session_en, ask, scene=line, learn=False)
    assert r.act == "inform" and r.answer == {"count": 0}, r.text
    assert f"no {word}" in r.text and "basket" in r.text, r.text


# -- a demanding user's second round -------------------------------------------------------


@pytest.mark.parametrize(
    "say",
    [
        "put the lime in the box but the orange in the basket",
        "put the lime in the box, but the orange in the basket",
        "put the lime in the box while the orange goes in the basket",
        "the lime goes in the box whereas the orange goes in the basket",
    ],
)
def test_but_between_two_commands_is_two_commands(
    session_en: SessionFactory, shades: SemanticMap, say: str
) -> None:
    (r,) = talk(session_en, say, scene=shades, learn=False)
    assert [(list(i.objects), i.to) for i in r.intentions] == [([5], BOX), ([9], BASKET)], r.text


def test_but_before_what_is_left_out_stays_an_exclusion(
    session_en: SessionFactory, shades: SemanticMap
) -> None:
    (r,) = talk(session_en, "put the cups in the box but the teal one", scene=shades)
    assert _moved([r]) == ([2, 3, 4], BOX)


@pytest.mark.parametrize(
    ("say", "taken"),
    [
        ("put the orange furthest to the right in the box", [9]),
        ("put the lime closest to you in the box", [5]),
        ("put the orange nearest the bowl in the box", [9]),
    ],
)
def test_a_fruit_before_a_place_word_is_the_fruit(
    session_en: SessionFactory, shades: SemanticMap, say: str, taken: list[int]
) -> None:
    assert _moved(talk(session_en, say, scene=shades, learn=False)) == (taken, BOX)


def test_the_same_one_answering_where_is_the_last_container(
    session_en: SessionFactory, shades: SemanticMap
) -> None:
    replies = talk(
        session_en,
        "put the lime in the bowl",
        "yes",
        "now the orange",
        "the same one",
        scene=shades,
    )
    assert replies[2].act == "ask" and _moved(replies) == ([9], BOWL)


def test_anywhere_but_a_container_is_not_said_as_an_object_left_out(
    session_en: SessionFactory, shades: SemanticMap
) -> None:
    (r,) = talk(session_en, "put the lime anywhere but the box", scene=shades, learn=False)
    assert r.intention is not None and r.intention.to != BOX
    assert "except" not in r.text, r.text


@pytest.mark.parametrize(
    ("ask", "answer"),
    [
        ("what's on the left?", {"objects": [1, 4, 7, 11]}),
        ("how many cups are on the left?", {"count": 2}),
        ("which can is on the far left?", {"objects": [7]}),
        ("what cups are at the front?", {"objects": [1, 2, 3]}),
    ],
)
def test_a_side_in_a_question_is_where_the_things_are(
    session_en: SessionFactory, shades: SemanticMap, ask: str, answer: dict[str, object]
) -> None:
    (r,) = talk(session_en, ask, scene=shades, learn=False)
    assert r.act == "inform" and r.answer == answer, r.text


def test_the_other_one_at_confirmation_is_the_other_object_of_its_kind(
    session_en: SessionFactory, shades: SemanticMap, line: SemanticMap
) -> None:
    # one box: "the other one" can only be the other can
    replies = talk(session_en, "put the navy can in the box", "no, the other one", scene=shades)
    assert _moved(replies) == ([8], BOX)
    # two other red apples: which of them is asked, the big one is not proposed again
    replies = talk(
        session_en, "put the red apple in the box", "the big one", "no, the other one", scene=line
    )
    assert replies[-1].intention is None, replies[-1].text


def test_the_other_one_at_confirmation_is_the_other_container_of_its_kind(
    session_en: SessionFactory,
) -> None:
    from sortbot.scene import read_map

    rows = read_map(data_dir() / "scenes" / "rows.xml")  # one orange, two baskets
    replies = talk(
        session_en, "put the orange in the brown basket", "no, the other one", scene=rows
    )
    assert _moved(replies) == ([6], 8)


def test_the_things_in_a_row_are_the_whole_row(
    session_en: SessionFactory, shades: SemanticMap
) -> None:
    (r,) = talk(session_en, "put the cups in the front row into the box", scene=shades)
    assert _moved([r]) == ([1, 2, 3], BOX)


@pytest.mark.parametrize(
    ("say", "said"),
    [
        ("put the orange one in the box", "grab an orange and"),
        ("put the teal one in the box", "grab a teal cup and"),
        ("put the navy one in the basket", "grab a navy can and"),
    ],
)
def test_the_proposal_names_the_kind_the_words_left_out(
    session_en: SessionFactory, shades: SemanticMap, say: str, said: str
) -> None:
    (r,) = talk(session_en, say, scene=shades, learn=False)
    assert said in r.text and "object" not in r.text, r.text


def test_the_proposal_uses_the_maps_own_word(session_en: SessionFactory) -> None:
    from sortbot.scene import parse_map

    mugs = parse_map(
        APPLE_LINE.replace('name="apple" color="red"', 'name="mug" color="red"').replace(
            'name="apple" color="green"', 'name="mug" color="green"'
        )
    )
    (r,) = talk(session_en, "put the green mugs in the box", scene=mugs, learn=False)
    assert "two green mugs" in r.text, r.text
