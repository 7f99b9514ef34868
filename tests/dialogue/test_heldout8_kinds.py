"""The kinds of failure heldout8 showed (issue 9 §1), each with sentences of our own on scenes
of our own, then the heldout8 episode itself.

English: a motion verb's bare place describes its object ("move the cucumber on the right"),
"but only …" narrows what came before (no exclusion), an ordinal picks one even without an
article ("second pen from the right into …"), a count with a participle of position ("the three
lying on the table"), phrasal sorting verbs ("tidy up", "clean up", "put away"), and a verb with
two object phrases and no destination ("put the knife and the red lid away"). Chinese (the zh
lane's fixes, on a scene of ours): 盘子 of a plate and a tray, 桶 of a bucket and a bin (the
question between the two names them apart: 水桶 or 垃圾桶), 把 as a measure word (那把叉子,
几把), a place said after a thing named as one (那个黄梨，左边的)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot.eval.episodes import Episode, read_episodes
from sortbot.eval.runner import Resources, make_robot
from sortbot.eval.user import play
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

_HELDOUT8 = Path(__file__).resolve().parents[2] / "data" / "heldout8"

#: Two mugs both right of the centre (1 red, 2 blue: "the mug on the left" is 1), two green
#: bottles (3 big, 4 small), a plate, a spoon, a back row of cups (7 red, 8 yellow, 9 red), a
#: basket (10, left) and a white box (11, right).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="red" shape="cylinder" x="0.30" y="-0.05" z="0.67" size="0.09"/>
  <object id="2" name="mug" color="blue" shape="cylinder" x="0.30" y="-0.20" z="0.67" size="0.09"/>
  <object id="3" name="bottle" color="green" shape="cylinder" x="0.45" y="0.25" z="0.72" size="0.20"/>
  <object id="4" name="bottle" color="green" shape="cylinder" x="0.45" y="0.10" z="0.68" size="0.12"/>
  <object id="5" name="plate" color="white" shape="box" x="0.50" y="-0.15" z="0.63" size="0.20"/>
  <object id="6" name="spoon" color="silver" shape="box" x="0.30" y="0.20" z="0.63" size="0.15"/>
  <object id="7" name="cup" color="red" shape="cylinder" x="0.65" y="0.20" z="0.67" size="0.08"/>
  <object id="8" name="cup" color="yellow" shape="cylinder" x="0.65" y="0.00" z="0.67" size="0.08"/>
  <object id="9" name="cup" color="red" shape="cylinder" x="0.65" y="-0.20" z="0.67" size="0.08"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.45" y="0.55" z="0.65" size="0.26"/>
  <object id="11" name="box" color="white" shape="box" x="0.45" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""

#: Plates (1 big white, 2 small red) beside a blue tray (9), two spoons, a knife, apples (6, 7
#: red, 8 green), a yellow bucket (10, left) and a grey bin (11, right).
_KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="plate" color="white" shape="box" x="0.35" y="0.25" z="0.63" size="0.20"/>
  <object id="2" name="plate" color="red" shape="box" x="0.35" y="-0.20" z="0.63" size="0.14"/>
  <object id="3" name="spoon" color="silver" shape="box" x="0.50" y="0.20" z="0.63" size="0.15"/>
  <object id="4" name="spoon" color="silver" shape="box" x="0.50" y="0.05" z="0.63" size="0.15"/>
  <object id="5" name="knife" color="black" shape="box" x="0.50" y="-0.15" z="0.63" size="0.20"/>
  <object id="6" name="apple" color="red" shape="sphere" x="0.65" y="0.10" z="0.66" size="0.08"/>
  <object id="7" name="apple" color="red" shape="sphere" x="0.65" y="-0.05" z="0.66" size="0.08"/>
  <object id="8" name="apple" color="green" shape="sphere" x="0.65" y="-0.20" z="0.66" size="0.08"/>
  <object id="9" name="tray" color="blue" shape="box" x="0.80" y="0.30" z="0.65" size="0.26"/>
  <object id="10" name="bucket" color="yellow" shape="box" x="0.40" y="0.60" z="0.65" size="0.24"/>
  <object id="11" name="bin" color="grey" shape="box" x="0.40" y="-0.60" z="0.65" size="0.24"/>
</semantic_map>
"""

#: The same without the bucket and the plates: 桶 is the bin, 盘子 the tray, where only they are.
_KITCHEN_ONE_EACH = "\n".join(
    line
    for line in _KITCHEN.splitlines()
    if 'name="bucket"' not in line and 'name="plate"' not in line
)


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return parse_map(_KITCHEN)


@pytest.fixture(scope="module")
def resources() -> Resources:
    return Resources()


