""" "The same basket", "there too", 同一个篮子, 放那儿 (issue 9 §1 fragments "the same one"): the
container of the last move, on the crowded scene (three baskets: 14 left, 15 middle, 16 right;
a blue cube 13, a red can 12)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def crowded() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "crowded.xml")


@pytest.mark.parametrize(
    ("factory", "first", "yes", "then"),
    [
        ("session_zh", "把蓝方块放进左边篮子", "对", "把罐子也放进同一个篮子"),
        ("session_zh", "把蓝方块放进左边篮子", "对", "罐子也放那儿"),
        ("session_zh", "把蓝方块放进左边篮子", "对", "把罐子放进刚才那个篮子"),
        (
            "session_en",
            "put the blue cube in the left basket",
            "yes",
            "put the can in the same basket",
        ),
        ("session_en", "put the blue cube in the left basket", "yes", "put the can there too"),
    ],
)
def test_the_same_container_as_the_last_move(
    request: pytest.FixtureRequest,
    crowded: SemanticMap,
    factory: str,
    first: str,
    yes: str,
    then: str,
) -> None:
    *_, r = talk(request.getfixturevalue(factory), first, yes, then, scene=crowded)
    assert r.act == "confirm", r.text
    assert r.intention is not None and (list(r.intention.objects), r.intention.to) == ([12], 14)


@pytest.mark.parametrize(
    ("factory", "first", "yes", "then"),
    [
        ("session_zh", "把蓝方块放进左边篮子", "对", "把罐子放进右边篮子"),
        (
            "session_en",
            "put the blue cube in the left basket",
            "yes",
            "put the can in the right basket",
        ),
    ],
)
def test_another_container_said_wins(
    request: pytest.FixtureRequest,
    crowded: SemanticMap,
    factory: str,
    first: str,
    yes: str,
    then: str,
) -> None:
    *_, r = talk(request.getfixturevalue(factory), first, yes, then, scene=crowded)
    assert r.intention is not None and r.intention.to == 16, r.text


def test_the_same_thing_is_no_container(session_en: SessionFactory, crowded: SemanticMap) -> None:
    """ "the same kind of thing" names no container: the robot does not infer one."""
    *_, r = talk(
        session_en,
        "put the blue cube in the left basket",
        "yes",
        "grab the same kind of thing",
        scene=crowded,
    )
    assert r.intention is None
