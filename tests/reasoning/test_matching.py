"""Map matching, eqs. 14-16."""

from __future__ import annotations

from dataclasses import replace

from sortbot.reasoning.belief import Belief, Thing
from sortbot.reasoning.desire import ObjectSpec
from sortbot.reasoning.matching import (
    map_match,
    match_destination,
    match_objects,
    pick,
    relaxations,
    sum_expobj,
)

SMALL_GREEN = ObjectSpec(name="apple", names=frozenset({"apple"}), color="green", size="small")


def test_eq_16_values() -> None:
    assert map_match(2, 3) == 2 / 3
    assert map_match(2, 2) == 1
    assert map_match(2, 1) == 2
    assert map_match(0, 1) == 0
    assert map_match(3, "all") == 1 and map_match(0, "all") == 0
    assert map_match(2, None) is None


def test_the_papers_cases(platform: Belief) -> None:
    assert len(sum_expobj(platform.items, SMALL_GREEN)) == 2  # eq. 14
    assert match_objects(platform, SMALL_GREEN, 3).value == 2 / 3  # too few
    exact = match_objects(platform, SMALL_GREEN, 2)
    assert exact.value == 1 and {t.id for t in exact.selected} == {4, 5}
    many = match_objects(platform, SMALL_GREEN, 1)
    assert many.value == 2 and many.selected == ()
    chosen = match_objects(platform, ObjectSpec(**{**SMALL_GREEN.__dict__, "location": "left"}), 1)
    assert [t.id for t in chosen.selected] == [5]
    anyone = match_objects(platform, SMALL_GREEN, 1, any_choice=True)
    assert len(anyone.selected) == 1


def test_all_and_categories(platform: Belief) -> None:
    red = ObjectSpec(name="apple", names=frozenset({"apple"}), color="red")
    assert {t.id for t in match_objects(platform, red, "all").selected} == {1, 2, 3}
    anything = ObjectSpec(name="object", names=frozenset({"*"}))
    assert len(match_objects(platform, anything, "all").selected) == 5


def test_what_is_wrong_with_a_mismatch(platform: Belief) -> None:
    yellow = ObjectSpec(name="apple", names=frozenset({"apple"}), color="yellow")
    assert relaxations(platform, yellow, platform.items) == ["Obj_color"]
    big_green = ObjectSpec(name="apple", names=frozenset({"apple"}), color="green", size="big")
    assert set(relaxations(platform, big_green, platform.items)) == {"Obj_color", "Obj_size"}
    kiwi = ObjectSpec(unknown_name="kiwi")
    assert relaxations(platform, kiwi, platform.items) == ["Obj_name"]


def test_destinations(platform: Belief) -> None:
    basket = ObjectSpec(name="basket", names=frozenset({"basket"}))
    assert match_destination(platform, basket).selected is None  # two baskets: which one?
    right = match_destination(platform, ObjectSpec(**{**basket.__dict__, "location": "right"}))
    assert right.selected is not None and right.selected.id == 7
    middle = match_destination(platform, ObjectSpec(**{**basket.__dict__, "location": "middle"}))
    assert middle.location_failed
    only_side = match_destination(platform, ObjectSpec(location="left"))
    assert only_side.selected is not None and only_side.selected.id == 6
    assert match_destination(platform, ObjectSpec(unknown_name="bucket")).fitting == ()


def test_one_size_names_are_neither_big_nor_small(lexicon: object) -> None:
    from sortbot.language.lexicon import Lexicon
    from sortbot.reasoning.belief import build_belief
    from sortbot.scene import SceneObject, SemanticMap

    assert isinstance(lexicon, Lexicon)
    m = SemanticMap(
        (
            SceneObject(1, "cube", "blue", "box", 0.4, 0.0, 0.66, 0.06),
            SceneObject(2, "cube", "blue", "box", 0.5, 0.0, 0.66, 0.04),
            SceneObject(3, "car", "blue", "box", 0.4, 0.2, 0.66, 0.08),
            SceneObject(4, "lemon", "yellow", "ellipsoid", 0.4, -0.2, 0.66, 0.07),
        )
    )
    b = build_belief(m, lexicon, set())
    big_blue = ObjectSpec(color="blue", size="big")
    assert [t.id for t in sum_expobj(b.items, big_blue)] == [1]  # not the one-size car
    big_lemon = ObjectSpec(name="lemon", names=frozenset({"lemon"}), size="big")
    assert [t.id for t in sum_expobj(b.items, big_lemon)] == [4]  # nothing else fits: lenient


def test_a_kind_in_one_line_counts_the_tables_rows() -> None:
    """ "the pear in the second row": pears lie in one line behind a row of apples and
    tomatoes, so the table's rows count; a kind with rows of its own keeps counting them."""

    def thing(i: int, name: str, x: float, y: float) -> Thing:
        return Thing(i, name, "green", None, (x, y, 0.66), 0.07, False, None)

    table = (
        thing(1, "apple", 0.33, 0.2), thing(2, "tomato", 0.33, 0.0),
        thing(3, "pear", 0.48, 0.2), thing(4, "pear", 0.48, 0.06), thing(5, "pear", 0.48, -0.08),
        thing(6, "apple", 0.62, 0.1),
    )  # fmt: skip
    pear = ObjectSpec(name="pear", names=frozenset({"pear"}), row="front", row_rank=2)
    assert [t.id for t in sum_expobj(table, pear)] == [3, 4, 5]
    apple = ObjectSpec(name="apple", names=frozenset({"apple"}), row="front", row_rank=2)
    assert [t.id for t in sum_expobj(table, apple)] == [6]  # the apples' own second row
    third = ObjectSpec(name="pear", names=frozenset({"pear"}), row="front", row_rank=4)
    assert sum_expobj(table, third) == ()


