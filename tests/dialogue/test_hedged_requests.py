"""Hedged requests (issue 9; heldout42, a very polite, indirect speaker): "I wonder if the blue
cup could go into the basket", "I'd be grateful if…", "it would be lovely if…" are the polite
frame of a request, not a condition: before, the robot said back "if" and did nothing. A real
condition ("… if the red one is there") is still said back. In Chinese, the Minnan 歹势
("sorry to trouble you") is politeness, not a thing the table lacks."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, moves, talk

#: cups blue 1 and red 2, a teapot 3; a basket 4
_SHOP = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="blue" shape="cylinder" x="0.40" y="0.10" z="0.66" size="0.08"/>
  <object id="2" name="cup" color="red" shape="cylinder" x="0.40" y="-0.10" z="0.66" size="0.08"/>
  <object id="3" name="teapot" color="white" shape="sphere" x="0.55" y="0.00" z="0.68" size="0.12"/>
  <object id="4" name="basket" color="brown" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""
_SHOP_ZH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="茶杯" color="蓝色" shape="cylinder" x="0.40" y="0.10" z="0.66" size="0.08"/>
  <object id="2" name="茶杯" color="红色" shape="cylinder" x="0.40" y="-0.10" z="0.66" size="0.08"/>
  <object id="3" name="茶壶" color="白色" shape="sphere" x="0.55" y="0.00" z="0.68" size="0.12"/>
  <object id="4" name="托盘" color="棕色" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def shop() -> SemanticMap:
    return parse_map(_SHOP)


@pytest.mark.parametrize(
    "say",
    [
        "I wonder if the blue cup could perhaps go into the basket.",
        "I was wondering if the blue cup could go in the basket.",
        "I'd be grateful if the blue cup could go into the basket.",
        "If it isn't too much trouble, I wonder if the blue cup could go into the basket.",
        "It would be lovely if the blue cup could go into the basket.",
        "I'd be awfully grateful if the blue cup could go into the basket.",
        "It would be really wonderful if the blue cup could go into the basket.",
    ],
)
def test_a_hedged_request_is_a_request(
    session_en: SessionFactory, shop: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=shop)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1}, {4}), proposal.text


def test_a_hedged_question_is_a_question(session_en: SessionFactory, shop: SemanticMap) -> None:
    (reply,) = talk(session_en, "I wonder if you'd tell me how many cups there are?", scene=shop)
    assert reply.act == "inform" and reply.answer == {"count": 2}, reply.text


def test_a_real_condition_is_still_said_back(session_en: SessionFactory, shop: SemanticMap) -> None:
    (reply,) = talk(session_en, "put the blue cup in the basket if the teapot is empty", scene=shop)
    assert not reply.intentions and "'if'" in reply.text, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "歹势厚，可不可以麻烦你把那个蓝色的茶杯放到托盘里啦？",
        "那个蓝色的茶杯，歹势，帮我放进托盘里。",
        "蓝色的茶杯放托盘里，真歹势。",
    ],
)
def test_minnan_sorry_is_politeness(session_zh: SessionFactory, say: str) -> None:
    confirmed(talk(session_zh, say, scene=parse_map(_SHOP_ZH)), {1}, 4)
