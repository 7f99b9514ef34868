"""The kinds of English failure heldout7 showed (issue 9 §1), each with sentences of our own on
a scene of our own: a place that names no kind ("the one at the front left", "the block at the
front left, move it"), "tidy up" and its kin as verbs of putting away, a contrast that narrows
("the apples, but only the green one") rather than leaves out, and "some" that leaves the
number open (the robot asks how many)."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# front row (x 0.30), left to right: 1 red mug, 2 yellow lemon, 3 green can; middle row
# (x 0.50): 4 red apple, 5 green apple; at the back right (x 0.65): 6 yellow pear; a brown
# basket on the left, a white box on the right
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="red" shape="cylinder" x="0.30" y="0.25" z="0.67" size="0.09"/>
  <object id="2" name="lemon" color="yellow" shape="sphere" x="0.30" y="0.05" z="0.65" size="0.06"/>
  <object id="3" name="can" color="green" shape="cylinder" x="0.30" y="-0.20" z="0.66" size="0.07"/>
  <object id="4" name="apple" color="red" shape="sphere" x="0.50" y="0.20" z="0.66" size="0.07"/>
  <object id="5" name="apple" color="green" shape="sphere" x="0.50" y="-0.05" z="0.66" size="0.07"/>
  <object id="6" name="pear" color="yellow" shape="sphere" x="0.65" y="-0.20" z="0.66" size="0.07"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="8" name="box" color="white" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BASKET, BOX = 7, 8


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.act == "execute", [r.text for r in replies]
    assert last.intention is not None
    return sorted(last.intention.objects), last.intention.to


# -- a place with no kind named -----------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("the one at the front left, put it in the basket", "yes"), [1], BASKET),
        (("move the thing at the back right to the box", "yes"), [6], BOX),
        (("the one at the front right", "the basket", "yes"), [3], BASKET),
        (("the pear at the back right, move it", "the box", "yes"), [6], BOX),
        (("the apple on the left, could you move it", "into the box", "yes"), [4], BOX),
        (("take the one in the back left corner and put it in the box", "yes"), [4], BOX),
        (("the thing in the front right corner goes in the basket", "yes"), [3], BASKET),
    ],
)
def test_a_place_alone_names_the_thing_there(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    assert _moved(talk(session_en, *lines, scene=desk)) == (moved, to)


def test_a_place_that_several_share_asks_between_those(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """The can and the pear are both on the far right: the robot names those two (not any
    four things of the table) and asks, and a kind settles it."""
    first, *rest = talk(
        session_en, "the one on the far right", "the pear", "the box", "yes", scene=desk
    )
    assert first.act == "mismatch" and "Obj_name" in first.slots, first.text
    assert "can" in first.text and "pear" in first.text and "mug" not in first.text
    assert _moved(rest) == ([6], BOX)


# -- verbs of putting away --------------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("tidy up the red mug", "the basket", "yes"), [1], BASKET),
        (("could you clean up the apples please", "the box", "yes"), [4, 5], BOX),
        (("please tidy the lemon away into the box", "yes"), [2], BOX),
        (("clear away the green can", "into the basket", "yes"), [3], BASKET),
        (("can you tidy away the pear", "the white box", "yes"), [6], BOX),
    ],
)
def test_tidying_up_is_putting_away(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    assert _moved(talk(session_en, *lines, scene=desk)) == (moved, to)


def test_tidy_up_with_no_object_asks_which(session_en: SessionFactory, desk: SemanticMap) -> None:
    (reply,) = talk(session_en, "tidy up please", scene=desk)
    assert reply.act == "ask" and "Obj_name" in reply.slots, reply.text


# -- a contrast that narrows ------------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("I'd like the apples, but only the green one, in the box", "yes"), [5], BOX),
        (("put the apples in the basket, but just the red one", "yes"), [4], BASKET),
        (("the yellow things, but only the one at the back, into the box", "yes"), [6], BOX),
        (("the apples but only the red one", "the box", "yes"), [4], BOX),
    ],
)
def test_but_only_narrows_what_was_said(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    first, *_ = replies = talk(session_en, *lines, scene=desk)
    assert "except" not in first.text, first.text
    assert _moved(replies) == (moved, to)


def test_but_not_still_leaves_out(session_en: SessionFactory, desk: SemanticMap) -> None:
    replies = talk(session_en, "the apples but not the red one in the box", "yes", scene=desk)
    assert _moved(replies) == ([5], BOX)


# -- "some" leaves the number open ------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("grab some apples", "both", "the box", "yes"), [4, 5], BOX),
        (("put some of the yellow things in the basket", "the pear", "yes"), [6], BASKET),
        (("several apples in the box please", "the red one", "yes"), [4], BOX),
    ],
)
def test_some_asks_how_many(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    first, *_ = replies = talk(session_en, *lines, scene=desk)
    assert first.act == "ask" and first.slots == ("Obj_qty",), first.text
    assert _moved(replies) == (moved, to)


# -- a part of the request not on the table, withdrawn ------------------------------------------
# the desk has no blue apple and no banana
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        # the part that is there waits while the robot says the other is not
        (("the lemon and the blue apple", "forget the apple", "the box", "yes"), [2], BOX),
        (
            ("the lemon and the blue apple", "no blue one? just the lemon", "the box", "yes"),
            [2],
            BOX,
        ),
        (("the blue apple and the lemon", "never mind the apple", "the box", "yes"), [2], BOX),
        (
            ("I want the pear and a banana", "no banana then, just the pear", "the box", "yes"),
            [6],
            BOX,
        ),
        (("the mug and a banana", "skip the banana", "the basket", "yes"), [1], BASKET),
        # a destination said for both: the part that is there is proposed at once
        (
            ("put the lemon and the blue apple in the box", "forget about the apple", "yes"),
            [2],
            BOX,
        ),
        # a substitute for the missing part: both are moved
        (("the lemon and the blue apple", "the green one then", "the box", "yes"), [2, 5], BOX),
    ],
)
def test_a_part_not_on_the_table_is_said_back_then_withdrawn(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    first, *_ = replies = talk(session_en, *lines, scene=desk)
    assert first.act == "mismatch", first.text  # never a silent drop of the missing part
    assert "blue apple" in first.text or "banana" in first.text, first.text
    assert _moved(replies) == (moved, to)


def test_withdrawing_another_thing_is_not_a_withdrawal(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "forget the pear" names neither part: nothing is dropped, nothing moves."""
    replies = talk(session_en, "the lemon and the blue apple", "forget the pear", scene=desk)
    assert all(r.act not in ("confirm", "execute") for r in replies), [r.text for r in replies]


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("put the apples and the lemon in the box", "never mind the lemon", "yes"), [4, 5]),
        (("put the lemon and the pear in the box", "forget the pear", "yes"), [2]),
        (("put the lemon and the pear in the box", "no pear then", "yes"), [2]),
    ],
)
def test_a_part_withdrawn_while_confirming_leaves_the_rest(
    session_en: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: list[int]
) -> None:
    """The same withdrawal as 算了，积木不要了 (tests/dialogue/test_withdraw_zh.py): a kind taken
    back while several parts are confirmed drops that part only; the rest is confirmed again
    (the whole task was called off)."""
    replies = talk(session_en, *lines, scene=desk)
    assert replies[1].act == "confirm", replies[1].text
    assert _moved(replies) == (moved, BOX)


