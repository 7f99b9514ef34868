"""Fishing tackle named in English, asked for in Chinese (issue 9): a scene whose names are
English words for tackle (reel, float, sinker, lure) is talked about with the angler's Chinese
words (渔轮, 鱼漂, 铅坠, 假饵), tied to them in concepts.json's names; without them a reel was a
thread spool (线轴), a float a parade float (彩车) and a sinker had no word at all."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a tackle bench: a big black and a small silver reel, a red and a yellow float, a grey
#: sinker and a green lure; a tray on the left (large y) and a bucket on the right.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="reel" color="black" shape="cylinder" x="0.40" y="0.15" z="0.67" size="0.10"/>
  <object id="2" name="reel" color="silver" shape="cylinder" x="0.40" y="-0.05" z="0.66" size="0.06"/>
  <object id="3" name="float" color="red" shape="cylinder" x="0.50" y="0.10" z="0.66" size="0.05"/>
  <object id="4" name="float" color="yellow" shape="cylinder" x="0.50" y="-0.10" z="0.66" size="0.05"/>
  <object id="5" name="sinker" color="gray" shape="sphere" x="0.60" y="0.05" z="0.66" size="0.03"/>
  <object id="6" name="lure" color="green" shape="box" x="0.60" y="-0.15" z="0.66" size="0.06"/>
  <object id="20" name="tray" color="white" shape="box" x="0.45" y="0.45" z="0.65" size="0.22"/>
  <object id="21" name="bucket" color="blue" shape="cylinder" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""
TRAY, BUCKET = 20, 21


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("把银色的渔轮放到桶里", {2}, BUCKET),
        ("大的渔轮放托盘里", {1}, TRAY),
        ("把红色的鱼漂放到桶里", {3}, BUCKET),
        ("把铅坠放到托盘里", {5}, TRAY),
        ("绿色的假饵放到桶里", {6}, BUCKET),
    ],
)
def test_tackle_is_named_in_chinese(
    session_zh: SessionFactory, bench: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text
    assert "线轴" not in reply.text and "彩车" not in reply.text, reply.text
