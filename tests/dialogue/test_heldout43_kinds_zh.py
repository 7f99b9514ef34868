"""Kinds of heldout43's Chinese failures (a child helping at a bicycle repair bench, in Guizhou
Mandarin), on a table of our own: bicycle parts on an English-valued map that CC-CEDICT has
no word for (derailleur, freewheel, chainring, kickstand, lube) or words in another sense
(lock: 撞锁, a door's) are found and named by a bicycle mechanic's common words (变速器, 飞轮,
牙盘, 脚撑, 润滑油, 锁), never left in English.
"""

from __future__ import annotations

import re

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A bike bench of our own, English-valued: freewheels silver 1 and black 2; chainrings big
#: black 3 and small black 4; a red kickstand 5, a silver derailleur 6, a blue lube 7, a yellow
#: lock 8; a green basket (20, right) and a grey tray (21, back left).
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="freewheel" color="silver" shape="cylinder" x="0.30" y="0.20" z="0.66" size="0.08"/>
  <object id="2" name="freewheel" color="black" shape="cylinder" x="0.30" y="0.05" z="0.66" size="0.08"/>
  <object id="3" name="chainring" color="black" shape="cylinder" x="0.45" y="0.20" z="0.65" size="0.20"/>
  <object id="4" name="chainring" color="black" shape="cylinder" x="0.45" y="0.00" z="0.65" size="0.12"/>
  <object id="5" name="kickstand" color="red" shape="box" x="0.45" y="-0.20" z="0.66" size="0.25"/>
  <object id="6" name="derailleur" color="silver" shape="box" x="0.60" y="0.15" z="0.67" size="0.09"/>
  <object id="7" name="lube" color="blue" shape="cylinder" x="0.60" y="-0.05" z="0.70" size="0.12"/>
  <object id="8" name="lock" color="yellow" shape="box" x="0.60" y="-0.25" z="0.66" size="0.18"/>
  <object id="20" name="basket" color="green" shape="box" x="0.35" y="-0.50" z="0.65" size="0.26"/>
  <object id="21" name="tray" color="gray" shape="box" x="0.75" y="0.50" z="0.65" size="0.30"/>
</semantic_map>
"""  # fmt: skip
BASKET, TRAY = 20, 21


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("银色的飞轮，放篮子里。", {1}, BASKET),
        ("最大那个牙盘放托盘里头。", {3}, TRAY),
        ("那个红色的脚撑放篮子里。", {5}, BASKET),
        ("变速器！放托盘！", {6}, TRAY),
        ("润滑油放篮子里", {7}, BASKET),
        ("那把锁放托盘里", {8}, TRAY),
    ],
)
def test_bike_words_find_the_parts(
    session_zh: SessionFactory, bench: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=bench), moved, to)


def test_the_robot_names_bike_parts_in_chinese(
    session_zh: SessionFactory, bench: SemanticMap
) -> None:
    (listing,) = talk(session_zh, "桌子上有哪样？", scene=bench)
    assert listing.act == "inform", listing.text
    for word in ("飞轮", "牙盘", "脚撑", "变速器", "润滑油", "一把黄锁"):
        assert word in listing.text, listing.text
    assert not re.search("[a-z]", listing.text) and "撞锁" not in listing.text, listing.text
