"""A question the user answers in the same breath (issue 9 §1, echo then answer): "where should
the mask go... the red box?", "where do I want it? the grey tray", 黑杯子放哪儿？灰色的托盘 is
the user thinking aloud, not a question to the robot: the question names what to move (or
echoes the robot's "where?"), what follows says where. A where-question with no answer after
it, or about where a thing is or was put, is still a question. A shelf of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: 1 green mug (back left), 2 black mug (front right), 3 yellow pencil; a blue tray on the
#: left (4), a grey tray on the right (5).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="green" shape="cylinder" x="0.55" y="0.10" z="0.67" size="0.10"/>
  <object id="2" name="mug" color="black" shape="cylinder" x="0.30" y="-0.05" z="0.67" size="0.10"/>
  <object id="3" name="pencil" color="yellow" shape="box" x="0.40" y="0.00" z="0.63" size="0.14"/>
  <object id="4" name="tray" color="blue" shape="box" x="0.42" y="0.55" z="0.65" size="0.26"/>
  <object id="5" name="tray" color="grey" shape="box" x="0.42" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
LEFT_TRAY, RIGHT_TRAY = 4, 5


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("where does the black mug go? on the blue tray I think", {2}, LEFT_TRAY),
        ("Where should the green mug go... the grey tray? yes, put it there.", {1}, RIGHT_TRAY),
        ("hmm, where shall the pencil go, the blue tray", {3}, LEFT_TRAY),
    ],
)
def test_a_where_question_answered_at_once_is_the_request_en(
    session_en: SessionFactory, shelf: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "confirm" and moves(reply) == (moved, {to}), reply.text


@pytest.mark.parametrize("echo", ["where do I want it? the grey tray", "where to? the grey tray"])
def test_the_robots_question_echoed_then_answered_en(
    session_en: SessionFactory, shelf: SemanticMap, echo: str
) -> None:
    first, second = talk(session_en, "take the black mug", echo, scene=shelf)
    assert first.act == "ask" and "Des_name" in first.slots, first.text
    assert second.act == "confirm" and moves(second) == ({2}, {RIGHT_TRAY}), second.text


def test_a_where_question_answered_at_once_is_the_request_zh(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "绿色的杯子放哪儿？放到蓝色的托盘上吧", scene=shelf)
    assert reply.act == "confirm" and moves(reply) == ({1}, {LEFT_TRAY}), reply.text


def test_the_robots_question_echoed_then_answered_zh(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    first, second = talk(session_zh, "把黑色的杯子拿起来", "放哪儿呢？灰色的托盘", scene=shelf)
    assert first.act == "ask", first.text
    assert second.act == "confirm" and moves(second) == ({2}, {RIGHT_TRAY}), second.text


@pytest.mark.parametrize(
    "say", ["where should the green mug go?", "where is the black mug, on the left?"]
)
def test_a_where_question_with_no_answer_is_still_a_question(
    session_en: SessionFactory, shelf: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "inform" and reply.intention is None, reply.text


def test_a_question_about_the_last_move_is_no_request(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    replies = talk(
        session_en,
        "put the pencil on the grey tray",
        "yes",
        "where did you put the pencil? in the grey tray?",
        scene=shelf,
    )
    assert replies[-1].act == "inform", replies[-1].text
