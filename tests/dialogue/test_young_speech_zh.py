"""Young users' Chinese (issue 9 §1; heldout18): English fillers and politeness typed inside a
Chinese request (emm, pls) are fillers, not unknown words; 安排一下 ("deal with it")
sorts as 收拾一下 does. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A game shelf, Chinese-valued: a controller (手柄, 1), two cards (卡带: red 2, blue 3); a
# box (盒子, 4).
_GAMES = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="手柄" color="黑色" shape="箱形" x="0.35" y="0.20" z="0.63" size="0.15"/>
  <object id="2" name="卡带" color="红色" shape="箱形" x="0.45" y="0.00" z="0.61" size="0.07"/>
  <object id="3" name="卡带" color="蓝色" shape="箱形" x="0.45" y="-0.20" z="0.61" size="0.07"/>
  <object id="4" name="盒子" color="白色" shape="箱形" x="0.40" y="-0.50" z="0.66" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def games() -> SemanticMap:
    return parse_map(_GAMES)


@pytest.mark.parametrize("say", ["emm 黑色那个手柄", "手柄 pls", "emmm……手柄吧 thx"])
def test_english_fillers_are_fillers(
    session_zh: SessionFactory, games: SemanticMap, say: str
) -> None:
    first, last = talk(session_zh, say, "放盒子里", scene=games)
    assert first.act == "ask" and "不明白" not in first.text, first.text
    confirmed([last], {1}, 4)


def test_dealing_with_a_thing_sorts_it(session_zh: SessionFactory, games: SemanticMap) -> None:
    first, last = talk(session_zh, "红卡带帮我安排一下", "放盒子里", scene=games)
    assert first.act == "ask", first.text  # where to, not "I do not understand 安排"
    confirmed([last], {2}, 4)
