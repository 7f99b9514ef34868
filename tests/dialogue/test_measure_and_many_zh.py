"""只 after a number is its measure, 好多 asks "how many" only where the sentence asks (issue 9
§1, heldout13/20): 苹果同一只梨 is an apple and a pear (jieba's 同一 "the same" and 只
"only" read as 同 + 一只), 2只熊 two bears; a number said with one of two kinds joined by
"and" is that kind's own (两只鸭子和两只小熊: four things, not two of either); southwestern
有好多个苹果？ asks how many, while 好多苹果放到篮子里 says "many" (no number: asked).
Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# Three toy bears (1 brown, 2 white, 3 brown and far), two yellow ducks (4 near, 5 far), a
# pear (6) and an apple (7); a brown basket on the left (8), a white box on the right (9)
# with a duck (10) in it.
_TOYS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="熊" color="棕色" shape="box" x="0.30" y="0.25" z="0.67" size="0.10"/>
  <object id="2" name="熊" color="白色" shape="box" x="0.30" y="0.10" z="0.67" size="0.10"/>
  <object id="3" name="熊" color="棕色" shape="box" x="0.50" y="0.20" z="0.67" size="0.10"/>
  <object id="4" name="鸭子" color="黄色" shape="box" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="5" name="鸭子" color="黄色" shape="box" x="0.55" y="-0.10" z="0.66" size="0.08"/>
  <object id="6" name="梨" color="黄色" shape="sphere" x="0.45" y="0.00" z="0.66" size="0.08"/>
  <object id="7" name="苹果" color="红色" shape="sphere" x="0.45" y="-0.25" z="0.66" size="0.08"/>
  <object id="8" name="篮子" color="棕色" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="9" name="盒子" color="白色" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
  <object id="10" name="鸭子" color="黄色" shape="box" x="0.40" y="-0.55" z="0.67" size="0.08"/>
</semantic_map>
"""
BASKET, BOX = 8, 9


@pytest.fixture(scope="module")
def toys() -> SemanticMap:
    return parse_map(_TOYS)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把苹果同一只梨放进篮子", {6, 7}, BASKET),
        ("苹果同一只梨放进篮子", {6, 7}, BASKET),
        ("梨同一个苹果放进篮子", {6, 7}, BASKET),
        ("把苹果和一个梨放进篮子", {6, 7}, BASKET),
        ("两只鸭子和两只棕色的熊放进篮子", {1, 3, 4, 5}, BASKET),
        ("把2只鸭子放进篮子", {4, 5}, BASKET),
        ("一只梨同一只苹果都放到篮子里", {6, 7}, BASKET),
        # 同一只 after a verb stays "the same"
        ("把梨同苹果放进同一只篮子", {6, 7}, BASKET),
    ],
)
def test_a_measure_after_a_number_counts(
    session_zh: SessionFactory, toys: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=toys), moved, to)


def test_each_kind_keeps_its_number_when_one_must_be_chosen(
    session_zh: SessionFactory, toys: SemanticMap
) -> None:
    # one duck of two and all three bears: the robot asks which duck, never "which two"
    replies = talk(session_zh, "把一只鸭子同三只熊放进盒子", "近的那只", scene=toys)
    assert "鸭子" in replies[0].text and "熊" not in replies[0].text, replies[0].text
    confirmed(replies, {1, 2, 3, 4}, BOX)


@pytest.mark.parametrize(
    ("say", "count"),
    [
        ("有好多个熊？", 3),
        ("桌子上有好多只鸭子", 2),
        ("熊有好多个？", 3),
        ("一共有好多个熊嘛", 3),
        ("盒子里有好多只鸭子？", 1),
    ],
)
def test_haoduo_in_a_question_asks_how_many(
    session_zh: SessionFactory, toys: SemanticMap, say: str, count: int
) -> None:
    reply = talk(session_zh, say, scene=toys)[-1]
    assert reply.act == "inform" and reply.answer == {"count": count}, reply.text


@pytest.mark.parametrize("say", ["好多熊放到篮子里", "把好多鸭子放进盒子"])
def test_haoduo_in_a_request_is_many(
    session_zh: SessionFactory, toys: SemanticMap, say: str
) -> None:
    # "many": no number the robot can act on, so it asks how many (a bare plural)
    reply = talk(session_zh, say, scene=toys)[-1]
    assert reply.act == "ask" and "Obj_qty" in reply.slots, reply.text
