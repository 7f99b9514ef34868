"""Things told by their outline (issue 9; heldout35): 圆圆的, 长长的, 扁扁的, 圆的 pick out the
things that look so, judged from the map's shape word and, where that leaves it open, from
the proportions of the thing's class in the object registry (a banana is long, a can is
round); a shape word the scene cannot judge for the things meant (a stylus of no known
proportions, a box) is said back, never ignored and never read as a thing's name.
"""

from __future__ import annotations

import pytest

from sortbot.reasoning.outlines import looks_of
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a play table (Chinese-valued): at the front a yellow 球 1 (球体), a yellow 香蕉 2 and a
#: yellow 积木 3 (长方体); behind them a red 苹果 4 (球体), a red 罐子 5 (a can: 圆柱体) and a
#: red 笔 6 (圆柱体, a class of no known proportions); a 篮子 on the left (7), a 盒子 on the
#: right (8).
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="球" color="黄色" shape="球体" x="0.31" y="0.15" z="0.66" size="0.07"/>
  <object id="2" name="香蕉" color="黄色" shape="圆柱体" x="0.31" y="0.00" z="0.65" size="0.16"/>
  <object id="3" name="积木" color="黄色" shape="长方体" x="0.31" y="-0.15" z="0.65" size="0.05"/>
  <object id="4" name="苹果" color="红色" shape="球体" x="0.48" y="0.16" z="0.67" size="0.08"/>
  <object id="5" name="罐子" color="红色" shape="圆柱体" x="0.48" y="0.01" z="0.68" size="0.11"/>
  <object id="6" name="笔" color="红色" shape="圆柱体" x="0.48" y="-0.14" z="0.63" size="0.14"/>
  <object id="7" name="篮子" color="棕色" shape="长方体" x="0.42" y="0.52" z="0.65" size="0.24"/>
  <object id="8" name="盒子" color="白色" shape="长方体" x="0.42" y="-0.52" z="0.65" size="0.24"/>
</semantic_map>
"""
BASKET, BOX = 7, 8


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "chosen"),
    [
        ("圆圆的那个黄的，放进篮子", 1),  # the ball; the banana and the block are not round
        ("把黄色的圆的放进篮子", 1),
        ("长长的那个黄的放进篮子", 2),  # the banana's mesh is long
        ("黄色那个长条的放进篮子", 2),
    ],
)
def test_a_shape_picks_among_things_of_one_colour(
    session_zh: SessionFactory, table: SemanticMap, say: str, chosen: int
) -> None:
    (reply,) = talk(session_zh, say, scene=table)
    assert moves(reply) == ({chosen}, {BASKET}), reply.text


def test_a_shape_answers_which_one(session_zh: SessionFactory, table: SemanticMap) -> None:
    asked, answered = talk(session_zh, "黄色的那个放进盒子", "圆的那个", scene=table)
    assert asked.act == "mismatch", asked.text
    assert moves(answered) == ({1}, {BOX}), answered.text


def test_round_is_no_name(session_zh: SessionFactory, table: SemanticMap) -> None:
    """后头那个圆的 on a row where one thing's outline is unknown: 圆 is said back, never taken
    for a thing called 圆, and nothing moves."""
    (reply,) = talk(session_zh, "红色的那个圆的，放进盒子", scene=table)
    assert reply.act != "confirm" and not reply.intentions, reply.text
    assert "“圆" in reply.text and "没有圆" not in reply.text, reply.text


def test_a_shape_it_cannot_judge_is_said_back(
    session_zh: SessionFactory, table: SemanticMap
) -> None:
    """The pen is a cylinder of no known proportions: whether it is long nobody knows."""
    (reply,) = talk(session_zh, "长长的那个红的放进盒子", scene=table)
    assert not reply.intentions, reply.text
    assert "看不出哪个是“长的”" in reply.text, reply.text  # said back: which is long?


def test_outlines_come_from_the_map_then_the_class() -> None:
    assert looks_of("ball", "球体", 0.07).has == {"round"}
    assert looks_of("banana", "圆柱体", 0.16).has == {"long"}
    assert looks_of("can", "圆柱体", 0.11).has == {"round"}
    assert looks_of("pen", "圆柱体", 0.14).unknown == {"round", "long", "flat"}
    assert "round" not in looks_of("block", "长方体", 0.05).has | looks_of("x", "box", 1).unknown