def test_the_tables_row_counts_where_the_kind_lies_in_it() -> None:
    """ "the white tiles in the second row" (heldout26's 第二排的三张白色麻将): tiles lie in the
    table's second row and alone at the back, so the table's second row is meant, not the
    tiles' own second line; where the table's row holds none of the kind, its own rows count."""

    def thing(i: int, name: str, color: str, x: float, y: float) -> Thing:
        return Thing(i, name, color, None, (x, y, 0.66), 0.04, False, None)

    table = (
        thing(1, "marble", "red", 0.30, 0.2), thing(2, "marble", "blue", 0.30, 0.0),
        thing(3, "tile", "white", 0.45, 0.2), thing(4, "tile", "green", 0.45, 0.05),
        thing(5, "tile", "white", 0.45, -0.1), thing(6, "lime", "green", 0.45, -0.25),
        thing(7, "tile", "green", 0.73, 0.1),
    )  # fmt: skip
    white = ObjectSpec(
        name="tile", names=frozenset({"tile"}), color="white", row="front", row_rank=2
    )
    assert [t.id for t in sum_expobj(table, white)] == [3, 5]
    tiles = ObjectSpec(name="tile", names=frozenset({"tile"}), row="front", row_rank=2)
    assert [t.id for t in sum_expobj(table, tiles)] == [3, 4, 5]
    marbles = ObjectSpec(name="marble", names=frozenset({"marble"}), row="front", row_rank=2)
    assert sum_expobj(table, marbles) == ()  # one line of marbles: no second row of them


def test_a_word_for_any_thing_counts_the_rows_of_what_fits() -> None:
    """ "the red thing in the back row": red cups in front, a red can in the row of cans behind,
    bottles at the very back; the rows are those of the kinds that are red."""

    def thing(i: int, name: str, color: str, x: float, y: float) -> Thing:
        return Thing(i, name, color, None, (x, y, 0.66), 0.07, False, None)

    table = (
        thing(1, "cup", "red", 0.32, 0.19), thing(2, "cup", "blue", 0.32, 0.05),
        thing(3, "can", "red", 0.46, 0.18), thing(4, "can", "silver", 0.46, 0.04),
        thing(5, "bottle", "green", 0.60, 0.15),
    )  # fmt: skip
    anything = frozenset({"cup", "can", "bottle"})
    red = ObjectSpec(name="object", names=anything, color="red", row="back")
    assert [t.id for t in sum_expobj(table, red)] == [3]
    green = ObjectSpec(name="object", names=anything, color="green", row="back")
    assert [t.id for t in sum_expobj(table, green)] == [5]


def test_big_is_judged_across_kinds_when_each_kind_has_one_size() -> None:
    from sortbot.reasoning.belief import Thing
    from sortbot.reasoning.desire import ObjectSpec
    from sortbot.reasoning.matching import sum_expobj

    def t(i: int, name: str, size: float) -> Thing:
        return Thing(i, name, "green", None, (0.4, 0.1 * i, 0.66), size, False, None)

    fruit = (t(1, "fig", 0.05), t(2, "lime", 0.05), t(3, "papaya", 0.14))
    spec = ObjectSpec(names=frozenset({"fig", "lime", "papaya"}), size="big")
    assert [x.id for x in sum_expobj(fruit, spec)] == [3]
    one_kind = ObjectSpec(name="fig", names=frozenset({"fig"}), size="big")
    assert [x.id for x in sum_expobj(fruit, one_kind)] == [1]  # "the big fig": the only fig


def test_the_middle_of_a_row_counts_whatever_stands_in_it_when_its_kind_has_none() -> None:
    """ "the red one in the middle of the front row": four cups and a jug in front (the cups
    alone have no middle one), a red cup behind; the third thing of the row is the middle one,
    and it must still be a red cup. A row of five cups keeps its own middle."""

    def thing(i: int, name: str, color: str, x: float, y: float) -> Thing:
        return Thing(i, name, color, None, (x, y, 0.66), 0.07, False, None)

    front = (
        thing(1, "cup", "red", 0.31, 0.26), thing(2, "cup", "blue", 0.31, 0.13),
        thing(3, "cup", "red", 0.31, 0.01), thing(4, "cup", "green", 0.31, -0.12),
        thing(5, "jug", "white", 0.31, -0.25),
    )  # fmt: skip
    back = (thing(6, "cup", "red", 0.58, 0.05),)
    red_middle = ObjectSpec(
        name="cup", names=frozenset({"cup"}), color="red", location="middle", row="front"
    )
    fitting = sum_expobj(front + back, replace(red_middle, location=None, row=None))
    assert [t.id for t in pick(fitting, red_middle, 1, front + back)] == [3]
    # five cups and a red jug: the cups' own middle one (the third cup) is meant
    five = (*front[:4], thing(5, "cup", "blue", 0.31, -0.25), thing(8, "jug", "red", 0.31, -0.38))
    assert [t.id for t in pick(fitting, red_middle, 1, five + back)] == [3]
