"""English discourse of issue 9 §1 on a scene of its own (not the held-out sentences)."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, talk

# Two green pears one behind the other, a red and a blue mug side by side, an orange (the
# fruit) next to an orange ball, a yellow basket left, a white basket right, a crate at the
# back with a yellow pear in it, a lime in the white basket.
_PANTRY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pear" color="green" shape="sphere" x="0.30" y="0.20" z="0.66" size="0.08"/>
  <object id="2" name="pear" color="green" shape="sphere" x="0.55" y="0.20" z="0.66" size="0.08"/>
  <object id="3" name="mug" color="red" shape="cylinder" x="0.35" y="0.00" z="0.66" size="0.07"/>
  <object id="4" name="mug" color="blue" shape="cylinder" x="0.35" y="-0.15" z="0.66" size="0.07"/>
  <object id="5" name="orange" color="orange" shape="sphere" x="0.50" y="-0.05" z="0.66" size="0.08"/>
  <object id="6" name="ball" color="orange" shape="sphere" x="0.58" y="-0.22" z="0.66" size="0.07"/>
  <object id="7" name="basket" color="yellow" shape="box" x="0.42" y="0.45" z="0.65" size="0.30"/>
  <object id="8" name="basket" color="white" shape="box" x="0.42" y="-0.45" z="0.65" size="0.30"/>
  <object id="9" name="crate" color="brown" shape="box" x="0.78" y="0.00" z="0.65" size="0.24"/>
  <object id="10" name="pear" color="yellow" shape="sphere" x="0.78" y="0.02" z="0.66" size="0.06"/>
  <object id="11" name="lime" color="green" shape="sphere" x="0.40" y="-0.47" z="0.66" size="0.05"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def pantry() -> SemanticMap:
    from sortbot.scene import parse_map

    return parse_map(_PANTRY)


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.intention is not None, last.text
    return sorted(last.intention.objects), last.intention.to


# -- questions keep their number ------------------------------------------------------------


def test_where_is_one_of_several_asks_which(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    first, answer = talk(session_en, "Where's the mug?", "the blue one", scene=pantry, learn=False)
    assert first.act == "mismatch" and "There are two" in first.text and "Which one" in first.text
    assert answer.act == "inform" and answer.answer == {"objects": [4]}


def test_where_are_several_lists_them(session_en: SessionFactory, pantry: SemanticMap) -> None:
    (r,) = talk(session_en, "where are the mugs?", scene=pantry, learn=False)
    assert r.act == "inform" and r.answer == {"objects": [3, 4]}
    assert "Which one" not in r.text


def test_an_answer_that_does_not_pick_gets_the_list(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    first, again = talk(
        session_en, "can you tell me where the mug is?", "the mug", scene=pantry, learn=False
    )
    assert first.act == "mismatch"
    assert again.act == "inform" and again.answer == {"objects": [3, 4]}


def test_which_one_counts_what_is_in_containers(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    first, answer = talk(
        session_en, "where is the pear?", "the green one at the front", scene=pantry, learn=False
    )
    assert first.act == "mismatch" and "three pears" in first.text
    assert answer.act == "inform" and answer.answer == {"objects": [1]}


# -- two readings: "orange" ------------------------------------------------------------------


def test_the_orange_before_a_preposition_is_the_fruit(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    (r,) = talk(session_en, "move the orange to the crate", scene=pantry, learn=False)
    assert r.act == "confirm" and _moved([r]) == ([5], 9)


def test_orange_before_a_noun_is_the_colour(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    (r,) = talk(session_en, "move the orange ball to the crate", scene=pantry, learn=False)
    assert r.act == "confirm" and _moved([r]) == ([6], 9)


# -- comparatives of place ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("drop the farther of the two pears into the white basket", [2]),
        ("drop the nearer of the pears into the white basket", [1]),
    ],
)
def test_the_er_of_the_group_is_one_object(
    session_en: SessionFactory, pantry: SemanticMap, line: str, expected: list[int]
) -> None:
    (r,) = talk(session_en, line, scene=pantry, learn=False)
    assert r.act == "confirm" and _moved([r]) == (expected, 8)


# -- rows are lines of one kind; an answer to a tie narrows within it ------------------------

# A front row of a red and two blue cups, a back row of three white cups, a 2x2 block of lemons, a
# crate at the back.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.32" y="0.15" z="0.66" size="0.07"/>
  <object id="2" name="cup" color="blue" shape="cylinder" x="0.32" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="cup" color="blue" shape="cylinder" x="0.32" y="-0.15" z="0.66" size="0.07"/>
  <object id="4" name="cup" color="white" shape="cylinder" x="0.46" y="0.15" z="0.66" size="0.07"/>
  <object id="5" name="cup" color="white" shape="cylinder" x="0.46" y="0.00" z="0.66" size="0.07"/>
  <object id="6" name="cup" color="white" shape="cylinder" x="0.46" y="-0.15" z="0.66" size="0.07"/>
  <object id="7" name="lemon" color="yellow" shape="sphere" x="0.30" y="-0.32" z="0.66" size="0.07"/>
  <object id="8" name="lemon" color="yellow" shape="sphere" x="0.30" y="-0.46" z="0.66" size="0.07"/>
  <object id="9" name="lemon" color="yellow" shape="sphere" x="0.44" y="-0.32" z="0.66" size="0.07"/>
  <object id="10" name="lemon" color="yellow" shape="sphere" x="0.44" y="-0.46" z="0.66" size="0.07"/>
  <object id="11" name="crate" color="brown" shape="box" x="0.78" y="0.10" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    from sortbot.scene import parse_map

    return parse_map(_SHELF)


def test_a_row_counts_every_colour_of_the_kind(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    first, *rest = talk(session_en, "place the white cup from the front row in the crate", "hm, then the blue one on the right", "yes", scene=shelf, learn=False)  # fmt: skip
    assert first.act == "mismatch" and {"Obj_color", "Obj_location"} <= set(first.slots)
    assert _moved(rest) == ([3], 11)


def test_a_row_past_the_last_asks_about_the_place(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    first, *rest = talk(session_en, "take the white cup from the fourth row and put it in the crate", "the second row, on the left then", "yes", scene=shelf, learn=False)  # fmt: skip
    assert first.act == "mismatch" and first.slots == ("Obj_location",)
    assert _moved(rest) == ([4], 11)


@pytest.mark.parametrize(("answer", "expected"), [("the back one", 9), ("the front one", 7)])
def test_an_answer_to_a_tie_narrows_within_it(
    session_en: SessionFactory, shelf: SemanticMap, answer: str, expected: int
) -> None:
    first, *rest = talk(
        session_en,
        "put the lemon on the left in the crate",
        answer,
        "yes",
        scene=shelf,
        learn=False,
    )
    assert first.act == "mismatch" and "cannot tell" in first.text
    assert _moved(rest) == ([expected], 11)


def test_middle_of_a_row_is_judged_in_the_row(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    replies = talk(
        session_en,
        "move the blue cup in the middle of the front row to the crate",
        "yes",
        scene=shelf,
        learn=False,
    )
    assert _moved(replies) == ([2], 11)


# -- fragments answer what was asked ----------------------------------------------------------


def test_the_one_in_a_container_answers_which_one(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    first, answer = talk(
        session_en, "where's the pear?", "the one in the crate", scene=pantry, learn=False
    )
    assert first.act == "mismatch"
    assert answer.act == "inform" and answer.answer == {"objects": [10]}


def test_a_colour_answers_which_container(session_en: SessionFactory, pantry: SemanticMap) -> None:
    first, answer = talk(
        session_en, "what is inside the basket?", "the white one", scene=pantry, learn=False
    )
    assert first.act == "ask" and first.slots[0] in ("location", "Des_location")
    assert answer.act == "inform" and answer.answer == {"objects": [11]}


def test_somewhere_leaves_the_destination_to_ask(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    first, *rest = talk(
        session_en, "put the red mug somewhere", "in the crate", "yes", scene=pantry, learn=False
    )
    assert first.act == "ask" and any(s.startswith("Des_") for s in first.slots)
    assert _moved(rest) == ([3], 9)


def test_the_back_row_of_a_kind_is_all_of_it(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    replies = talk(
        session_en, "move the back row of cups to the crate", "yes", scene=shelf, learn=False
    )
    assert _moved(replies) == ([4, 5, 6], 11)


# -- corrections replace: "the other one" ------------------------------------------------------


def test_the_other_object_after_no_drops_the_withdrawn_colour(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    replies = talk(session_en, "put the red mug in the yellow basket", "no", "the basket is right, it's the other mug I want", "yes", scene=pantry, learn=False)  # fmt: skip
    assert "blue instead of red" in replies[2].text
    assert _moved(replies) == ([4], 7)


def test_the_other_container_after_no_drops_its_colour(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    replies = talk(session_en, "put the blue mug in the yellow basket", "no", "oops, the other basket", "yes", scene=pantry, learn=False)  # fmt: skip
    assert _moved(replies) == ([4], 8)


def test_the_other_one_named_in_apposition(session_en: SessionFactory, pantry: SemanticMap) -> None:
    replies = talk(session_en, "put the blue mug in the white basket", "no, hang on, the other one, the yellow basket", "yes", scene=pantry, learn=False)  # fmt: skip
    assert _moved(replies) == ([4], 7)


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("put the lemon at the back on the right in the crate", 10),
        ("the lemon on the left at the front goes in the crate", 7),
        ("the white cup on the right goes into the crate", 6),
    ],
)
def test_two_place_phrases_combine(
    session_en: SessionFactory, shelf: SemanticMap, line: str, expected: int
) -> None:
    assert _moved(talk(session_en, line, "yes", scene=shelf, learn=False)) == ([expected], 11)


def test_a_relative_clause_gives_the_place(session_en: SessionFactory, pantry: SemanticMap) -> None:
    replies = talk(
        session_en, "move the pear that's nearer into the crate", "yes", scene=pantry, learn=False
    )
    assert _moved(replies) == ([1], 9)


# -- two readings: ripe and unripe; substitutes -----------------------------------------------

_RIPE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="tomato" color="red" shape="sphere" x="0.32" y="0.10" z="0.66" size="0.07"/>
  <object id="2" name="tomato" color="green" shape="sphere" x="0.45" y="0.10" z="0.66" size="0.07"/>
  <object id="3" name="banana" color="green" shape="cylinder" x="0.35" y="-0.12" z="0.66" size="0.18"/>
  <object id="4" name="banana" color="yellow" shape="cylinder" x="0.50" y="-0.12" z="0.66" size="0.18"/>
  <object id="5" name="bowl" color="white" shape="box" x="0.75" y="0.00" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def ripe() -> SemanticMap:
    from sortbot.scene import parse_map

    return parse_map(_RIPE)


@pytest.mark.parametrize(
    ("lines", "expected"),
    [
        (("put the ripe tomato in the bowl", "yes"), [1]),
        (("put the unripe tomato in the bowl", "yes"), [2]),
        (("put the ripe banana in the bowl", "yes"), [4]),
        (("put the ripe ones in the bowl", "both of them", "yes"), [1, 4]),
    ],
)
def test_ripe_is_any_colour_but_unripe_green(
    session_en: SessionFactory, ripe: SemanticMap, lines: tuple[str, ...], expected: list[int]
) -> None:
    assert _moved(talk(session_en, *lines, scene=ripe, learn=False)) == (expected, 5)


def test_furthest_to_the_left_is_the_leftmost(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    replies = talk(
        session_en,
        "put the white cup furthest to the left into the crate",
        "yes",
        scene=shelf,
        learn=False,
    )
    assert _moved(replies) == ([4], 11)


def test_a_named_substitute_drops_the_colour_nothing_had(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    first, *rest = talk(
        session_en,
        "move the purple one to the crate",
        "no purple? then the ball",
        "yes",
        scene=pantry,
        learn=False,
    )
    assert first.act == "mismatch"
    assert _moved(rest) == ([6], 9)


# -- beyond the paper: shared destinations, undo of several, ordinals ------------------------


def test_two_objects_share_one_destination(session_en: SessionFactory, pantry: SemanticMap) -> None:
    first, done = talk(
        session_en, "put the blue mug and the ball into the crate", "yes", scene=pantry, learn=False
    )
    assert first.act == "confirm" and "first" in first.text  # both named when confirming
    assert [(i.objects, i.to) for i in first.intentions] == [((4, 6), 9)]  # one intention
    assert [(i.objects, i.to) for i in done.intentions] == [((4, 6), 9)]


def test_undo_returns_every_part_of_several_commands(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    s = session_en(scene=pantry, learn=False)
    s.step("put the red mug in the yellow basket and the ball in the white basket")
    s.step("yes")
    did = s.step("what have you done?")
    assert did.answer == {"objects": [3, 6]}
    undo = s.step("put them back")
    assert undo.act == "confirm"
    assert [(i.act, i.objects, i.to) for i in undo.intentions] == [
        ("return", (6,), 8),
        ("return", (3,), 7),
    ]
    assert s.step("yes").act == "execute"
    assert s.step("undo that").answer == {"objects": []}  # nothing left to undo


def test_an_ordinal_without_a_side_counts_from_the_left_and_says_so(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    first, done = talk(
        session_en, "put the second white cup in the crate", "yes", scene=shelf, learn=False
    )
    assert "second from the left" in first.text
    assert _moved([done]) == ([5], 11)


# -- a container told by what is in it -------------------------------------------------------


@pytest.mark.parametrize(
    "lines",
    [
        ("put the ball in the basket with the lime", "yes"),
        ("put the ball into the basket that has the lime in it", "yes"),
        ("put the ball into the basket containing the lime", "yes"),
        ("put the ball in a basket", "the one the lime is in", "yes"),
        ("put the ball in a basket", "the same one as the lime", "yes"),
    ],
)
def test_a_container_named_by_its_contents(
    session_en: SessionFactory, pantry: SemanticMap, lines: tuple[str, ...]
) -> None:
    assert _moved(talk(session_en, *lines, scene=pantry, learn=False)) == ([6], 8)


def test_with_and_no_other_object_brings_it_along(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    assert _moved(
        talk(session_en, "into the crate with the ball, please", "yes", scene=pantry, learn=False)
    ) == (
        [6],
        9,
    )


# -- words that change the meaning are understood or said back ------------------------------


@pytest.mark.parametrize(
    ("line", "word"),
    [
        ("move the pear or the ball to the crate", "or"),
        ("put the red mug in the crate unless it is full", "unless"),
        ("put the blue mug in the white basket only if it fits", "only if"),
    ],
)
def test_an_unhandled_meaning_word_is_said_back_and_nothing_moves(
    session_en: SessionFactory, pantry: SemanticMap, line: str, word: str
) -> None:
    (r,) = talk(session_en, line, scene=pantry, learn=False)
    assert r.act == "ask" and not r.intentions and f"'{word}'" in r.text


def test_polite_if_and_repair_or_change_nothing(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    (r,) = talk(
        session_en,
        "if you could, put the ball, or rather the red mug, in the crate",
        scene=pantry,
        learn=False,
    )
    assert r.act == "confirm" and _moved([r]) == ([3], 9)


def test_exclusion_by_place(session_en: SessionFactory, shelf: SemanticMap) -> None:
    (r,) = talk(
        session_en,
        "all the white cups except the one on the far left go in the crate",
        scene=shelf,
        learn=False,
    )
    assert r.act == "confirm" and _moved([r]) == ([5, 6], 11)


def test_far_left_before_a_noun_is_the_leftmost(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (r,) = talk(session_en, "put the far right white cup into the crate", scene=shelf, learn=False)
    assert r.act == "confirm" and _moved([r]) == ([6], 11)


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("put the cup on the right in the back row into the crate", [6]),
        ("put the last cup in the front row in the crate", [3]),
        ("move the middle cup of the last row to the crate", [5]),
        ("move the last blue cup from the left to the crate", [3]),
    ],
)
def test_rows_with_a_side_and_the_last(
    session_en: SessionFactory, shelf: SemanticMap, line: str, expected: list[int]
) -> None:
    assert _moved(talk(session_en, line, "yes", scene=shelf, learn=False)) == (expected, 11)


def test_a_row_without_a_name_counts_the_rows_of_that_kind(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    first, answer = talk(
        session_en,
        "where is the white one?",
        "the left one in the second row",
        scene=shelf,
        learn=False,
    )
    assert first.act == "mismatch"
    assert answer.act == "inform" and answer.answer == {"objects": [4]}


def test_everything_is_worded_as_objects(session_en: SessionFactory, shelf: SemanticMap) -> None:
    (r,) = talk(
        session_en, "put everything except the cups into the crate", scene=shelf, learn=False
    )
    assert r.act == "confirm" and _moved([r]) == ([7, 8, 9, 10], 11)
    assert "everythings" not in r.text and "objects" in r.text


@pytest.mark.parametrize(
    "lines",
    [
        (
            "put the red mug into the yellow basket on the right",
            "oh, it's on the other side",
            "yes",
        ),
        ("put the red mug into the basket on the right", "no", "the opposite side", "yes"),
    ],
)
def test_the_other_side_flips_the_direction(
    session_en: SessionFactory, pantry: SemanticMap, lines: tuple[str, ...]
) -> None:
    assert _moved(talk(session_en, *lines, scene=pantry, learn=False)) == ([3], 7)


def test_a_quantity_in_apposition_is_the_objects_quantity(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    (r,) = talk(
        session_en, "put the white cups, all of them, into the crate", scene=shelf, learn=False
    )
    assert r.act == "confirm" and _moved([r]) == ([4, 5, 6], 11)


def test_two_names_joined_answer_which_ones(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    _, second, done = talk(
        session_en,
        "put the two orange things into the crate",
        "the orange and the ball",
        "yes",
        scene=pantry,
        learn=False,
    )
    assert second.act == "confirm" and "an orange ball" in second.text
    assert _moved([done]) == ([5, 6], 9)


def test_a_question_about_two_kinds_counts_both(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    (r,) = talk(session_en, "how many mugs and balls are there?", scene=pantry, learn=False)
    assert r.act == "inform" and r.answer == {"count": 3}
    assert "mug" in r.text and "ball" in r.text


def test_a_question_about_two_containers_is_said_back(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    (r,) = talk(session_en, "what is in the white basket and the crate?", scene=pantry, learn=False)
    assert r.act == "ask" and r.answer is None and "did not understand" in r.text


def test_but_not_after_a_plural_excludes(session_en: SessionFactory, shelf: SemanticMap) -> None:
    (r,) = talk(
        session_en,
        "put the blue cups but not the one on the right in the crate",
        scene=shelf,
        learn=False,
    )
    assert r.act == "confirm" and _moved([r]) == ([2], 11)


# -- an undo with a new instruction in the same utterance -------------------------------------


@pytest.mark.parametrize(
    ("line", "then"),
    [
        ("No, put it back and put it in the white basket instead", ((3,), 8)),
        ("undo that, then move it into the crate", ((3,), 9)),
        ("undo that, I meant the white basket", ((3,), 8)),
        ("put it back. The ball goes in the crate", ((6,), 9)),
        ("put it back and then put the blue mug in the white basket", ((4,), 8)),
    ],
)
def test_undo_with_a_second_instruction_is_the_first_of_two_parts(
    session_en: SessionFactory, pantry: SemanticMap, line: str, then: tuple[tuple[int], int]
) -> None:
    # issue 9 §2: both parts confirmed together ("first …, then …"), executed in order
    s = session_en(scene=pantry, learn=False)
    s.step("put the red mug in the yellow basket")
    assert s.step("yes").act == "execute"
    r = s.step(line)
    assert r.act == "confirm" and "first take" in r.text and ", then " in r.text, r.text
    parts = [(i.act, i.objects, i.to) for i in r.intentions]
    assert parts == [("return", (3,), 7), ("sort", *then)]
    done = s.step("yes")
    assert done.act == "execute" and [(i.act, i.objects) for i in done.intentions] == [
        ("return", (3,)),
        ("sort", then[0]),
    ]
    assert s.step("what did you just do?").answer == {"objects": list(then[0])}


def test_undo_with_a_second_part_that_needs_more_asks_before_anything_moves(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    s = session_en(scene=pantry, learn=False)
    s.step("put the red mug in the yellow basket")
    s.step("yes")
    ask = s.step("return it, and take the ball as well")  # where the ball goes is not said
    assert ask.act == "ask" and ask.intention is None and "Des_name" in ask.slots
    r = s.step("into the crate")
    assert [(i.act, i.objects, i.to) for i in r.intentions] == [
        ("return", (3,), 7),
        ("sort", (6,), 9),
    ]
    assert s.step("no").act == "ask"  # the whole plan is called off
    assert s.step("put it back").intentions[0].act == "return"  # the undo alone is still there


def test_a_refused_undo_then_plan_leaves_the_table_as_it_is(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    s = session_en(scene=pantry, learn=False)
    s.step("put the red mug in the yellow basket")
    s.step("yes")
    s.step("undo that, I meant the white basket")
    s.step("no")
    # the next request is read against the scene, not the table as the undo would leave it
    r = s.step("put the ball in the crate")
    assert [(i.act, i.objects, i.to) for i in r.intentions] == [("sort", (6,), 9)]


@pytest.mark.parametrize(
    ("line", "reading"),
    [
        ("put the red mug back", "undo"),  # "put … back" around what was moved
        ("could you put the red one back where it was", "undo"),
        ("take it out again", "undo"),
        ("put the blue mug back", "said back"),  # the blue mug was never moved
        ("put the pear at the back in the crate", "sort"),  # "back" is a place here
        ("put the pear that's furthest back in the crate", "sort"),  # a place, by degree
        ("take the pear farther back into the crate", "sort"),
        ("put the ball in the back crate", "sort"),
    ],
)
def test_put_something_back_names_what_goes_back(
    session_en: SessionFactory, pantry: SemanticMap, line: str, reading: str
) -> None:
    s = session_en(scene=pantry, learn=False)
    s.step("put the red mug in the yellow basket")
    s.step("yes")
    r = s.step(line)
    acts = [i.act for i in r.intentions]
    if reading == "undo":
        assert r.act == "confirm" and acts == ["return"], r.text
    elif reading == "said back":
        assert r.act == "ask" and not acts and "blue mug" in r.text, r.text
    else:
        assert r.act == "confirm" and acts == ["sort"] and r.intentions[0].to == 9, r.text


@pytest.mark.parametrize("line", ["No, put it back please", "undo that, thanks", "put it back!"])
def test_undo_with_only_politeness_is_an_undo(
    session_en: SessionFactory, pantry: SemanticMap, line: str
) -> None:
    s = session_en(scene=pantry, learn=False)
    s.step("put the red mug in the yellow basket")
    s.step("yes")
    r = s.step(line)
    assert r.act == "confirm" and [i.act for i in r.intentions] == ["return"]


# -- comparatives of place: the extreme one of the group named ---------------------------------


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("put the closer of the two pears in the crate", "yes"), ([1], 9)),
        (("move the nearer green pear into the crate", "yes"), ([1], 9)),
        (("put the closer mug in the crate", "yes"), ([3], 9)),  # same x: by distance
        (("put the mug further to the right in the crate", "yes"), ([4], 9)),
        (("put the mug that is more to the left in the crate", "yes"), ([3], 9)),
        (("put the mug in the crate", "the one farther right", "yes"), ([4], 9)),
    ],
)
def test_a_comparative_of_place_picks_the_extreme_of_the_group(
    session_en: SessionFactory,
    pantry: SemanticMap,
    lines: tuple[str, ...],
    moved: tuple[list[int], int],
) -> None:
    assert _moved([talk(session_en, *lines, scene=pantry, learn=False)[-1]]) == moved


def test_a_bare_answer_to_which_container_after_two_refusals_names_the_container(
    session_en: SessionFactory, pantry: SemanticMap
) -> None:
    replies = talk(session_en, "put the red mug in the yellow basket", "no", "the red mug", "no", "the white one over on the right", "yes", scene=pantry, learn=False)  # fmt: skip
    assert "container" in replies[3].text
    assert _moved(replies) == ([3], 8)


_TWO_LIMES = _PANTRY.replace(
    "</semantic_map>",
    '  <object id="12" name="lime" color="green" shape="sphere" x="0.62" y="-0.05" z="0.66"'
    ' size="0.05"/>\n</semantic_map>',
)


@pytest.mark.parametrize(
    "answer", ["the one on the table", "the lime on the table", "on the table"]
)
def test_which_one_answered_by_on_the_table_means_not_in_a_container(
    session_en: SessionFactory, answer: str
) -> None:
    from sortbot.scene import parse_map

    asked, told = talk(
        session_en, "Where is the lime?", answer, scene=parse_map(_TWO_LIMES), learn=False
    )
    assert "two limes" in asked.text
    assert told.act == "inform" and told.answer == {"objects": [12]}


@pytest.mark.parametrize(
    ("lines", "count"),
    [
        (("How many mugs are there in the front row?",), 2),
        (("how many things are in the front row?",), 3),
        (("How many are there in the front row?",), 3),
    ],
)
def test_a_row_in_a_question_is_where_the_objects_stand_not_a_container(
    session_en: SessionFactory, pantry: SemanticMap, lines: tuple[str, ...], count: int
) -> None:
    last = talk(session_en, *lines, scene=pantry, learn=False)[-1]
    assert last.act == "inform" and last.answer == {"count": count}, last.text


@pytest.mark.parametrize(
    "answer",
    [
        "not green, sorry, the one on the right",
        "not the green one, the one on the right",
        "no, not green, the right one",
    ],
)
def test_a_rejected_attribute_is_withdrawn(
    session_en: SessionFactory, pantry: SemanticMap, answer: str
) -> None:
    asked, told = talk(session_en, "Where is the green mug?", answer, scene=pantry, learn=False)
    assert asked.act == "mismatch"
    assert told.act == "inform" and told.answer == {"objects": [4]}, told.text


_FRUIT_BOX = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.40" y="0.10" z="0.67" size="0.09"/>
  <object id="2" name="apple" color="green" shape="sphere" x="0.50" y="0.00" z="0.66" size="0.065"/>
  <object id="3" name="pear" color="yellow" shape="sphere" x="0.40" y="-0.10" z="0.67" size="0.09"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.42" y="0.40" z="0.65" size="0.30"/>
  <object id="7" name="box" color="white" shape="box" x="0.42" y="-0.40" z="0.65" size="0.30"/>
</semantic_map>
"""


def test_a_missing_place_replaced_holds_for_both_joined_parts(
    session_en: SessionFactory,
) -> None:
    """ "the red apple and the yellow pear in the bin" - "no bin? then the basket": both go
    there (the second part no longer complains about the bin again)."""
    from sortbot.scene import parse_map

    replies = talk(
        session_en,
        "put the red apple and the yellow pear in the bin",
        "no bin? then the basket",
        scene=parse_map(_FRUIT_BOX),
    )
    assert replies[-1].act == "confirm", [r.text for r in replies]
    assert {i.to for i in replies[-1].intentions} == {6}, replies[-1].text
    assert {o for i in replies[-1].intentions for o in i.objects} == {1, 3}