# -- echo, then a replacement ------------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("a watermelon", "no? ok then a pear", "the box", "yes"), [6], BOX),
        (("the kiwi", "alright then the lemon, any lemon", "the basket", "yes"), [2], BASKET),
        (("a banana please", "fine then the red apple", "the box", "yes"), [4], BOX),
        (("a banana please", "no banana? ok, the mug then", "the basket", "yes"), [1], BASKET),
    ],
)
def test_a_particle_then_a_replacement(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    """ "ok then a pear": the particle before "then" is no command of its own."""
    assert _moved(talk(session_en, *lines, scene=desk)) == (moved, to)


# -- a row corrected by where they all are ------------------------------------------------------
def test_they_are_all_in_front_withdraws_the_row(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "they're all at the back" says where the things are (no count, no "all of them"); the
    side said contradicts the front row, which is withdrawn; the next clause picks one."""
    replies = talk(
        session_en,
        "the apple in the front row",
        "oh, they're all at the back. the one on the far left then",
        "the basket",
        "yes",
        scene=desk,
    )
    assert "all instead of" not in replies[1].text, replies[1].text
    assert "front row" not in replies[-2].text, replies[-2].text
    assert _moved(replies) == ([4], BASKET)


def test_they_are_both_names_no_number(session_en: SessionFactory, desk: SemanticMap) -> None:
    replies = talk(
        session_en,
        "the apple in the back row",
        "oh, they're both in the middle row. the one on the right then",
        "the box",
        "yes",
        scene=desk,
    )
    assert "two instead of" not in replies[1].text, replies[1].text
    assert _moved(replies) == ([5], BOX)


# -- a rank counted in the group the user named -------------------------------------------------
# a front row of four cups, left to right: 1 red, 2 blue, 3 red, 4 white (no middle); a green
# cup behind; a basket on the left, a box on the right
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.32" y="0.24" z="0.66" size="0.08"/>
  <object id="2" name="cup" color="blue" shape="cylinder" x="0.32" y="0.08" z="0.66" size="0.08"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.32" y="-0.08" z="0.66" size="0.08"/>
  <object id="4" name="cup" color="white" shape="cylinder" x="0.32" y="-0.24" z="0.66" size="0.08"/>
  <object id="5" name="cup" color="green" shape="cylinder" x="0.55" y="0.10" z="0.66" size="0.08"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="7" name="box" color="white" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    "answer",
    ["the blue one, second from the left", "the blue one, the third from the right"],
)
def test_a_rank_with_a_colour_counts_in_the_row(session_en: SessionFactory, answer: str) -> None:
    """The front row has no middle; "the blue one, second from the left" counts the row's
    cups (one blue cup alone has no second)."""
    replies = talk(
        session_en,
        "put the cup in the middle of the front row into the box",
        answer,
        "yes",
        scene=parse_map(_CUPS),
    )
    assert _moved(replies) == ([2], 7)


# -- a number said by other words ---------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("second apple from the left into the box", "yes"), [5], BOX),  # no article: one
        (("put three apples in the box", "ok, the two lying on the table", "yes"), [4, 5], BOX),
        (("apples, but only the green one", "the box", "yes"), [5], BOX),
        (("the apples, the right one", "the basket", "yes"), [5], BASKET),
        # a verb said with the first of two things named: both, one destination
        (("put the mug and the green can away", "the basket", "yes"), [1, 3], BASKET),
    ],
)
def test_how_many_from_the_words(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    assert _moved(talk(session_en, *lines, scene=desk)) == (moved, to)


# -- a thing named by the container it is in ----------------------------------------------------
# kiwi 1 lies in the bowl, kiwi 2 on the table
_FRUIT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="kiwi" color="brown" shape="sphere" x="0.62" y="0.00" z="0.68" size="0.05"/>
  <object id="2" name="kiwi" color="brown" shape="sphere" x="0.32" y="0.10" z="0.66" size="0.05"/>
  <object id="3" name="strawberry" color="red" shape="cone" x="0.40" y="-0.10" z="0.65" size="0.04"/>
  <object id="6" name="bowl" color="white" shape="cylinder" x="0.62" y="0.00" z="0.65" size="0.20"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.35" y="0.55" z="0.65" size="0.26"/>
  <object id="8" name="box" color="blue" shape="box" x="0.35" y="-0.58" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("put the kiwi in the bowl into the basket", "yes"), [1], 7),
        (("take the kiwi from the bowl and put it in the box", "yes"), [1], 8),
        (("put the kiwi from the white bowl into the basket", "yes"), [1], 7),
        (("take the kiwi out of the bowl", "the box", "yes"), [1], 8),
        (("put the kiwi in the basket", "yes"), [2], 7),  # "in" with no later destination
    ],
)
def test_a_thing_in_a_container_is_taken_from_there(
    session_en: SessionFactory, lines: tuple[str, ...], moved: list[int], to: int
) -> None:
    """It was put into the bowl (the basket dropped), or the kiwi on the table was taken."""
    assert _moved(talk(session_en, *lines, scene=parse_map(_FRUIT))) == (moved, to)


def test_nothing_of_that_kind_in_the_container_moves_nothing(session_en: SessionFactory) -> None:
    (reply,) = talk(
        session_en, "the strawberry from the bowl into the box", scene=parse_map(_FRUIT)
    )
    assert reply.act == "mismatch", reply.text


# -- the group said first: "of the red cups, …" ---------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("of the red cups, put the left one in the box", "yes"), [1], 7),
        (("of the red cups, the one on the right goes in the basket", "yes"), [3], 6),
        (("from the red cups, take the right one", "the box", "yes"), [3], 7),
    ],
)
def test_a_group_said_first_keeps_its_colour(
    session_en: SessionFactory, lines: tuple[str, ...], moved: list[int], to: int
) -> None:
    assert _moved(talk(session_en, *lines, scene=parse_map(_CUPS))) == (moved, to)


def test_a_group_said_first_has_no_middle(session_en: SessionFactory) -> None:
    """Two red cups have no middle (the middle of the whole row does not count)."""
    (reply,) = talk(
        session_en, "of the red cups, put the middle one in the box", scene=parse_map(_CUPS)
    )
    assert reply.act == "mismatch", reply.text
    assert "blue" not in reply.text and "white" not in reply.text, reply.text


# -- "between the other two" is the one in the middle -------------------------------------------
_THREE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="3" name="strawberry" color="red" shape="cone" x="0.40" y="-0.10" z="0.65" size="0.04"/>
  <object id="4" name="strawberry" color="red" shape="cone" x="0.40" y="-0.20" z="0.65" size="0.04"/>
  <object id="5" name="strawberry" color="red" shape="cone" x="0.40" y="-0.30" z="0.65" size="0.04"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.35" y="0.55" z="0.65" size="0.26"/>
  <object id="8" name="box" color="blue" shape="box" x="0.35" y="-0.58" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    "say",
    [
        "the strawberry between the other two, into the box",
        "put the strawberry between the other strawberries in the box",
        "move the strawberry that is between the others into the box",
    ],
)
def test_between_the_other_two(session_en: SessionFactory, say: str) -> None:
    assert _moved(talk(session_en, say, "yes", scene=parse_map(_THREE))) == ([4], 8)


# -- what was understood, said back -------------------------------------------------------------
def test_a_number_changed_by_a_colour_names_the_objects(session_en: SessionFactory) -> None:
    """Three of four cups asked for, "the two red ones" answered: the robot says it now means
    two red cups (not only "two instead of three")."""
    replies = talk(
        session_en, "put three cups into the box", "the two red ones", scene=parse_map(_CUPS)
    )
    assert "two red cups instead of three cups" in replies[-1].text, replies[-1].text
    assert replies[-1].act == "confirm" and replies[-1].intention is not None
    assert sorted(replies[-1].intention.objects) == [1, 3]


def test_a_number_alone_is_said_as_a_number(session_en: SessionFactory) -> None:
    replies = talk(session_en, "put three cups into the box", "no, two", scene=parse_map(_CUPS))
    assert "two instead of three" in replies[-1].text, replies[-1].text
