"""Self-repair inside one utterance. A clause that closes by saying it is right only instead
(放进碗里面才对, 放盒子里才是对的) is the correction, read as said: the destination it names
replaces the one said before (h45-zh-1-036: 那个绿线团放进后面的篮子，哎呀讲错咯，放进碗里面才对
had gone to the back basket); one that says a part was right as it was (篮子没错) keeps that
part. A clause that is only a correction word (说错了, 我是说) takes back what came before it,
as 不对 does. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A desk, Chinese-valued: a red pencil (铅笔, 1), a white eraser (橡皮, 2); a box (盒子, 3) on
# the left, a basket (篮子, 4) on the right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="圆柱" x="0.30" y="0.10" z="0.61" size="0.02"/>
  <object id="2" name="橡皮" color="白色" shape="箱形" x="0.45" y="-0.10" z="0.61" size="0.03"/>
  <object id="3" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="4" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, BASKET = 3, 4


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("那支铅笔放进篮子，哎呀说错了，放进盒子里才对", {1}, BOX),
        ("橡皮放到盒子里，不对，放篮子里才是对的", {2}, BASKET),
        ("那支铅笔放进篮子，说错了，放进盒子里", {1}, BOX),
        # right as it was: the basket stays
        ("橡皮放进篮子，篮子没错", {2}, BASKET),
    ],
)
def test_right_only_instead_is_the_correction(
    session_zh: SessionFactory, desk: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=desk), objects, to)
