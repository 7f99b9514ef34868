"""One pair said of things that come singly (issue 9, heldout23's 那双白袜子 = the two white socks):
where exactly two alike things fit (one name, colour and size), 那双 / 一双 is the two of them;
where the fitting things differ (a black and a red pair of chopsticks, a big and a small glove),
each is a pair of its own, and the robot asks which, as heldout9's 那双筷子 did. Sentences and
scene of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: socks 1, 2 blue (alike), 3 white; gloves 4, 5 black (alike), 6 black and big; chopsticks
#: 7 black, 8 red; a box 9.
_DRAWER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="袜子" color="蓝色" shape="箱形" x="0.30" y="0.25" z="0.63" size="0.12"/>
  <object id="2" name="袜子" color="蓝色" shape="箱形" x="0.30" y="0.10" z="0.63" size="0.12"/>
  <object id="3" name="袜子" color="白色" shape="箱形" x="0.30" y="-0.05" z="0.63" size="0.12"/>
  <object id="4" name="手套" color="黑色" shape="箱形" x="0.50" y="0.25" z="0.63" size="0.14"/>
  <object id="5" name="手套" color="黑色" shape="箱形" x="0.50" y="0.05" z="0.63" size="0.14"/>
  <object id="6" name="手套" color="黑色" shape="箱形" x="0.50" y="-0.15" z="0.64" size="0.22"/>
  <object id="7" name="筷子" color="黑色" shape="圆柱形" x="0.70" y="0.20" z="0.63" size="0.22"/>
  <object id="8" name="筷子" color="红色" shape="圆柱形" x="0.70" y="-0.05" z="0.63" size="0.22"/>
  <object id="9" name="盒子" color="棕色" shape="箱形" x="0.45" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BOX = 9


@pytest.fixture(scope="module")
def drawer() -> SemanticMap:
    return parse_map(_DRAWER)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把那双蓝袜子放进盒子里", {1, 2}),
        ("劳驾，把一双蓝袜子搁盒子里头", {1, 2}),
        ("把那双小黑手套放到盒子里", {4, 5}),
    ],
)
def test_a_pair_of_alike_things_is_the_two(
    session_zh: SessionFactory, drawer: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=drawer), moved, BOX)


@pytest.mark.parametrize("say", ["把那双筷子放进盒子里", "把那双黑手套放进盒子里"])
def test_things_that_differ_are_each_a_pair(
    session_zh: SessionFactory, drawer: SemanticMap, say: str
) -> None:
    first = talk(session_zh, say, scene=drawer)[0]
    assert first.act != "confirm", first.text
