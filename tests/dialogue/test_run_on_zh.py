"""Chinese commands run together with no punctuation (voice input, issue 9 §2): each is
understood and confirmed in order; one command said with no break stays one."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="本子" color="红色" shape="长方体" x="0.40" y="0.20" z="0.66" size="0.12"/>
  <object id="2" name="本子" color="蓝色" shape="长方体" x="0.40" y="0.00" z="0.66" size="0.12"/>
  <object id="3" name="杯子" color="白色" shape="圆柱体" x="0.50" y="-0.15" z="0.66" size="0.08"/>
  <object id="4" name="笔" color="黑色" shape="圆柱体" x="0.55" y="0.10" z="0.61" size="0.02"/>
  <object id="10" name="盒子" color="白色" shape="长方体" x="0.75" y="0.30" z="0.65" size="0.24"/>
  <object id="11" name="篮子" color="棕色" shape="长方体" x="0.75" y="-0.30" z="0.65" size="0.28"/>
</semantic_map>
"""


@pytest.fixture
def desk() -> SemanticMap:
    return parse_map(DESK)


@pytest.mark.parametrize(
    ("line", "plan"),
    [
        ("红本子放盒子里蓝本子放篮子里", [((1,), 10), ((2,), 11)]),
        ("把红本子放进盒子里把杯子放进篮子", [((1,), 10), ((3,), 11)]),
        ("杯子放篮子里笔放盒子里面", [((3,), 11), ((4,), 10)]),
        ("红本子放盒子里面蓝本子放篮子里笔放盒子里", [((1,), 10), ((2,), 11), ((4,), 10)]),
    ],
)
def test_commands_run_together_are_each_done_in_order(
    session_zh: SessionFactory,
    desk: SemanticMap,
    line: str,
    plan: list[tuple[tuple[int, ...], int]],
) -> None:
    (reply,) = talk(session_zh, line, scene=desk)
    assert reply.act == "confirm", reply.text
    assert [(i.objects, i.to) for i in reply.intentions] == plan, reply.text


def test_one_command_with_two_things_stays_one(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "把红本子和杯子放进篮子里", scene=desk)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1, 3}, {11}), reply.text
