"""A place phrase naming the surface the objects stand on (issue 9 §1).

People call the table many things ("shelf", "counter", "desk", "worktop", "bookshelf"): said
of the objects, such a phrase means "on the table, not in a container", never an unknown
destination ("There is no shelf here"). A container word ("tray") stays a destination.
"""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Vocabulary

WORKSHOP = Vocabulary(
    frozenset({"cup", "pear", "wrench", "bin", "box"}),
    frozenset({"bin", "box"}),
    frozenset({"red", "blue", "yellow"}),
)


@pytest.mark.parametrize(
    "text",
    [
        "only the two on the bookshelf",
        "just the one on the countertop",
        "the three wrenches on the workbench",
        "the blue cup that's standing on the shelf",
        "the yellow pear sitting on the mantelpiece",
        "the one on the worktop",
    ],
)
def test_a_surface_word_is_the_platform_not_a_destination(en: Any, text: str) -> None:
    p = en.parse(text, WORKSHOP)
    assert p.dest.unknown_name is None and p.dest.name in (None, "platform"), p.dest
    assert not p.unknown


def test_the_surface_leaves_the_command_destination_alone(en: Any) -> None:
    p = en.parse("take the red cup lying on the counter and drop it in the bin", WORKSHOP)
    assert (p.obj.name, p.obj.color, p.dest.name) == ("cup", "red", "bin")
    assert p.dest.unknown_name is None


def test_a_container_word_is_still_a_destination(en: Any) -> None:
    # a tray is a container in WordNet: not the platform, whether it is in the scene or not
    p = en.parse("put the pear on the tray", WORKSHOP)
    assert p.dest.word == "tray" and p.dest.name != "platform"


def test_furniture_that_is_no_work_surface_is_not_the_platform(en: Any) -> None:
    # a stool is furniture but not a table or a shelf: it is not taken for the table
    p = en.parse("the cup on the stool", WORKSHOP)
    assert p.dest.name != "platform" and (
        p.ask_location is None or p.ask_location.name != "platform"
    )
