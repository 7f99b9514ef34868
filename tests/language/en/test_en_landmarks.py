"""English landmark phrases (issue 9): "the apple next to the blue cup", "the pear behind
the bowl", "the one nearest the basket", "between the two apples"."""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Vocabulary

TABLE = Vocabulary(
    frozenset({"cup", "pear", "apple", "lemon", "bowl", "basket", "platform"}),
    frozenset({"bowl", "basket"}),
    frozenset({"red", "blue", "green", "yellow", "white"}),
)


@pytest.mark.parametrize(
    ("text", "name", "relation", "landmark", "color"),
    [
        ("put the apple next to the blue cup into the basket", "apple", "beside", "cup", "blue"),
        ("grab the pear that is behind the bowl", "pear", "behind", "bowl", None),
        ("the one nearest the basket", None, "nearest_to", "basket", None),
        ("take the lemon sitting beside the white bowl", "lemon", "beside", "bowl", "white"),
        ("the red cup to the left of the blue cup", "cup", "left_of", "cup", "blue"),
        ("the pear in front of the bowl", "pear", "front_of", "bowl", None),
        ("the apple farthest from the basket", "apple", "farthest_from", "basket", None),
        ("the cup between the two red cups", "cup", "between", "cup", "red"),
        ("put the pear behind the cup in the basket", "pear", "behind", "cup", None),  # no modal
        ("the lemon by the middle basket", "lemon", "beside", "basket", None),
    ],
)
def test_the_landmark_is_a_phrase_of_its_own(
    en: Any, text: str, name: str | None, relation: str, landmark: str, color: str | None
) -> None:
    p = en.parse(text, TABLE)
    assert p.obj.near is not None, text
    assert (p.obj.name, p.obj.near.relation) == (name, relation)
    assert (p.obj.near.what.name, p.obj.near.what.color) == (landmark, color)


def test_between_two_kinds_and_a_second_command(en: Any) -> None:
    p = en.parse("grab the lemon between the bowl and the basket and put it in the bowl", TABLE)
    assert p.obj.near is not None and p.obj.near.relation == "between"
    assert p.obj.near.second is not None and p.obj.near.second.name == "basket"
    assert p.dest.name == "bowl"


@pytest.mark.parametrize(
    "text",
    ["the apple closest to me", "the pear nearest the front", "the one next to you"],
)
def test_the_robot_the_user_and_the_table_sides_are_no_landmarks(en: Any, text: str) -> None:
    p = en.parse(text, TABLE)
    assert p.obj.near is None and p.dest.near is None, text


def test_put_next_to_a_container_is_still_where_it_goes(en: Any) -> None:
    p = en.parse("put the apple next to the bowl", TABLE)
    assert p.obj.near is None and p.dest.name == "bowl"


def test_the_destination_can_have_the_landmark(en: Any) -> None:
    p = en.parse("put the pear into the basket next to the bowl", TABLE)
    assert p.obj.near is None
    assert p.dest.near is not None and p.dest.near.what.name == "bowl"


def test_an_unknown_landmark_is_kept_as_said(en: Any) -> None:
    """A container word the scene lacks is no nearest container when it is a landmark."""
    p = en.parse("grab the pear next to the kettle", TABLE)
    assert p.obj.near is not None and p.obj.near.what.unknown_name == "kettle"
