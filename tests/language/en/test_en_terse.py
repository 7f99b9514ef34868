"""Terse requests say how many by their number (issue 9 §1).

A bare singular noun narrowed by a colour or size ("Blue mug.", "red pear into the box") or a singular "one" said after
the noun ("Spanner, big one.") asks for one thing, as "the blue mug" does; a plural said
without a number ("blue mugs") still leaves how many open, as the paper asks, and so does a
bare noun alone, which may be a mass ("garlic into the bin": some garlic).
"""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Vocabulary

SHED = Vocabulary(
    frozenset({"mug", "pear", "spanner", "bin", "box"}),
    frozenset({"bin", "box"}),
    frozenset({"red", "blue", "green"}),
)


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("Blue mug.", "mug"),
        ("red pear into the box", "pear"),
        ("Spanner, big one.", "spanner"),
        ("pear, the green one", "pear"),
        ("mug, blue one please", "mug"),
    ],
)
def test_a_singular_said_tersely_is_one(en: Any, text: str, name: str) -> None:
    p = en.parse(text, SHED)
    assert (p.obj.name, p.qty) == (name, 1)


@pytest.mark.parametrize(
    "text", ["blue mugs", "Spanners, big ones.", "green pears into the bin", "pear into the box"]
)
def test_a_plural_without_a_number_leaves_how_many_open(en: Any, text: str) -> None:
    assert en.parse(text, SHED).qty is None
