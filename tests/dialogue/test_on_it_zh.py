"""上面 said of nothing named (issue 9 §1, heldout13): 上面有什么 / 那上面有几个 ask about a thing
not said, as 里面有什么 does, so the robot asks which; 桌子上面 and 托盘上面 name their place. A
scene of our own: a cup 1 and a spoon 2 on the table, a bread 3 and a spoon 4 on a tray 5, a
box 6."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

_CAFE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="白色" shape="cylinder" x="0.35" y="0.20" z="0.68" size="0.08"/>
  <object id="2" name="勺子" color="银色" shape="box" x="0.35" y="-0.10" z="0.63" size="0.12"/>
  <object id="3" name="面包" color="黄色" shape="cylinder" x="0.78" y="0.05" z="0.66" size="0.10"/>
  <object id="4" name="勺子" color="银色" shape="box" x="0.80" y="-0.08" z="0.66" size="0.12"/>
  <object id="5" name="托盘" color="黑色" shape="box" x="0.79" y="0.00" z="0.65" size="0.30"/>
  <object id="6" name="盒子" color="白色" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def cafe() -> SemanticMap:
    return parse_map(_CAFE)


@pytest.mark.parametrize("say", ["上面有什么？", "那上面有什么呀？"])
def test_on_it_asks_on_what(session_zh: SessionFactory, cafe: SemanticMap, say: str) -> None:
    asked, told = talk(session_zh, say, "托盘", scene=cafe)
    assert asked.act == "ask" and "托盘" in asked.text, asked.text
    assert told.act == "inform" and told.answer == {"objects": [3, 4]}, told.text


def test_a_named_place_is_that_place(session_zh: SessionFactory, cafe: SemanticMap) -> None:
    on_tray = talk(session_zh, "托盘上面有什么？", scene=cafe)[-1]
    assert on_tray.act == "inform" and on_tray.answer == {"objects": [3, 4]}, on_tray.text
    on_table = talk(session_zh, "桌子上面有什么？", scene=cafe)[-1]
    assert on_table.act == "inform" and "杯子" in on_table.text and "面包" not in on_table.text
