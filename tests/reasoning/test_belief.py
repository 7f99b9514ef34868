from __future__ import annotations

from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.belief import (
    Belief,
    Thing,
    build_belief,
    select_by_location,
    select_place,
    size_classes,
    vocabulary,
)
from sortbot.scene import SceneObject, SemanticMap


def test_platform_belief(platform: Belief) -> None:
    assert {t.id for t in platform.containers} == {6, 7}
    assert platform.get(1).size_class == "big"
    assert {platform.get(i).size_class for i in (2, 3, 4, 5)} == {"small"}
    assert all(t.inside is None for t in platform.items)


def test_chinese_map_values_are_canonical(lexicon: Lexicon) -> None:
    m = SemanticMap(
        (
            SceneObject(1, "苹果", "红色", "sphere", 0.4, 0.0, 0.66, 0.09),
            SceneObject(2, "篮子", "棕色", "box", 0.4, 0.4, 0.65, 0.3),
        )
    )
    b = build_belief(m, lexicon, {"basket"})
    assert b.get(1).name == "apple" and b.get(1).color == "red"
    assert b.get(2).container


def test_objects_inside_a_container(lexicon: Lexicon) -> None:
    m = SemanticMap(
        (
            SceneObject(1, "apple", "red", "sphere", 0.42, 0.38, 0.68, 0.07),
            SceneObject(2, "apple", "red", "sphere", 0.42, 0.0, 0.66, 0.07),
            SceneObject(3, "basket", "brown", "box", 0.42, 0.40, 0.65, 0.3),
        )
    )
    b = build_belief(m, lexicon, {"basket"})
    assert b.get(1).inside == 3 and b.get(2).inside is None
    assert [t.id for t in b.on_platform()] == [2]
    assert [t.id for t in b.inside(3)] == [1]


def test_size_classes_need_a_clear_gap() -> None:
    assert size_classes({1: 0.07, 2: 0.072}) == {1: None, 2: None}
    assert size_classes({1: 0.09, 2: 0.06, 3: 0.061, 4: 0.088}) == {
        1: "big",
        2: "small",
        3: "small",
        4: "big",
    }


def test_spatial_words_rank_candidates(platform: Belief) -> None:
    apples = platform.items
    assert [t.id for t in select_by_location(apples, "left", 1)] == [3]
    assert [t.id for t in select_by_location(apples, "right", 2)] == [4, 5]
    assert [t.id for t in select_by_location(apples, "front", 1)] == [4]
    assert [t.id for t in select_by_location(apples, "nearest", 1)] == [4]
    assert [t.id for t in select_by_location(apples, "middle", 1)] == [1]
    baskets = platform.containers
    assert [t.id for t in select_by_location(baskets, "left", 1)] == [6]
    assert select_by_location(baskets, "middle", 1) == ()
    assert select_by_location(apples, "left", 9) == ()


def _at(i: int, x: float, y: float) -> Thing:
    return Thing(i, "cup", "red", None, (x, y, 0.66), 0.07, False, None)


def test_two_directions_pick_the_thing_nearest_that_corner() -> None:
    # 4 is the leftmost by 2 cm, 3 is 13 cm further back: 3 is the back left one
    cups = (_at(3, 0.45, 0.18), _at(4, 0.32, 0.20), _at(5, 0.32, -0.25))
    assert [t.id for t in select_place(cups, "left", 1, also="back")] == [3]
    assert [t.id for t in select_place(cups, "left", 1, also="front")] == [4]
    assert [t.id for t in select_place(cups, "right", 1, also="front")] == [5]


def test_two_directions_that_do_not_separate_are_no_answer() -> None:
    # along the back-left diagonal 1 and 2 are the same distance: a tie
    cups = (_at(1, 0.40, 0.10), _at(2, 0.30, 0.20), _at(3, 0.30, -0.20))
    assert select_place(cups, "left", 1, also="back") == ()


def test_vocabulary_says_which_values_each_name_has(platform: Belief) -> None:
    v = vocabulary(platform)
    assert v.can_be("apple", "big") and v.can_be("apple", "green")
    assert not v.can_be("basket", "big") and not v.can_be("apple", "blue")
