"""A side word right after a placing verb is the destination's place, whatever the verb (issue 9,
heldout23's Beijing 搁): 把海绵搁右边的篮子里 puts the sponge into the right basket, as 放 does;
it is no "right of the sponge" landmark. A landmark after 把 (把杯子右边的毛巾) still is one.
Sentences of our own on the tea corner of the erhua tests."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk
from tests.dialogue.test_erhua_zh import _TEA, LEFT, RIGHT


@pytest.fixture(scope="module")
def tea() -> SemanticMap:
    return parse_map(_TEA)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把海绵搁右边的篮子里头", {6}, RIGHT),
        ("海绵搁左边的篮子里", {6}, LEFT),
        ("把蓝杯子挪右边的篮子里", {2}, RIGHT),
        ("把大毛巾塞左边的篮子里", {4}, LEFT),
        ("把海绵右边的毛巾放进左边的篮子", {5}, LEFT),
    ],
)
def test_a_side_after_any_placing_verb_is_the_destinations(
    session_zh: SessionFactory, tea: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=tea), moved, to)
