"""Two things told apart by colour or place and by no name, joined by 和/跟 in Chinese (words
unspaced; issue 9 §2; heldout35 h35-zh-1-040, 1-017): 白的跟黄的，都搁红的里头 is two tasks into
one place where each phrase on its own picks out exactly one thing. Where one of them leaves
the number open (红的 with several red things), the utterance stays one request said back,
and nothing moves; never is one of the two dropped.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a grooming table (Chinese-valued): a white 洗耳液 1 and a yellow 洗耳液 2 at the front, two
#: red 领结 3 and 4 and a white 梳子 5 behind; a red 盒子 (6) on the right, a green 碗 (7) on
#: the left.
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="洗耳液" color="白色" shape="圆柱体" x="0.30" y="0.12" z="0.67" size="0.09"/>
  <object id="2" name="洗耳液" color="黄色" shape="圆柱体" x="0.30" y="-0.06" z="0.67" size="0.09"/>
  <object id="3" name="领结" color="红色" shape="长方体" x="0.47" y="0.16" z="0.65" size="0.06"/>
  <object id="4" name="领结" color="红色" shape="长方体" x="0.47" y="0.02" z="0.65" size="0.06"/>
  <object id="5" name="梳子" color="白色" shape="长方体" x="0.47" y="-0.15" z="0.66" size="0.15"/>
  <object id="6" name="盒子" color="红色" shape="长方体" x="0.40" y="-0.50" z="0.65" size="0.22"/>
  <object id="7" name="碗" color="绿色" shape="圆柱体" x="0.40" y="0.50" z="0.65" size="0.20"/>
</semantic_map>
"""
BOX, BOWL = 6, 7


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("前头那个白的跟黄的，都搁红的里头", {1, 2}, BOX),
        ("把黄的和后头那个白的放进碗里", {2, 5}, BOWL),
        ("前头白的跟后头白的，都放碗里", {1, 5}, BOWL),
    ],
)
def test_two_nameless_things_each_one_thing(
    session_zh: SessionFactory, table: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=table)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize("say", ["红的跟黄的，都搁碗里", "把红的和黄的放进碗里"])
def test_a_number_left_open_is_said_back(
    session_zh: SessionFactory, table: SemanticMap, say: str
) -> None:
    """红的: two red bow ties, one or both? Nothing moves, and the yellow one is not dropped."""
    (reply,) = talk(session_zh, say, scene=table)
    assert not reply.intentions, reply.text
