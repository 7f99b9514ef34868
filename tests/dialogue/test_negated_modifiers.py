"""A negation said of a colour or size inside a question or a request, in both languages
(issue 9 §2: a word that changes the meaning is understood or said back): "how many jars are
not white?", "the non-white jars", 有几个不是白色的罐子？, 把非白色的罐子放进盒子 count or take the
jars but the white ones, never every jar or only the white ones.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: three jars (white, white, red), a white cup, a yellow duck; one brown box.
_JARS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="jar" color="white" shape="cylinder" x="0.40" y="0.22" z="0.67" size="0.09"/>
  <object id="2" name="jar" color="white" shape="cylinder" x="0.40" y="0.08" z="0.67" size="0.09"/>
  <object id="3" name="jar" color="red" shape="cylinder" x="0.40" y="-0.06" z="0.67" size="0.09"/>
  <object id="4" name="cup" color="white" shape="cylinder" x="0.55" y="0.10" z="0.66" size="0.07"/>
  <object id="5" name="duck" color="yellow" shape="box" x="0.55" y="-0.10" z="0.66" size="0.06"/>
  <object id="10" name="box" color="brown" shape="box" x="0.30" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""
BOX = 10


@pytest.fixture(scope="module")
def jars() -> SemanticMap:
    return parse_map(_JARS)


@pytest.mark.parametrize(
    ("lang", "say"),
    [
        ("en", "How many jars are not white?"),
        ("en", "how many jars aren't white"),
        ("en", "How many non-white jars are there?"),
        ("zh", "有几个不是白色的罐子？"),
        ("zh", "不是白的罐子有几个？"),
    ],
)
def test_how_many_not_white_counts_the_others(
    session_en: SessionFactory,
    session_zh: SessionFactory,
    jars: SemanticMap,
    lang: str,
    say: str,
) -> None:
    (reply,) = talk(session_en if lang == "en" else session_zh, say, scene=jars)
    assert reply.act == "inform", reply.text
    for wrong in ("two", "three", "两个", "三个", "white jars", "白罐子"):
        assert wrong not in reply.text, reply.text
    assert "a jar" in reply.text or "a red jar" in reply.text or "一个" in reply.text, reply.text


@pytest.mark.parametrize(
    ("lang", "say"),
    [("en", "what is not white?"), ("en", "which things aren't white?")],
)
def test_what_is_not_white_lists_the_others(
    session_en: SessionFactory, jars: SemanticMap, lang: str, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=jars)
    assert "red jar" in reply.text and "yellow duck" in reply.text, reply.text
    assert "white" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("lang", "say"),
    [
        ("en", "put the non-white jars in the box"),
        ("zh", "把非白色的罐子都放进盒子"),
        ("zh", "把不是白色的罐子放进盒子"),
    ],
)
def test_a_request_for_the_non_white_takes_the_others(
    session_en: SessionFactory,
    session_zh: SessionFactory,
    jars: SemanticMap,
    lang: str,
    say: str,
) -> None:
    (reply,) = talk(session_en if lang == "en" else session_zh, say, scene=jars)
    assert moves(reply) == ({3}, {BOX}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "how many jars are not on the left?",
        "How many jars are there that are not on the left?",
        "put the jars that are not on the left in the box",
    ],
)
def test_a_negated_predicate_it_cannot_read_is_said_back(
    session_en: SessionFactory, jars: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=jars)
    assert "'not'" in reply.text, reply.text
    assert not reply.intentions, reply.text


def test_an_unread_word_with_a_place_read_apart_is_said_back(
    session_en: SessionFactory, jars: SemanticMap
) -> None:
    (reply,) = talk(session_en, "how many shiny jars are on the left?", scene=jars)
    assert "'shiny'" in reply.text, reply.text


@pytest.mark.parametrize("say", ["有几个罐子不在左边？", "哪些罐子不在左边？"])
def test_a_question_denying_where_things_are_says_the_negation_back(
    session_zh: SessionFactory, jars: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=jars)
    assert "“不”" in reply.text, reply.text
    assert "没有罐子" not in reply.text, reply.text
