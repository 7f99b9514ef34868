"""A self-repair that says the description again (issue 9 §2, self-repairs): 小白划粉，不对，白的
restates the whole description, so the modifier it leaves out (小) is withdrawn — the white
chalks, big or small, not the small one; a repair that repeats nothing of the earlier
description (大红线轴，不对，小的) changes only what it says (the small red spool). Scenes
and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

# a sewing table: tailor's chalk 1 big white, 2 small white, 3 small blue; spools 4 big red,
# 5 small red; a grey tray (6) in front on the right, a yellow basket (7) at the back left
_SEWING = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="划粉" color="白色" shape="长方体" x="0.31" y="0.21" z="0.67" size="0.09"/>
  <object id="2" name="划粉" color="白色" shape="长方体" x="0.31" y="0.02" z="0.65" size="0.05"/>
  <object id="3" name="划粉" color="蓝色" shape="长方体" x="0.31" y="-0.17" z="0.65" size="0.05"/>
  <object id="4" name="线轴" color="红色" shape="圆柱体" x="0.48" y="0.15" z="0.67" size="0.09"/>
  <object id="5" name="线轴" color="红色" shape="圆柱体" x="0.48" y="-0.05" z="0.66" size="0.06"/>
  <object id="6" name="托盘" color="灰色" shape="长方体" x="0.36" y="-0.52" z="0.65" size="0.28"/>
  <object id="7" name="篮子" color="黄色" shape="长方体" x="0.78" y="0.45" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def sewing() -> SemanticMap:
    return parse_map(_SEWING)


@pytest.mark.parametrize(
    "say",
    [
        "把小白划粉，不对，白的放到托盘里",
        "把小白划粉，不对，白色的划粉放到托盘里",
        "小的白色划粉——哦不，白色的，放入托盘",
    ],
)
def test_the_left_out_modifier_is_withdrawn(
    session_zh: SessionFactory, sewing: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=sewing)
    assert moves(reply)[0] != {2}, reply.text  # not the small one alone
    assert reply.act == "ask" or moves(reply) == ({1, 2}, {6}), reply.text
    assert "小白划粉" not in reply.text or "大白划粉" in reply.text, reply.text


def test_a_repair_repeating_nothing_changes_only_what_it_says(
    session_zh: SessionFactory, sewing: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "把大红线轴，不对，小的放到篮子里", scene=sewing)
    assert moves(reply) == ({5}, {7}), reply.text
