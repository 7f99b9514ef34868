"""Chinese with English words mixed in (code-switching, issue 9): an English colour, size,
place, sorting verb or container said inside a Chinese sentence is read as the English
language layer reads it (red 红色, small 小, left 左边, move 放, bucket the scene's 桶), on a
Chinese-valued map and on an English-valued one alike; a word the scene lacks (box on a table
without one) is said back as missing, in Chinese."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A sewing table of our own, named in Chinese: 1 a big and 2 a small blue spool (线轴), 3 a
#: green and 4 a purple 纽扣 (left to right), 5 orange scissors; a 桶 (6) on the left, a 篮子
#: (7) on the right.
_SEWING = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="线轴" color="blue" shape="cylinder" x="0.35" y="0.20" z="0.67" size="0.10"/>
  <object id="2" name="线轴" color="blue" shape="cylinder" x="0.35" y="0.05" z="0.66" size="0.05"/>
  <object id="3" name="纽扣" color="green" shape="cylinder" x="0.50" y="0.15" z="0.63" size="0.03"/>
  <object id="4" name="纽扣" color="purple" shape="cylinder" x="0.50" y="-0.10" z="0.63" size="0.03"/>
  <object id="5" name="剪刀" color="orange" shape="box" x="0.60" y="0.00" z="0.64" size="0.15"/>
  <object id="6" name="桶" color="grey" shape="cylinder" x="0.45" y="0.45" z="0.65" size="0.24"/>
  <object id="7" name="篮子" color="brown" shape="box" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
BUCKET, BASKET = 6, 7

#: An office desk named in English: 1 a red and 2 a black stapler, 3 a small and 4 a big
#: yellow folder; a tray (5) on the left, a bin (6) on the right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="stapler" color="red" shape="box" x="0.35" y="0.15" z="0.66" size="0.12"/>
  <object id="2" name="stapler" color="black" shape="box" x="0.35" y="-0.15" z="0.66" size="0.12"/>
  <object id="3" name="folder" color="yellow" shape="box" x="0.55" y="0.10" z="0.63" size="0.15"/>
  <object id="4" name="folder" color="yellow" shape="box" x="0.55" y="-0.10" z="0.63" size="0.30"/>
  <object id="5" name="tray" color="white" shape="box" x="0.45" y="0.45" z="0.65" size="0.28"/>
  <object id="6" name="bin" color="blue" shape="cylinder" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
TRAY, BIN = 5, 6


@pytest.fixture(scope="module")
def sewing() -> SemanticMap:
    return parse_map(_SEWING)


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把那个 purple 的纽扣放 bucket 里", {4}, BUCKET),
        ("那个 small 一点的线轴 move 到篮子里", {2}, BASKET),
        ("剪刀 move 到 basket 吧", {5}, BASKET),
        ("把 green 纽扣放到 left 那个桶", {3}, BUCKET),
    ],
)
def test_english_words_on_a_chinese_valued_map(
    session_zh: SessionFactory, sewing: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=sewing), moved, to)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把 black 的订书机 move 到托盘里", {2}, TRAY),
        ("那个 big 的 folder 放 bin 里", {4}, BIN),
        ("red 的 stapler 帮我 move 到 tray", {1}, TRAY),
    ],
)
def test_english_words_on_an_english_valued_map(
    session_zh: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=desk), moved, to)


def test_a_container_the_scene_lacks_is_said_back(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """放 box on a desk without a box: the robot asks where, naming no box (and no thing)."""
    (reply,) = talk(session_zh, "红色的订书机放 box", scene=desk)
    assert reply.act != "confirm", reply.text
    assert "托盘" in reply.text, reply.text
