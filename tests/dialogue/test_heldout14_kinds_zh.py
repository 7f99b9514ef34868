"""Chinese kinds of failure heldout14 and heldout15 showed (issue 9 §1), each with a scene and
sentences of our own, then the episodes themselves.

A tidying verb's "all of them" (收起来) gives way to a place that singles one out (离你最近的
杯子收起来: the nearest cup). 正 before a place (正中间, 正前方) is "right at" that place. Two or
more kinds joined by 和 with no number, each of which the table holds one of (柠檬和香蕉), are
one of each, with or without 把, and a question about them (柠檬和香蕉在哪里) asks about both,
counted as things, not as lemons; a kind the table holds several of is still asked about.
One thing of a kind counted with a numeral and nothing particular (拿一个蛋挞, 挑个杯子) lets the
robot take any of those that fit and say which, as in English; 另一个 at that proposal
turns the robot's choice down (the 一 says no new number), and 那个杯子 is still asked about.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot.eval.episodes import read_episodes
from sortbot.eval.runner import Resources, make_robot
from sortbot.eval.user import play
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

_DATA = Path(__file__).resolve().parents[2] / "data"

#: A kitchen counter: front row four white cups (1-4, left to right); second row a lemon 5, a
#: banana 6, a red apple 7; back a green apple 8 and a red apple 9 in the basket. A basket (10,
#: left), a box (11, right), a tray (12, back).
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="白色" shape="圆柱形" x="0.30" y="0.25" z="0.66" size="0.08"/>
  <object id="2" name="杯子" color="白色" shape="圆柱形" x="0.30" y="0.10" z="0.66" size="0.08"/>
  <object id="3" name="杯子" color="白色" shape="圆柱形" x="0.30" y="-0.03" z="0.66" size="0.08"/>
  <object id="4" name="杯子" color="白色" shape="圆柱形" x="0.30" y="-0.20" z="0.66" size="0.08"/>
  <object id="5" name="柠檬" color="黄色" shape="球形" x="0.45" y="0.15" z="0.66" size="0.07"/>
  <object id="6" name="香蕉" color="黄色" shape="圆柱形" x="0.45" y="0.00" z="0.66" size="0.15"/>
  <object id="7" name="苹果" color="红色" shape="球形" x="0.45" y="-0.15" z="0.66" size="0.08"/>
  <object id="8" name="苹果" color="绿色" shape="球形" x="0.62" y="0.05" z="0.66" size="0.08"/>
  <object id="10" name="篮子" color="棕色" shape="箱形" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="9" name="苹果" color="红色" shape="球形" x="0.40" y="0.55" z="0.68" size="0.08"/>
  <object id="11" name="盒子" color="白色" shape="箱形" x="0.40" y="-0.55" z="0.65" size="0.26"/>
  <object id="12" name="托盘" color="灰色" shape="箱形" x="0.80" y="0.00" z="0.65" size="0.30"/>
</semantic_map>
"""
BASKET, BOX, TRAY = 10, 11, 12


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


# -- a tidying verb and a place that singles one out ---------------------------------------------
@pytest.mark.parametrize(
    "line",
    ["离你最近的杯子，帮我收起来。", "把离你最近的杯子收起来", "离机器人最近的那个杯子收一下"],
)
def test_the_nearest_one_put_away_is_one(
    session_zh: SessionFactory, counter: SemanticMap, line: str
) -> None:
    confirmed(talk(session_zh, line, "盒子", scene=counter), {3}, BOX)


def test_put_away_with_no_place_is_all_of_them(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    confirmed(talk(session_zh, "把杯子收起来", "盒子", scene=counter), {1, 2, 3, 4}, BOX)


# -- 正 before a place --------------------------------------------------------------------------
@pytest.mark.parametrize(
    "line", ["第二排正中间那个东西，帮我放进篮子里。", "把第二排正中间的那个放进篮子里"]
)
def test_right_in_the_middle(session_zh: SessionFactory, counter: SemanticMap, line: str) -> None:
    confirmed(talk(session_zh, line, scene=counter), {6}, BASKET)


# -- kinds joined by 和, one of each on the table -----------------------------------------------
@pytest.mark.parametrize(
    "line", ["把柠檬和香蕉放进盒子", "柠檬和香蕉放进盒子里", "帮我把香蕉和柠檬放到盒子里"]
)
def test_two_kinds_the_table_holds_one_of_each(
    session_zh: SessionFactory, counter: SemanticMap, line: str
) -> None:
    confirmed(talk(session_zh, line, scene=counter), {5, 6}, BOX)


def test_a_kind_of_several_is_still_asked_about(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "把苹果和柠檬放进盒子", scene=counter)
    assert reply.act in ("ask", "mismatch") and reply.intention is None, reply.text


# -- a question about two kinds -------------------------------------------------------------------
def test_where_are_two_kinds_answers_both(session_zh: SessionFactory, counter: SemanticMap) -> None:
    (reply,) = talk(session_zh, "柠檬和香蕉在哪里", scene=counter)
    assert reply.act == "inform" and reply.answer == {"objects": [5, 6]}, reply.text
    assert reply.text.startswith("有两个东西"), reply.text  # not "two lemons"


# -- a singular indefinite -----------------------------------------------------------------------
@pytest.mark.parametrize("line", ["拿一个杯子放进盒子里", "挑个杯子放到盒子里"])
def test_one_of_a_kind_lets_the_robot_choose(
    session_zh: SessionFactory, counter: SemanticMap, line: str
) -> None:
    (reply,) = talk(session_zh, line, scene=counter)
    assert reply.act == "confirm" and reply.intention is not None, reply.text
    (chosen,) = reply.intention.objects
    assert chosen in {1, 2, 3, 4} and reply.intention.to == BOX
    assert "我拿" in reply.text  # it says which one it took


@pytest.mark.parametrize("answer", ["另一个", "不对，另一个", "不是这个，另一个"])
def test_another_one_turns_the_choice_down(
    session_zh: SessionFactory, counter: SemanticMap, answer: str
) -> None:
    first, second = talk(session_zh, "拿一个杯子放进盒子里", answer, scene=counter)
    assert first.intention is not None and second.intention is not None, second.text
    assert second.act == "confirm" and second.intention.to == BOX, second.text
    assert set(second.intention.objects) <= {1, 2, 3, 4}
    assert second.intention.objects != first.intention.objects


def test_that_cup_is_asked_about(session_zh: SessionFactory, counter: SemanticMap) -> None:
    (reply,) = talk(session_zh, "拿那个杯子放进盒子里", scene=counter)
    assert reply.act in ("ask", "mismatch") and reply.intention is None, reply.text


# -- the episodes --------------------------------------------------------------------------------
@pytest.mark.parametrize("ident", ["h14-zh-3-007", "h14-zh-1-036", "h14-zh-3-036", "h15-zh-3-038"])
def test_heldout_episodes(ident: str) -> None:
    folder = _DATA / ("heldout14" if ident.startswith("h14") else "heldout15")
    episodes, bad = read_episodes(folder / "zh.jsonl")
    assert not bad
    episode = next(e for e in episodes if e.id == ident)
    result = play(episode, make_robot("proposed", episode, Resources()))
    assert result.correct, result.reason
