"""A measure word that is also a container's noun (盒, 罐, 桶) ending an answer: "右边那盒",
"绿色的那罐" point at one of the things asked about, their noun left out; they are not the
box (issue 9 §1, fragments answer what was asked; heldout14's 那盒创可贴). After a placing
verb (放进那盒) the word is still the container. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# Chinese-valued: two boxes of 饼干 (left 1, right 2), tins of 茶叶 (green 3, red 4) in the
# back row; a 盒子 on the left, a 托盘 on the right.
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="饼干" color="黄色" shape="箱形" x="0.30" y="0.15" z="0.66" size="0.10"/>
  <object id="2" name="饼干" color="黄色" shape="箱形" x="0.30" y="-0.15" z="0.66" size="0.10"/>
  <object id="3" name="茶叶" color="绿色" shape="圆柱" x="0.55" y="0.10" z="0.67" size="0.09"/>
  <object id="4" name="茶叶" color="红色" shape="圆柱" x="0.55" y="-0.10" z="0.67" size="0.09"/>
  <object id="5" name="盒子" color="白色" shape="箱形" x="0.35" y="0.56" z="0.65" size="0.26"/>
  <object id="6" name="托盘" color="蓝色" shape="箱形" x="0.35" y="-0.56" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, TRAY = 5, 6


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("把那盒饼干放到托盘上", "右边那盒"), {2}, TRAY),
        (("那盒饼干帮我放托盘", "左边那盒。"), {1}, TRAY),
        (("把那罐茶叶放进盒子里", "红色的那罐"), {4}, BOX),
        (("那罐茶叶收到托盘上吧", "绿的那罐吧"), {3}, TRAY),
    ],
)
def test_a_measure_answer_names_the_thing_asked_about(
    session_zh: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...], moved: set[int], to: int
) -> None:
    replies = talk(session_zh, *lines, scene=shelf)
    assert "不是托盘" not in replies[-1].text and "不是盒" not in replies[-1].text
    confirmed(replies, moved, to)


def test_after_a_placing_verb_it_is_the_container(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    confirmed(talk(session_zh, "把红色的茶叶放进那盒", scene=shelf), {4}, BOX)
