"""Where a thing stands to a landmark (issue 9): the geometry in the robot frame, and the
matching that resolves the landmark in the scene first."""

from __future__ import annotations

import math

import pytest

from sortbot import data_dir
from sortbot.language.base import Landmark, Mention
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.belief import Belief, Thing, build_belief
from sortbot.reasoning.landmarks import (
    BESIDE_GAP,
    between,
    closest,
    gap,
    related,
    stands,
)
from sortbot.reasoning.matching import landmark_things, match_objects, sum_expobj
from sortbot.scene import read_map


def thing(i: int, x: float, y: float, size: float = 0.08, name: str = "apple") -> Thing:
    return Thing(i, name, "red", None, (x, y, 0.7), size, False, None)


@pytest.fixture(scope="module")
def scene(lexicon: Lexicon) -> Belief:
    smap = read_map(data_dir() / "scenes" / "landmarks.xml")
    return build_belief(smap, lexicon, {"bowl", "basket"})


def test_gap_is_between_surfaces_and_never_negative() -> None:
    a, b = thing(1, 0.3, 0.0, 0.1), thing(2, 0.3, 0.2, 0.1)
    assert gap(a, b) == pytest.approx(0.1)
    assert gap(a, thing(3, 0.3, 0.01, 0.1)) == 0.0


@pytest.mark.parametrize("angle", [0, 30, 44, 46, 60, 90, 134, 180, 226, 270, 316, 350])
def test_each_side_is_a_quarter_around_the_landmark(angle: int) -> None:
    """Robot frame: behind = +x, left = +y; exactly one side holds off the diagonals."""
    anchor = thing(9, 0.4, 0.0)
    r = math.radians(angle)
    t = thing(1, 0.4 + 0.2 * math.cos(r), 0.2 * math.sin(r))
    sides = [s for s in ("behind", "left_of", "front_of", "right_of") if stands(t, s, anchor)]
    expected = {0: "behind", 90: "left_of", 180: "front_of", 270: "right_of"}
    quarter = expected[min(expected, key=lambda a: min(abs(a - angle), 360 - abs(a - angle)))]
    assert sides == [quarter]


def test_beside_is_a_surface_gap_whatever_the_sizes() -> None:
    bowl = thing(9, 0.4, 0.3, size=0.3)
    near = thing(1, 0.4, 0.3 - 0.15 - 0.04 - BESIDE_GAP + 0.01)
    far = thing(2, 0.4, 0.3 - 0.15 - 0.04 - BESIDE_GAP - 0.01)
    assert stands(near, "beside", bowl) and not stands(far, "beside", bowl)


def test_between_needs_the_segment_and_nearness_to_it() -> None:
    a, b = thing(1, 0.3, 0.2), thing(2, 0.3, -0.2)
    assert between(thing(3, 0.35, 0.0), a, b)
    assert not between(thing(3, 0.3, 0.3), a, b)  # beyond one end
    assert not between(thing(3, 0.6, 0.0), a, b)  # too far off the line
    assert not between(thing(3, 0.3, 0.0), a, a)  # one landmark is no segment


def test_related_never_returns_a_landmark_nor_what_is_inside_it() -> None:
    bowl = Thing(9, "bowl", "white", None, (0.4, 0.3, 0.65), 0.2, True, None)
    inside = Thing(1, "egg", "white", None, (0.4, 0.3, 0.66), 0.05, False, 9)
    beside = thing(2, 0.4, 0.15)
    assert related((bowl, inside, beside), "beside", (bowl,)) == (beside,)


def test_closest_answers_only_when_one_is_clearly_nearer() -> None:
    lm = (thing(9, 0.4, 0.0),)
    a, b, c = thing(1, 0.4, 0.15), thing(2, 0.4, -0.151), thing(3, 0.4, 0.4)
    found = related((a, b, c), "nearest_to", lm)
    assert closest(found, "nearest_to", lm, 1) == ()  # a and b are as near
    assert set(closest(found, "nearest_to", lm, 2)) == {a, b}
    assert closest(related((a, c), "farthest_from", lm), "farthest_from", lm, 1) == (c,)


def test_a_landmark_may_need_its_own_colour(scene: Belief) -> None:
    blue = Landmark("beside", Mention(name="cup", names=frozenset({"cup"}), color="blue"))
    red_cups = sum_expobj(
        scene.on_platform(), Mention(name="cup", color="red", near=blue), scene.things
    )
    assert {t.id for t in red_cups} == {1, 3}


@pytest.mark.parametrize(
    ("relation", "landmark", "name", "ids"),
    [
        ("front_of", "bowl", "pear", {4}),
        ("behind", "bowl", "pear", {5}),
        ("beside", "basket", "apple", {9}),
        ("left_of", "lemon", "apple", {6}),
        ("right_of", "lemon", "apple", {8}),
    ],
)
def test_a_container_or_an_object_is_a_landmark(
    scene: Belief, relation: str, landmark: str, name: str, ids: set[int]
) -> None:
    lm = Landmark(relation, Mention(name=landmark, names=frozenset({landmark})))  # type: ignore[arg-type]
    m = match_objects(scene, Mention(name=name, near=lm), 1)
    assert {t.id for t in m.selected} == ids


def test_between_two_of_a_kind_and_between_two_kinds(scene: Belief) -> None:
    apples = Landmark("between", Mention(name="apple", names=frozenset({"apple"}), color="red"))
    assert [t.id for t in match_objects(scene, Mention(near=apples), 1).selected] == [7]
    cups = Landmark(
        "between",
        Mention(name="cup", names=frozenset({"cup"}), color="red"),
    )
    assert [t.id for t in match_objects(scene, Mention(name="cup", near=cups), 1).selected] == [2]


def test_an_unknown_landmark_resolves_to_nothing(scene: Belief) -> None:
    kettle = Landmark("beside", Mention(unknown_name="kettle"))
    assert landmark_things(scene.things, kettle) == ((), ())
    assert sum_expobj(scene.on_platform(), Mention(name="pear", near=kettle), scene.things) == ()
