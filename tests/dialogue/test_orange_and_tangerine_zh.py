"""橙子 (an orange) and 橘子 (a tangerine) are two kinds (h41-zh-2-015): a table of tangerines
has no 橙子, as speakers say (没橙子？那就橘子); 橘子, which many speakers say of any orange, still
names the oranges on a table with no tangerine."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: Tangerines (an orange 1, a green 2) and a red apple 3 on a Chinese-valued table, a basket 20.
_TANGERINES = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="橘子" color="橙色" shape="球体" x="0.35" y="0.10" z="0.66" size="0.07"/>
  <object id="2" name="橘子" color="绿色" shape="球体" x="0.35" y="-0.10" z="0.66" size="0.07"/>
  <object id="3" name="苹果" color="红色" shape="球体" x="0.50" y="0.00" z="0.67" size="0.08"/>
  <object id="20" name="篮子" color="棕色" shape="长方体" x="0.40" y="-0.50" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip

#: Oranges 1, 2 and a red apple 3 on an English-valued table, a basket 20.
_ORANGES = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="orange" color="orange" shape="sphere" x="0.35" y="0.10" z="0.66" size="0.08"/>
  <object id="2" name="orange" color="orange" shape="sphere" x="0.35" y="-0.10" z="0.66" size="0.08"/>
  <object id="3" name="apple" color="red" shape="sphere" x="0.50" y="0.00" z="0.67" size="0.08"/>
  <object id="20" name="basket" color="brown" shape="box" x="0.40" y="-0.50" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip
BASKET = 20


@pytest.fixture(scope="module")
def tangerines() -> SemanticMap:
    return parse_map(_TANGERINES)


@pytest.fixture(scope="module")
def oranges() -> SemanticMap:
    return parse_map(_ORANGES)


def test_no_orange_among_tangerines(session_zh: SessionFactory, tangerines: SemanticMap) -> None:
    (reply,) = talk(session_zh, "桌上有几个橙子？", scene=tangerines)
    assert reply.act == "inform" and reply.answer == {"count": 0}, reply.text
    (reply,) = talk(session_zh, "桌上有几个橘子？", scene=tangerines)
    assert reply.act == "inform" and reply.answer == {"count": 2}, reply.text


def test_an_orange_asked_for_among_tangerines_is_missing(
    session_zh: SessionFactory, tangerines: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "那个橙子放到篮子里", scene=tangerines)
    assert reply.act == "mismatch" and "Obj_name" in reply.slots, reply.text


@pytest.mark.parametrize("say", ["两个橘子都放篮子里", "两个橙子都放篮子里"])
def test_tangerine_said_of_oranges(
    session_zh: SessionFactory, oranges: SemanticMap, say: str
) -> None:
    confirmed(talk(session_zh, say, scene=oranges), {1, 2}, BASKET)
