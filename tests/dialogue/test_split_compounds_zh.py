"""A Chinese compound jieba cuts into two words, neither of which names a thing of the scene, is
one noun where the whole does (issue 9, heldout23's 香叶包 "packet of bay leaves": 香叶 + 包,
jieba's 包 even a verb "to wrap"): 种子包, 茶叶包 are the packets. A word of ours before a noun
(大 胡椒, a size) and a verb before a place (收到 中间) stay apart. Sentences and an
English-valued scene of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: packets 1 green, 2 brown; a red jar 3; a white spool 4; a brown basket 5 (left), a grey
#: bucket 6 (right).
_PANTRY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="packet" color="green" shape="box" x="0.35" y="0.20" z="0.64" size="0.08"/>
  <object id="2" name="packet" color="brown" shape="box" x="0.35" y="0.00" z="0.64" size="0.08"/>
  <object id="3" name="jar" color="red" shape="cylinder" x="0.50" y="0.10" z="0.66" size="0.08"/>
  <object id="4" name="spool" color="white" shape="cylinder" x="0.50" y="-0.10" z="0.66" size="0.06"/>
  <object id="5" name="basket" color="brown" shape="box" x="0.45" y="0.55" z="0.65" size="0.26"/>
  <object id="6" name="bucket" color="grey" shape="cylinder" x="0.45" y="-0.50" z="0.65" size="0.24"/>
</semantic_map>
"""
BASKET, BUCKET = 5, 6


@pytest.fixture(scope="module")
def pantry() -> SemanticMap:
    return parse_map(_PANTRY)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("把绿色的种子包放进篮子里",), {1}, BASKET),
        (("把棕色的茶叶包放进桶里",), {2}, BUCKET),
        (("茶叶包都放到篮子里",), {1, 2}, BASKET),
        (("把那个种子包放进桶里", "绿的那个。"), {1}, BUCKET),
    ],
)
def test_a_split_compound_is_one_noun(
    session_zh: SessionFactory,
    pantry: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=pantry), moved, to)


def test_a_verb_and_a_place_stay_apart(session_zh: SessionFactory, pantry: SemanticMap) -> None:
    replies = talk(session_zh, "把红罐子收一下", "收到右边那个桶里。", scene=pantry)
    confirmed(replies, {3}, BUCKET)
