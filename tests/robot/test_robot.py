"""The robot as a library: look, talk, act and a whole turn in the simulated world, with the
events a subscriber sees."""

from __future__ import annotations

import itertools
import json
import math
from dataclasses import replace
from pathlib import Path
from typing import Any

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
        assert confirm.reply.act == "confirm" and confirm.acts == () and confirm.look is None
        apple_was = robot.world.pose(1)[0]
        done = robot.turn("yes")
        assert done.reply.act == "execute" and done.ok and len(done.acts) == 1
        assert done.acts[0].told == "done: a big red apple is in the left basket"
        assert done.look is robot.last_look and done.look.index == 1
        assert done.learned is None  # a basic case fits it closely: nothing new to learn
        assert robot.world.container_of(1) == 6
        # An intention naming something perception saw but the world does not have: nothing
        # moves, and the robot says which.
        assert done.reply.intention is not None
        refused = robot.act(replace(done.reply.intention, objects=(99,)))
        assert refused.problem == "unmatched" and not refused.ok and refused.outcome is None
        assert refused.told.endswith(": 99")
        # "Put it back": the robot takes the apple back to where it picked it up.
        assert robot.turn("put it back").reply.act == "confirm"
        back = robot.turn("yes")
        assert back.ok and back.acts[0].told == "done: a big red apple is back where it was"
        assert robot.world.container_of(1) is None and robot.moves == []
        assert math.dist(robot.world.pose(1)[0][:2], apple_was[:2]) < 0.05
        robot.write_report(tmp_path / "run.json")
        unsubscribe()
        robot.look()
    doc = json.loads((tmp_path / "run.json").read_text(encoding="utf-8"))
    assert [(i["act"], i["objects"]) for i in doc["intentions"]] == [("sort", [1]), ("return", [1])]
    assert all(i["ok"] for i in doc["intentions"]) and len(doc["intentions"][1]["back_to"]) == 1
    kernels = robot.say("wait_kernels")  # said only if the first look took over 2 s
    kinds = [type(e) for e in events if not (isinstance(e, Waiting) and e.what == kernels)]
    # The first look, the greeting, two replies, the motion, the outcome and the look after it.
    assert kinds[:3] == [Waiting, FrameSeen, Waiting] and kinds[3] is MapMade
    assert kinds.count(MapMade) == 3  # the look after unsubscribing is not seen
    assert kinds.count(ReplyGiven) == 5 and kinds.count(Acted) == 3
    moves = [e for e in events if isinstance(e, JointsMoved)]
    assert len(moves) > 30 and len(moves[0].positions) == len(moves[0].names) == 6
    assert all(b.time_s > a.time_s for a, b in itertools.pairwise(moves))
    assert kinds.index(JointsMoved) > kinds.index(ReplyGiven)
    told = [e.result.told for e in events if isinstance(e, Acted)]
    assert told[0] == "done: a big red apple is in the left basket"
    waits = [e.what for e in events if isinstance(e, Waiting)]
    assert "(moving the arm…)" in waits and "(looking at the table…)" in waits


def test_a_slow_first_look_says_what_it_waits_for(monkeypatch: pytest.MonkeyPatch) -> None:
    """Issue 9 §3: a wait over 2 s at start-up (the kernels compiling on a fresh install, here
    a first look held until the wait is told) is told while it lasts, not after. The look ends
    on the event, not after a fixed sleep, so a loaded machine cannot race it."""
    import threading
    import time

    import sortbot.robot.robot as module

    real = module.perceive  # type: ignore[attr-defined]
    told_at: list[float] = []
    told = threading.Event()
    during: list[bool] = []  # per slowed look: had the wait been told before it ended?

    def slow(*args: object, **kwargs: object) -> object:
        if not during:
            during.append(told.wait(60))  # never told: the look ends after 60 s, untold
        return real(*args, **kwargs)  # type: ignore[arg-type]

    def note(event: object) -> None:
        if getattr(event, "what", "") == kernels:
            told_at.append(time.monotonic())
            told.set()

    monkeypatch.setattr(module, "perceive", slow)
    robot = Robot.simulated(PLATFORM, "en", learn=False)
    kernels = robot.say("wait_kernels")
    robot.subscribe(note)
    start = time.monotonic()
    with robot:
        pass
    assert during == [True], "the wait was not told while the first look lasted"
    assert len(told_at) == 1
    assert told_at[0] - start >= 2.0  # not before the wait was long (a delay only adds to it)


class _CountingCamera:
    """A camera that notes the noise seed of every frame it renders."""

    def __init__(self, camera: Any) -> None:
        self.camera = camera
        self.seeds: list[int] = []

    def render(self, world: Any, seed: int = 0) -> Any:
        self.seeds.append(seed)
        return self.camera.render(world, seed=seed)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.camera, name)


def test_a_look_fuses_the_frames_it_takes() -> None:
    """Issue 15: each look renders ``frames`` frames of the still scene and perceives their
    fusion; one frame is the old look."""
    for frames in (3, 1):
        robot = Robot.simulated(PLATFORM, "en", learn=False, frames=frames)
        camera = _CountingCamera(robot.camera)
        robot.camera = camera  # type: ignore[assignment]
        with robot:
            assert len(robot.last_look.perceived) == 7
        assert len(camera.seeds) == frames and len(set(camera.seeds)) == frames
    with pytest.raises(ValueError, match="at least one frame"):
        Robot.simulated(PLATFORM, "en", learn=False, frames=0)


@pytest.mark.slow
def test_an_undo_and_a_new_destination_in_one_utterance_move_in_order(tmp_path: Path) -> None:
    # issue 9 §2: "undo that, I meant the right basket" is two parts confirmed together; the
    # look after the first sort gives the apple a new id, and the plan still names it
    robot = Robot.simulated(PLATFORM, "en", learned=tmp_path / "learned.json")
    with robot:
        robot.turn("put the big red apple into the left basket")
        assert robot.turn("yes").ok and robot.world.container_of(1) == 6
        plan = robot.turn("undo that, I meant the right basket").reply
        assert plan.act == "confirm" and [i.act for i in plan.intentions] == ["return", "sort"]
        done = robot.turn("yes")
        assert done.ok and [a.told for a in done.acts] == [
            "done: a big red apple is back where it was",
            "done: a big red apple is in the right basket",
        ]
        assert robot.world.container_of(1) == 7
