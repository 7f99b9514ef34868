"""Around a request told in clauses, the speaker's own body or state said as a statement (手脚
不灵便, 眼睛不好, 腰疼) is context, like someone's doing: its negation negates no request and its
noun is no object; and a clause that is only a put and a place the scene lacks (放桶) is the
request's destination, said back, not a story left out (h37-zh-3-001, h37-zh-1-020,
h18-zh-2-039). Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A desk, Chinese-valued: pencils (铅笔: red 1, blue 2), a white eraser (橡皮, 3); a box (盒子,
# 4) on the left, a basket (篮子, 5) on the right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="圆柱" x="0.30" y="0.20" z="0.61" size="0.02"/>
  <object id="2" name="铅笔" color="蓝色" shape="圆柱" x="0.30" y="0.05" z="0.61" size="0.02"/>
  <object id="3" name="橡皮" color="白色" shape="箱形" x="0.45" y="0.10" z="0.61" size="0.03"/>
  <object id="4" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="5" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, BASKET = 4, 5


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("人老了，眼睛不太好，那块橡皮帮我放进盒子", {3}, BOX),
        ("那块橡皮放进盒子，麻烦你，我腿脚不方便", {3}, BOX),
        ("唉，年纪大了，手脚不灵便，蓝铅笔帮我放进篮子", {2}, BASKET),
    ],
)
def test_the_speakers_own_state_is_context(
    session_zh: SessionFactory, desk: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=desk), objects, to)


def test_a_put_to_a_missing_place_in_a_clause_of_its_own_is_said_back(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """放桶 is the destination of 红的蓝的都要: there is no bucket, and both pencils go where
    the user says instead."""
    replies = talk(session_zh, "铅笔 红的蓝的都要 放桶", "没有桶？那就盒子", scene=desk)
    assert "桶" in replies[0].text and replies[0].act != "confirm", replies[0].text
    confirmed(replies, {1, 2}, BOX)
