"""Replies name a thing with the user's own word when it is one of the language's words for it
(issue 9 §1, heldout17: the user says 马铃薯, the robot answered 土豆): a complaint, a count
and a question about the number keep it; choices listed name each thing as the map does. Our
own scene and sentences."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

#: An English-valued pantry: 1 a big and 2 a small yellow potato, 3 a red pepper; a white bin
#: (4, left) and a brown basket (5, right).
_PANTRY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="potato" color="yellow" shape="sphere" x="0.30" y="0.20" z="0.68" size="0.11"/>
  <object id="2" name="potato" color="yellow" shape="sphere" x="0.30" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="pepper" color="red" shape="sphere" x="0.50" y="-0.10" z="0.66" size="0.08"/>
  <object id="4" name="bin" color="white" shape="cylinder" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="5" name="basket" color="brown" shape="box" x="0.45" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def pantry() -> SemanticMap:
    return parse_map(_PANTRY)


@pytest.mark.parametrize("word", ["马铃薯", "土豆"])
def test_a_complaint_keeps_the_users_word(
    session_zh: SessionFactory, pantry: SemanticMap, word: str
) -> None:
    other = "土豆" if word == "马铃薯" else "马铃薯"
    reply = talk(session_zh, f"把绿色的{word}放进篮子", scene=pantry)[-1]
    assert reply.act == "mismatch" and word in reply.text and other not in reply.text, reply.text


def test_a_count_keeps_the_users_word(session_zh: SessionFactory, pantry: SemanticMap) -> None:
    reply = talk(session_zh, "桌上有几个紫色的马铃薯？", scene=pantry)[-1]
    assert "马铃薯" in reply.text and "土豆" not in reply.text, reply.text


def test_a_container_complaint_keeps_the_users_word(
    session_zh: SessionFactory, pantry: SemanticMap
) -> None:
    reply = talk(session_zh, "红辣椒放到黑色的桶子里", scene=pantry)[-1]
    assert reply.act == "mismatch" and "桶子" in reply.text, reply.text
    assert "垃圾桶" not in reply.text, reply.text


def test_a_question_of_number_keeps_the_users_word(
    session_zh: SessionFactory, pantry: SemanticMap
) -> None:
    reply = talk(session_zh, "马铃薯放篮子", scene=pantry)[-1]
    assert "马铃薯" in reply.text and "土豆" not in reply.text, reply.text


def test_a_word_that_says_more_is_not_kept(session_zh: SessionFactory, pantry: SemanticMap) -> None:
    # 大土豆 is the lexicon's word with a size in it: the reply says the size once
    reply = talk(session_zh, "把绿色的大土豆放进篮子", scene=pantry)[-1]
    assert "大大" not in reply.text and "大土豆土豆" not in reply.text, reply.text


#: A Chinese-valued stall in mainland words: 1 a green 卷心菜, 2 and 3 green 番石榴; a 篮子 (4).
_STALL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="卷心菜" color="绿色" shape="球形" x="0.40" y="0.20" z="0.72" size="0.20"/>
  <object id="2" name="番石榴" color="绿色" shape="球形" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="3" name="番石榴" color="绿色" shape="球形" x="0.30" y="-0.25" z="0.66" size="0.08"/>
  <object id="4" name="篮子" color="棕色" shape="箱形" x="0.45" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize(("word", "mainland"), [("高丽菜", "卷心菜"), ("芭乐", "番石榴")])
def test_a_taiwan_word_is_understood_and_kept(
    word: str, mainland: str, session_zh: SessionFactory
) -> None:
    stall = parse_map(_STALL)
    reply = talk(session_zh, f"把红色的{word}放进篮子", scene=stall)[-1]
    assert reply.act == "mismatch" and word in reply.text, reply.text
    assert mainland not in reply.text, reply.text


def test_a_word_with_more_in_its_sense_is_not_kept(
    session_zh: SessionFactory, pantry: SemanticMap
) -> None:
    # 红辣椒 is "hot red pepper": the reply names the pepper by the map's kind, the colour once
    reply = talk(session_zh, "绿色的红辣椒放篮子", scene=pantry)[-1]
    assert reply.act == "mismatch" and "绿红辣椒" not in reply.text, reply.text
