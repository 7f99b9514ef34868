"""Chinese words for English-valued things CC-CEDICT lacks (issue 9 §1): a toy shop's fidget
spinner (指尖陀螺) and a buffet's Danish pastry (丹麦酥, 丹麦包), said by a user of an
English-valued scene, are the scene's spinner and danish, not "no 陀螺" or "I don't understand
酥". Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# a counter, left to right: a red spinner 1, a blue spinner 2, a danish 3, a yellow top 4;
# a basket (5) left, a tray (6) right
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spinner" color="red" shape="box" x="0.34" y="0.21" z="0.64" size="0.07"/>
  <object id="2" name="spinner" color="blue" shape="box" x="0.34" y="0.05" z="0.64" size="0.07"/>
  <object id="3" name="danish" color="yellow" shape="box" x="0.50" y="0.18" z="0.65" size="0.10"/>
  <object id="4" name="top" color="yellow" shape="cylinder" x="0.50" y="-0.12" z="0.66" size="0.06"/>
  <object id="5" name="basket" color="brown" shape="box" x="0.38" y="0.56" z="0.65" size="0.28"/>
  <object id="6" name="tray" color="grey" shape="box" x="0.38" y="-0.56" z="0.65" size="0.28"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("line", "objects", "to"),
    [
        ("把蓝色的指尖陀螺放到托盘里", {2}, 6),
        ("两个指尖陀螺都放进篮子", {1, 2}, 5),
        ("丹麦酥放托盘", {3}, 6),
        ("把那个丹麦包放进篮子里", {3}, 5),
    ],
)
def test_shop_nouns_name_the_scene_things(
    session_zh: SessionFactory, counter: SemanticMap, line: str, objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, line, scene=counter), objects, to)


def test_the_spinner_is_said_in_chinese(session_zh: SessionFactory, counter: SemanticMap) -> None:
    r = talk(session_zh, "把红色的指尖陀螺放到托盘里", scene=counter)[-1]
    assert "指尖陀螺" in r.text and "spinner" not in r.text, r.text
