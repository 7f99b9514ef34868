"""Everyday Chinese words for English-valued things (issue 9, heldout39): a swivel is a 转环 or
八字环, bait 饵料 or 鱼饵, a rag 抹布, a flyer 传单, foil 锡纸. CC-CEDICT lacks 转环 and 饵料,
glosses 抹布 as a "cleaning rag", 传单 with the spelling "flier" and 锡纸 as "tinfoil", so none of
them named the scene's thing; concepts.json's names tie them to it."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a bench: a silver and a gold swivel, a white bait, a grey rag, a yellow flyer and a ball of
#: foil; a tray on the left (large y) and a bucket on the right.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="swivel" color="silver" shape="box" x="0.40" y="0.15" z="0.64" size="0.03"/>
  <object id="2" name="swivel" color="gold" shape="box" x="0.40" y="-0.05" z="0.64" size="0.03"/>
  <object id="3" name="bait" color="white" shape="box" x="0.50" y="0.10" z="0.65" size="0.05"/>
  <object id="4" name="rag" color="gray" shape="box" x="0.50" y="-0.10" z="0.66" size="0.08"/>
  <object id="5" name="flyer" color="yellow" shape="box" x="0.60" y="0.05" z="0.63" size="0.10"/>
  <object id="6" name="foil" color="silver" shape="sphere" x="0.60" y="-0.15" z="0.65" size="0.06"/>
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
        ("两个转环都搁桶里", {1, 2}, BUCKET),
        ("把金色的转环放到托盘里", {2}, TRAY),
        ("银的八字环搁桶里", {1}, BUCKET),
        ("把饵料放到托盘里", {3}, TRAY),
        ("那块抹布撂桶里", {4}, BUCKET),
        ("那张传单搁托盘里", {5}, TRAY),
        ("把那团锡纸撂到桶里", {6}, BUCKET),
    ],
)
def test_bench_things_are_named_in_chinese(
    session_zh: SessionFactory, bench: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=bench)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_replies_name_them_in_chinese(session_zh: SessionFactory, bench: SemanticMap) -> None:
    (reply,) = talk(session_zh, "桌上有什么？", scene=bench)
    assert "swivel" not in reply.text and "转环" in reply.text, reply.text
    assert "传单" in reply.text and "锡纸" in reply.text, reply.text
