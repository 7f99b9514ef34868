"""Wu (Shanghai) 拨 before a thing is 把 (拨伊放到篮子里, 拨搿只苹果…); 拨我 stays 给我."""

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

BASKET = 20


@pytest.fixture(scope="module")
def tangerines() -> SemanticMap:
    return parse_map(_TANGERINES)


@pytest.mark.parametrize("say", ["两只橘子，拨伊拉侪放到篮子里", "橘子拨伊拉侪放到篮子里"])
def test_wu_bo_is_ba(session_zh: SessionFactory, tangerines: SemanticMap, say: str) -> None:
    confirmed(talk(session_zh, say, scene=tangerines), {1, 2}, BASKET)


@pytest.mark.parametrize(
    ("say", "moved"), [("拨红苹果放到篮子里", {3}), ("两只橘子拨我放到篮子里", {1, 2})]
)
def test_bo_before_a_description_or_the_speaker(
    session_zh: SessionFactory, tangerines: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=tangerines), moved, BASKET)


def test_wu_bo_alone_names_nothing(session_zh: SessionFactory, tangerines: SemanticMap) -> None:
    (reply,) = talk(session_zh, "拨伊拉侪放到篮子里", scene=tangerines)
    assert reply.act == "ask" and "拨" not in reply.text, reply.text  # them: which?