def _episode(lang: str, ident: str) -> Episode:
    episodes, bad = read_episodes(_HELDOUT8 / f"{lang}.jsonl")
    assert not bad
    return next(e for e in episodes if e.id == ident)


# -- en: a motion verb's bare place is the object's -------------------------------------------
@pytest.mark.parametrize(
    ("say", "answer", "moved", "to"),
    [
        ("Move the mug on the left.", "the basket", {1}, 10),  # both mugs right of the centre
        ("Shift the cup on the right.", "the box", {9}, 11),
        ("Carry the bottle on the right, please.", "into the basket", {4}, 10),
    ],
)
def test_a_motion_verbs_bare_place_describes_its_object(
    session_en: SessionFactory,
    desk: SemanticMap,
    say: str,
    answer: str,
    moved: set[int],
    to: int,
) -> None:
    first, *rest = talk(session_en, say, answer, scene=desk)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    confirmed(rest, moved, to)


def test_after_put_a_bare_place_still_says_where_it_goes(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "put the mug on the left" (no container named): the left container, and which mug?"""
    (reply,) = talk(session_en, "Put the mug on the left.", scene=desk)
    assert reply.act == "mismatch" and "Obj_location" in reply.slots, reply.text


# -- en: "but only …" narrows ------------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("Put the cups in the box, but only the red ones.",), {7, 9}, 11),
        (("Take the bottles, but just the small one.", "the box"), {4}, 11),
        (("Move the cups to the basket, but only the two on the left.",), {7, 8}, 10),
        (("Put the cups in the box, only the yellow one.",), {8}, 11),
    ],
)
def test_but_only_narrows_what_came_before(
    session_en: SessionFactory,
    desk: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_en, *lines, scene=desk), moved, to)


def test_but_not_still_leaves_out(session_en: SessionFactory, desk: SemanticMap) -> None:
    replies = talk(session_en, "Put the cups in the box, but not the yellow one.", scene=desk)
    confirmed(replies, {7, 9}, 11)


def test_several_ones_after_a_container_are_things(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    """ "in the white box, the red ones": "ones" (several) is no second name for the box."""
    replies = talk(session_en, "Put the cups in the white box, only the red ones.", scene=desk)
    confirmed(replies, {7, 9}, 11)


# -- en: an ordinal picks one, article or not ----------------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("Third cup from the left into the box.", {9}, 11),
        ("Second cup from the right in the basket.", {8}, 10),
        ("First mug from the left into the box", {1}, 11),
        ("Put the 2nd cup from the left into the box", {8}, 11),  # an ordinal in digits
        ("3RD cup from the right into the basket", {7}, 10),
    ],
)
def test_an_ordinal_without_article_picks_one(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_en, say, scene=desk), moved, to)


def test_a_bare_plural_still_leaves_the_number_open(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    (reply,) = talk(session_en, "Cups into the box.", scene=desk)
    assert reply.act == "ask" and reply.slots == ("Obj_qty",), reply.text


# -- en: a count and where it lies --------------------------------------------------------------
@pytest.mark.parametrize(
    "answer",
    [
        "fine, the three sitting on the table",
        "ok, the three lying there",
        "the three standing here",
    ],
)
def test_a_count_with_a_participle_of_position_answers_how_many(
    session_en: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    first, *rest = talk(session_en, "Put five cups in the box.", answer, scene=desk)
    assert first.act == "mismatch" and first.slots == ("Obj_qty",), first.text
    confirmed(rest, {7, 8, 9}, 11)


def test_a_thing_lying_somewhere_is_where_it_is(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    replies = talk(session_en, "Put the cup standing on the right in the box", scene=desk)
    confirmed(replies, {9}, 11)


# -- en: phrasal sorting verbs ---------------------------------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Tidy up the red mug.", {1}),
        ("Could you clean up the bottles?", {3, 4}),
        ("Clear away the small bottle, please.", {4}),
        ("tidy the plate away", {5}),
    ],
)
def test_phrasal_sorting_verbs_ask_where(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    first, *rest = talk(session_en, say, "the basket", scene=desk)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    confirmed(rest, moved, 10)


# -- en: a verb with two objects and no destination ---------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("Move the red mug and the big bottle.", {1, 3}),
        ("Take the spoon and the plate", {5, 6}),
        ("Could you put away the plate and the blue mug?", {2, 5}),
    ],
)
def test_a_verb_with_two_objects_asks_one_destination(
    session_en: SessionFactory, desk: SemanticMap, say: str, moved: set[int]
) -> None:
    first, *rest = talk(session_en, say, "the box", scene=desk)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    confirmed(rest, moved, 11)


@pytest.mark.parametrize(
    "say",
    [
        "Put the plate, the spoon and the red mug in the box.",
        "Move the plate, the spoon, and the red mug to the box",
        "Put the plate, the spoon, the red mug in the box",
    ],
)
def test_a_list_of_objects_is_one_task_each(
    session_en: SessionFactory, desk: SemanticMap, say: str
) -> None:
    """The middle one of a list is no apposition to drop: every object listed goes."""
    confirmed(talk(session_en, say, scene=desk), {1, 5, 6}, 11)


def test_a_list_without_destination_asks_once(
    session_en: SessionFactory, desk: SemanticMap
) -> None:
    first, *rest = talk(
        session_en, "Put the plate, the spoon and the red mug away.", "the box", scene=desk
    )
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    confirmed(rest, {1, 5, 6}, 11)


# -- zh: a word of two kinds the scene both has --------------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把白色的盘子放到托盘上", {1}, 9),  # 盘子: the plate, the tray is 托盘
        ("红盘子扔到垃圾桶里", {2}, 11),
        ("把那个刀放到水桶里", {5}, 10),
    ],
)
def test_a_shared_word_names_its_own_concept_first(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=kitchen), moved, to)


def test_bucket_or_bin_is_asked_by_their_own_words(
    session_zh: SessionFactory, kitchen: SemanticMap
) -> None:
    """桶 of a bucket and a bin: the question names them apart (not "水桶还是桶")."""
    which, *rest = talk(session_zh, "把小盘子放进桶里", "垃圾桶", scene=kitchen)
    assert which.act == "ask" and "水桶" in which.text and "垃圾桶" in which.text, which.text
    confirmed(rest, {2}, 11)


def test_a_shared_word_names_the_one_the_scene_has(session_zh: SessionFactory) -> None:
    """Without a bucket 桶 is the bin, without plates 盘子 the tray."""
    scene = parse_map(_KITCHEN_ONE_EACH)
    confirmed(talk(session_zh, "把刀放进桶里", scene=scene), {5}, 11)
    (reply,) = talk(session_zh, "盘子里有几个苹果？", scene=scene)
    assert reply.act == "inform" and reply.answer is not None, reply.text
    assert reply.answer.get("count") == 0, reply.text


# -- zh: 把 as a measure word ------------------------------------------------------------------
def test_ba_counts_things_with_a_handle(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    (count,) = talk(session_zh, "桌上有几把勺子？", scene=kitchen)
    assert count.act == "inform" and count.answer == {"count": 2}, count.text
    confirmed(talk(session_zh, "把那把刀放进垃圾桶", scene=kitchen), {5}, 11)
    confirmed(talk(session_zh, "拿两把勺子放到托盘上", scene=kitchen), {3, 4}, 9)
    which, *rest = talk(session_zh, "把那把勺子放到水桶里", "一把，左边的", scene=kitchen)
    assert which.act == "mismatch" and "Obj_location" in which.slots, which.text
    confirmed(rest, {3}, 10)


# -- zh: a place said after a thing named as one -----------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved"),
    [("那个红苹果，右边的。", {7}), ("这个苹果，左边的", {6}), ("那个勺子，右边那个", {4})],
)
def test_a_place_after_a_thing_named_as_one_says_which(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, moved: set[int]
) -> None:
    first, *rest = talk(session_zh, say, "放到托盘上", scene=kitchen)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    confirmed(rest, moved, 9)


# -- the heldout8 episodes -------------------------------------------------------------------
@pytest.mark.parametrize(
    ("lang", "ident"),
    [
        ("en", "h8-en-1-013"),
        ("en", "h8-en-1-038"),
        ("en", "h8-en-2-016"),
        ("en", "h8-en-3-031"),
        ("en", "h8-en-3-036"),
        ("en", "h8-en-3-037"),
        ("en", "h8-en-3-038"),
        ("zh", "h8-zh-1-035"),
        ("zh", "h8-zh-1-036"),
        ("zh", "h8-zh-1-039"),
        ("zh", "h8-zh-2-031"),
        ("zh", "h8-zh-2-032"),
        ("zh", "h8-zh-2-036"),
        ("zh", "h8-zh-2-037"),
        ("zh", "h8-zh-3-027"),
        ("zh", "h8-zh-3-033"),
        ("zh", "h8-zh-3-036"),
        ("zh", "h8-zh-4-033"),
    ],
)
def test_heldout8_episode(resources: Resources, lang: str, ident: str) -> None:
    episode = _episode(lang, ident)
    result = play(episode, make_robot("proposed", episode, resources))
    assert result.correct, result.reason
