"""Chinese words for an English-valued table's things that the lexicon and jieba miss (issue 9
§1, heldout14/15): a word of the lexicon for a thing the scene lacks that CC-CEDICT still ties
to a scene name (曲别针 "paperclip" is a clip), a word whose gloss is the category of a scene
name (药瓶 "medicine bottle": a flask is a bottle), and CC-CEDICT words jieba cuts apart or
glues to the next word (刨丝器 = 刨 + 丝器, 熊放 for 熊 + 放), kept whole on the scene."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A kitchen drawer: 1 red grater, 2 green grater, 3 two cork coasters (3, 4), a silver
#: paper clip 5, a blue flask 6, a brown bear 7 and a yellow duck 8; a white box (9, left)
#: and a black tray (10, right).
_DRAWER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="grater" color="red" shape="box" x="0.30" y="0.25" z="0.66" size="0.09"/>
  <object id="2" name="grater" color="green" shape="box" x="0.30" y="0.05" z="0.66" size="0.09"/>
  <object id="3" name="coaster" color="brown" shape="box" x="0.30" y="-0.15" z="0.63" size="0.08"/>
  <object id="4" name="coaster" color="brown" shape="box" x="0.50" y="0.20" z="0.63" size="0.08"/>
  <object id="5" name="clip" color="silver" shape="box" x="0.50" y="0.00" z="0.63" size="0.03"/>
  <object id="6" name="flask" color="blue" shape="cylinder" x="0.50" y="-0.20" z="0.68" size="0.08"/>
  <object id="7" name="bear" color="brown" shape="box" x="0.65" y="0.10" z="0.70" size="0.12"/>
  <object id="8" name="duck" color="yellow" shape="box" x="0.65" y="-0.10" z="0.66" size="0.07"/>
  <object id="9" name="box" color="white" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
  <object id="10" name="tray" color="black" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BOX, TRAY = 9, 10


@pytest.fixture(scope="module")
def drawer() -> SemanticMap:
    return parse_map(_DRAWER)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("麻烦把那个绿色的刨丝器拿到盒子里", {2}, BOX),  # jieba: 刨 + 丝器
        ("两个杯垫都搁到托盘上吧", {3, 4}, TRAY),  # jieba: 杯 + 垫
        ("熊放白盒子", {7}, BOX),  # jieba guesses 熊放
        ("黄鸭放黑色托盘上", {8}, TRAY),
        ("帮我把那个曲别针放进托盘", {5}, TRAY),  # the lexicon's paperclip: a clip here
        ("把蓝色的药瓶放到左边的盒子里", {6}, BOX),  # a medicine bottle: the flask is one
    ],
)
def test_chinese_words_name_the_english_valued_things(
    session_zh: SessionFactory, drawer: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=drawer), moved, to)


def test_a_fragment_with_such_a_word_is_understood(
    session_zh: SessionFactory, drawer: SemanticMap
) -> None:
    replies = talk(session_zh, "刨丝器，红的。", "托盘", scene=drawer)
    confirmed(replies, {1}, TRAY)


def test_a_thing_neither_names_is_still_reported(
    session_zh: SessionFactory, drawer: SemanticMap
) -> None:
    """体温计 (thermometer) is no kind of anything on the table, 剪刀 the lexicon's scissors,
    针 its needle (CC-CEDICT also glosses it "pin", but a needle is no clip): each is said
    back as missing, never taken for the nearest thing."""
    for say in ("把体温计放进盒子", "把剪刀放到托盘上", "那根针放盒子里"):
        (reply,) = talk(session_zh, say, scene=drawer)
        assert reply.act == "mismatch" and reply.intention is None, reply.text
