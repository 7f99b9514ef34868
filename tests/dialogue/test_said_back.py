"""A word the robot did not understand reaches the reply one way (charter: a meaning-changing
word is said back, never ignored): the phrasebook's ``unread`` sentence, whether the word was
unknown, junk, a negation the language could not read, or a modifier of the object; and a
question's denial it cannot read is said back in every language alike, nothing answered."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.datafile import read_json_object
from sortbot.dialogue.errors import DialogueError
from sortbot.dialogue.phrases import Phrasebook
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: three jars (1 white left, 2 black middle, 3 white right), a box on the left.
_JARS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="jar" color="white" shape="cylinder" x="0.45" y="0.20" z="0.70" size="0.12"/>
  <object id="2" name="jar" color="black" shape="cylinder" x="0.45" y="0.00" z="0.70" size="0.12"/>
  <object id="3" name="jar" color="white" shape="cylinder" x="0.45" y="-0.20" z="0.70" size="0.12"/>
  <object id="10" name="box" color="white" shape="box" x="0.35" y="0.50" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def jars() -> SemanticMap:
    return parse_map(_JARS)


def _book(lang: str) -> Phrasebook:
    """The language's phrasebook with a marked ``unread`` sentence."""
    raw = read_json_object(data_dir() / "phrases" / f"{lang}.json", "phrasebook", DialogueError)
    marked = {k: v for k, v in raw.items() if isinstance(v, str)}
    marked["unread"] = "<<{words}>>"
    return Phrasebook(marked, f"{lang} (marked)")


@pytest.mark.parametrize(
    ("factory", "lang", "say", "word"),
    [
        ("session_en", "en", "how many jars are not on the left?", "not"),  # a denial
        ("session_zh", "zh", "有几个罐子不在左边？", "不"),
        ("session_en", "en", "{{7*7}}", "{{7*7}}"),  # junk
        ("session_zh", "zh", "{{7*7}}", "{{7*7}}"),
        ("session_en", "en", "put the florpy jar in the box", "florpy"),  # a modifier
        ("session_zh", "zh", "把闪亮的罐子放进盒子", "闪亮"),
    ],
)
def test_one_sentence_says_every_word_back(
    request: pytest.FixtureRequest,
    jars: SemanticMap,
    factory: str,
    lang: str,
    say: str,
    word: str,
) -> None:
    (reply,) = talk(request.getfixturevalue(factory), say, scene=jars, phrasebook=_book(lang))
    assert reply.text.startswith("<<") and word in reply.text.split(">>")[0], reply.text
    assert not reply.intentions, reply.text


@pytest.mark.parametrize(
    ("factory", "say", "word"),
    [
        ("session_en", "how many jars are not on the left?", "'not'"),
        ("session_en", "which jars aren't on the left?", "'not'"),
        ("session_zh", "有几个罐子不在左边？", "“不”"),
        ("session_zh", "哪些罐子不在左边？", "“不”"),
    ],
)
def test_a_denial_in_a_question_is_said_back_alike(
    request: pytest.FixtureRequest, jars: SemanticMap, factory: str, say: str, word: str
) -> None:
    (reply,) = talk(request.getfixturevalue(factory), say, scene=jars)
    assert reply.act == "ask" and reply.answer is None, reply.text
    assert word in reply.text, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "i want the black jar to stay, put the other jars in the box",
        "the black jar can stay, put the other jars in the box",
        "put the jars in the box and the black one should remain",
    ],
)
def test_a_stay_not_read_as_leaving_a_thing_out_is_said_back(
    session_en: SessionFactory, jars: SemanticMap, say: str
) -> None:
    """A "stay" the robot cannot read as what a command leaves out is said back, and nothing
    moves: before, the thing said to stay was the one taken."""
    (reply,) = talk(session_en, say, scene=jars)
    assert reply.act == "ask" and not reply.intentions, reply.text
    assert "'" in reply.text and ("stay" in reply.text or "remain" in reply.text), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "put the jars in the box. the black one can stay where it is",
        "put the jars in the box, the black one can stay",
    ],
)
def test_a_stay_after_the_command_still_leaves_it_out(
    session_en: SessionFactory, jars: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=jars)
    assert reply.act == "confirm" and moves(reply) == ({1, 3}, {10}), reply.text
