"""The robot as a library: look, talk, act and a whole turn in the simulated world, with the
events a subscriber sees."""

from __future__ import annotations

import itertools
import json
from dataclasses import replace
from pathlib import Path

import pytest

pytest.importorskip("pybullet", reason="the simulator is the 'sim' extra: bash scripts/setup.sh")
pytest.importorskip("numba", reason="perception is the 'perception' extra: bash scripts/setup.sh")

from sortbot import data_dir
from sortbot.robot import (
    Acted,
    Event,
    FrameSeen,
    JointsMoved,
    MapMade,
    ReplyGiven,
    Robot,
    RobotError,
    Waiting,
)

PLATFORM = data_dir() / "scenes" / "platform.xml"


@pytest.mark.slow
def test_a_whole_sorting_turn_with_its_events(tmp_path: Path) -> None:
    robot = Robot.simulated(PLATFORM, "en", learned=tmp_path / "learned.json")
    events: list[Event] = []
    unsubscribe = robot.subscribe(events.append)
    with pytest.raises(RobotError, match="not set up"):
        robot.session  # noqa: B018
    with robot:
        first = robot.last_look
        assert len(first.perceived) == 7 and len(first.to_world) == 7
        assert robot.sees() == "(I see 7 objects.)"
        assert robot.greet().act == "greet"
        confirm = robot.turn("put the big red apple into the left basket")
        assert confirm.reply.act == "confirm" and confirm.acted is None and confirm.look is None
        done = robot.turn("yes")
        assert done.reply.act == "execute" and done.acted is not None and done.acted.ok
        assert done.acted.told == "done: a big red apple is in the left basket"
        assert done.look is robot.last_look and done.look.index == 1
        assert done.learned is None  # a basic case fits it closely: nothing new to learn
        assert robot.world.container_of(1) == 6
        # An intention naming something perception saw but the world does not have: nothing
        # moves, and the robot says which.
        assert done.reply.intention is not None
        refused = robot.act(replace(done.reply.intention, objects=(99,)))
        assert refused.problem == "unmatched" and not refused.ok and refused.outcome is None
        assert refused.told.endswith(": 99")
        robot.write_report(tmp_path / "run.json")
        unsubscribe()
        robot.look()
    doc = json.loads((tmp_path / "run.json").read_text(encoding="utf-8"))
    assert [i["objects"] for i in doc["intentions"]] == [[1]] and doc["intentions"][0]["ok"]
    kinds = [type(e) for e in events]
    # The first look, the greeting, two replies, the motion, the outcome and the look after it.
    assert kinds[:3] == [Waiting, FrameSeen, Waiting] and kinds[3] is MapMade
    assert kinds.count(MapMade) == 2  # the look after unsubscribing is not seen
    assert kinds.count(ReplyGiven) == 3 and kinds.count(Acted) == 2
    moves = [e for e in events if isinstance(e, JointsMoved)]
    assert len(moves) > 30 and len(moves[0].positions) == len(moves[0].names) == 6
    assert all(b.time_s > a.time_s for a, b in itertools.pairwise(moves))
    assert kinds.index(JointsMoved) > kinds.index(ReplyGiven)
    told = [e.result.told for e in events if isinstance(e, Acted)]
    assert told[0] == "done: a big red apple is in the left basket"
    waits = [e.what for e in events if isinstance(e, Waiting)]
    assert "(moving the arm…)" in waits and "(looking at the table…)" in waits
