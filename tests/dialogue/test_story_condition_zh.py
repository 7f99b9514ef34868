"""A condition said in a clause of its own before a request (要是盒子空着，就把…; 如果篮子满了，…)
changes what is asked: it is never a story clause left out, whatever it names, and the robot says
it back as it did before story clauses were read (test_request_frames_zh). Scene and sentences of
our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# A desk, Chinese-valued: a white eraser (橡皮, 1); a box (盒子, 2), a basket (篮子, 3).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="橡皮" color="白色" shape="箱形" x="0.45" y="0.10" z="0.61" size="0.03"/>
  <object id="2" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="3" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "word"),
    [
        ("要是盒子空着，就把橡皮放进盒子里。", "要是"),
        ("假如篮子空着，就把橡皮放到篮子里。", "假如"),
    ],
)
def test_a_condition_clause_is_said_back(
    session_zh: SessionFactory, desk: SemanticMap, say: str, word: str
) -> None:
    (reply,) = talk(session_zh, say, scene=desk)
    assert reply.act != "confirm" and word in reply.text, reply.text
