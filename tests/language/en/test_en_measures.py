"""Measure nouns (issue 9 §1): "both rolls of tape", "a bar of soap", "two sticks of chalk"
name the thing after "of", counted by the measure; "a pair of tweezers" is one thing with no
singular, "two pairs of scissors" two. A measure that is itself a thing of the scene ("a ball
of yarn" beside balls) keeps its own reading, and a measure word is never said back as not
understood."""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Vocabulary

#: A craft table: yarn, chalk, soap, candles, scissors and tweezers, a box and a tray.
CRAFT = Vocabulary(
    frozenset({"yarn", "chalk", "soap", "candle", "scissors", "tweezers", "box", "tray"}),
    frozenset({"box", "tray"}),
    frozenset({"red", "white", "blue", "green"}),
)
#: The same with balls on it: "ball" names a thing.
WITH_BALLS = Vocabulary(
    frozenset({"yarn", "ball", "box"}), frozenset({"box"}), frozenset({"red", "blue"})
)


@pytest.mark.parametrize(
    ("say", "name", "qty", "color"),
    [
        ("put both skeins of yarn in the box", "yarn", 2, None),
        ("grab two sticks of chalk", "chalk", 2, None),
        ("the white bar of soap into the tray", "soap", 1, "white"),
        ("a piece of blue chalk, please", "chalk", 1, "blue"),
        ("three balls of red yarn", "yarn", 3, "red"),
        ("put a pair of tweezers in the box", "tweezers", 1, None),
        ("two pairs of scissors into the tray", "scissors", 2, None),
    ],
)
def test_a_measure_counts_the_thing_after_of(
    en: Any, say: str, name: str, qty: int, color: str | None
) -> None:
    p = en.parse(say, CRAFT)
    assert p.obj.name == name and p.qty == qty and p.obj.color == color, p
    assert not p.unknown, p.unknown


def test_a_measure_the_scene_has_is_the_thing(en: Any) -> None:
    """With balls on the table, "the red ball" stays a ball; "of yarn" does not make it yarn."""
    p = en.parse("put the red ball of yarn in the box", WITH_BALLS)
    assert p.obj.name == "ball", p


def test_a_pair_of_countable_things_is_two(en: Any) -> None:
    """Only a noun with no singular is one thing in "a pair of": two candles are two."""
    assert en.parse("a pair of candles into the box", CRAFT).qty == 2
