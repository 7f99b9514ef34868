"""A Chinese modifier the robot cannot read, said of the object (issue 9, charter: a word that
changes the meaning is said back, never ignored), as English's unread adjective is.

- Before the object's noun (闪亮的杯子, 那个旧杯子, 闪亮杯子) or with no noun (闪亮的那个), where
  several things fit the rest, the word is said back through the phrasebook and the robot
  asks which; nothing moves. Where the rest singles one out (one pear) it goes on with no
  remark.
- Particles and fillers are no such word (的, 那个, 啲, 嘛, 哈, 噻, 呗, 啊), nor is a word said of
  the destination (放进闪亮的盒子).
- Questions in both languages ("how many shiny cups are there?", 有几个闪亮的罐子？) say the
  word back and tell what there is of the rest, never a count made as if it were not said.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: two cups (white left, red middle), three jars (two white, one red), two yellow ducks, one
#: green pear, a white egg in a white bowl; two brown boxes, back left (21) and front right (22).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="white" shape="cylinder" x="0.30" y="0.20" z="0.66" size="0.07"/>
  <object id="2" name="cup" color="red" shape="cylinder" x="0.30" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="jar" color="white" shape="cylinder" x="0.45" y="0.25" z="0.67" size="0.09"/>
  <object id="4" name="jar" color="white" shape="cylinder" x="0.45" y="0.10" z="0.67" size="0.09"/>
  <object id="5" name="jar" color="red" shape="cylinder" x="0.45" y="-0.05" z="0.67" size="0.09"/>
  <object id="6" name="duck" color="yellow" shape="box" x="0.55" y="0.20" z="0.66" size="0.06"/>
  <object id="7" name="duck" color="yellow" shape="box" x="0.55" y="0.05" z="0.66" size="0.06"/>
  <object id="8" name="pear" color="green" shape="sphere" x="0.55" y="-0.10" z="0.66" size="0.07"/>
  <object id="9" name="egg" color="white" shape="sphere" x="0.40" y="-0.30" z="0.67" size="0.05"/>
  <object id="20" name="bowl" color="white" shape="cylinder" x="0.40" y="-0.30" z="0.65" size="0.18"/>
  <object id="21" name="box" color="brown" shape="box" x="0.62" y="0.45" z="0.65" size="0.22"/>
  <object id="22" name="box" color="brown" shape="box" x="0.25" y="-0.50" z="0.65" size="0.22"/>
</semantic_map>
"""
BACK_LEFT_BOX, FRONT_RIGHT_BOX = 21, 22


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "word"),
    [
        ("把闪亮的杯子放进左边的盒子", "闪亮"),
        ("把那个旧杯子放到左边的盒子里", "旧"),
        ("闪亮杯子放左边盒子嘛", "闪亮"),
        ("把两个闪亮的罐子里头那个放进左边的盒子", "闪亮"),
        ("把闪亮的杯子都放进左边的盒子", "闪亮"),
        ("把闪亮的那个放进左边的盒子", "闪亮"),
    ],
)
def test_an_unread_modifier_among_several_is_said_back(
    session_zh: SessionFactory, shelf: SemanticMap, say: str, word: str
) -> None:
    (reply,) = talk(session_zh, say, scene=shelf)
    assert reply.act != "confirm", reply.text
    assert not reply.intentions, reply.text
    assert f"“{word}”" in reply.text, reply.text


def test_after_the_word_is_said_back_an_answer_settles_it(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    *_, last = talk(session_zh, "把闪亮的杯子放进左边的盒子", "白色的那个", "对", scene=shelf)
    assert moves(last) == ({1}, {BACK_LEFT_BOX}), last.text


@pytest.mark.parametrize(
    "say",
    [
        "把杯子放进闪亮的盒子",  # the destination's word
        "把闪亮的梨放进左边的盒子",  # one pear: the word cannot change which
        "把白的杯子放进左边的盒子嘛",
        "哈，把白色的杯子放进左边的盒子噻",
        "把那个红杯子放进左边的盒子呗",
        "把啲白色的杯子放入左边的盒子啊",
    ],
)
def test_no_word_is_said_back_where_none_changes_the_meaning(
    session_zh: SessionFactory, shelf: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=shelf)
    assert "不明白" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("lang", "say", "word"),
    [
        ("zh", "有几个闪亮的罐子？", "“闪亮”"),
        ("zh", "闪亮的杯子是什么颜色的？", "“闪亮”"),
        ("en", "how many shiny cups are there?", "'shiny'"),
        ("en", "How many florpy jars are on the table?", "'florpy'"),
        ("en", "what colour is the shiny cup?", "'shiny'"),
    ],
)
def test_a_question_with_an_unread_word_says_it_back(
    session_zh: SessionFactory,
    session_en: SessionFactory,
    shelf: SemanticMap,
    lang: str,
    say: str,
    word: str,
) -> None:
    (reply,) = talk(session_zh if lang == "zh" else session_en, say, scene=shelf)
    assert word in reply.text, reply.text
    for count in ("two cups", "three jars", "两个杯子", "三个罐子"):
        assert count not in reply.text, reply.text  # no count of the rest as the answer


@pytest.mark.parametrize(
    ("lang", "say"),
    [("zh", "闪亮的梨是什么颜色的？"), ("en", "what colour is the shiny pear?")],
)
def test_a_question_about_the_only_one_is_answered(
    session_zh: SessionFactory, session_en: SessionFactory, shelf: SemanticMap, lang: str, say: str
) -> None:
    (reply,) = talk(session_zh if lang == "zh" else session_en, say, scene=shelf)
    assert reply.act == "inform", reply.text
    assert "绿" in reply.text or "green" in reply.text, reply.text
