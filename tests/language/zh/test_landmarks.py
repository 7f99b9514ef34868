"""Chinese landmark phrases (issue 9): the landmark is read as a phrase of its own, the
relation goes to the phrase it was said in, and side words stay places where they must."""

from __future__ import annotations

import pytest
from tests.language.zh.conftest import vocab

from sortbot.language.zh import ChineseLanguage

TABLE = vocab("cup pear apple lemon bowl basket", "bowl basket", "red blue green yellow white")


@pytest.mark.parametrize(
    ("text", "name", "relation", "landmark", "color"),
    [
        ("挨着蓝杯子的苹果", "apple", "beside", "cup", "blue"),
        ("把碗旁边的梨放到篮子里", "pear", "beside", "bowl", None),
        ("红色的碗边上那个梨", "pear", "beside", "bowl", "red"),
        ("在篮子附近的柠檬", "lemon", "beside", "basket", None),
        ("篮子前面的那个", None, "front_of", "basket", None),
        ("碗后边那只梨", "pear", "behind", "bowl", None),
        ("杯子左边的苹果", "apple", "left_of", "cup", None),
        ("蓝杯子右边的那个", None, "right_of", "cup", "blue"),
        ("离篮子最近的苹果", "apple", "nearest_to", "basket", None),
        ("最靠近碗的梨", "pear", "nearest_to", "bowl", None),
        ("离碗最远的那个柠檬", "lemon", "farthest_from", "bowl", None),
        ("两个苹果中间的东西", "object", "between", "apple", None),
    ],
)
def test_the_landmark_is_a_phrase_of_its_own(
    zh: ChineseLanguage,
    text: str,
    name: str | None,
    relation: str,
    landmark: str,
    color: str | None,
) -> None:
    p = zh.parse(text, TABLE)
    assert p.obj.near is not None, text
    assert (p.obj.name, p.obj.near.relation) == (name, relation)
    assert (p.obj.near.what.name, p.obj.near.what.color) == (landmark, color)
    assert not p.unknown


def test_between_two_kinds(zh: ChineseLanguage) -> None:
    p = zh.parse("把碗和篮子中间的梨拿起来", TABLE)
    assert p.obj.near is not None and p.obj.near.relation == "between"
    assert p.obj.near.what.name == "bowl"
    assert p.obj.near.second is not None and p.obj.near.second.name == "basket"


@pytest.mark.parametrize(
    "text",
    [
        "左边的苹果",  # the table's left
        "桌子左边的苹果",  # the platform is no landmark
        "三个苹果中间的那个",  # the middle one of three
        "两个苹果左边那个",  # the left one of the two
        "离你最近的苹果",  # a distance from the robot
        "最靠近我的梨",
    ],
)
def test_places_that_are_no_landmark(zh: ChineseLanguage, text: str) -> None:
    p = zh.parse(text, TABLE)
    assert p.obj.near is None and p.dest.near is None, text
    assert p.obj.placed, text


@pytest.mark.parametrize(
    ("text", "relation"), [("苹果左边那个", "left_of"), ("梨后头那个，放碗里", "behind")]
)
def test_a_side_before_that_one_may_be_its_own_place(
    zh: ChineseLanguage, text: str, relation: str
) -> None:
    """苹果左边那个: left of the apple, or the left one of the apples; the scene decides."""
    p = zh.parse(text, TABLE)
    assert p.obj.near is not None and p.obj.near.own_place, text
    assert (p.obj.near.relation, p.obj.near.what.name) == (
        relation,
        "apple" if "苹" in text else "pear",
    )


def test_the_destination_can_have_the_landmark(zh: ChineseLanguage) -> None:
    p = zh.parse("把梨放进碗旁边的篮子里", TABLE)
    assert p.obj.near is None
    assert p.dest.name == "basket" and p.dest.near is not None
    assert p.dest.near.what.name == "bowl"


def test_an_unknown_landmark_is_kept_as_said(zh: ChineseLanguage) -> None:
    p = zh.parse("把水壶旁边的梨放进篮子", TABLE)
    assert p.obj.near is not None and p.obj.near.what.unknown_name == "水壶"


def test_that_one_beside_a_landmark_is_one(zh: ChineseLanguage) -> None:
    assert zh.parse("篮子旁边的那个放到碗里", TABLE).qty == 1
    assert zh.parse("离碗最近的梨", TABLE).qty == 1
    assert zh.parse("碗旁边的梨都放进篮子", TABLE).qty == "all"


def test_the_verb_of_a_relative_clause_goes_with_the_landmark(zh: ChineseLanguage) -> None:
    p = zh.parse("放在碗前面的那个梨，放进篮子", TABLE)
    assert p.obj.name == "pear" and p.obj.near is not None
    assert p.obj.near.relation == "front_of" and p.dest.name == "basket"
