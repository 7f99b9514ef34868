"""Shared by the node tests: the dds extra or a clean skip, a sample of every message type,
and the paper's dialogue (Section IV-F) as the user's side says it."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from sortbot.nodes.config import LaunchConfig
from sortbot.nodes.deps import MISSING, dds_available
from sortbot.nodes.msgs import robot, std

needs_dds = pytest.mark.skipif(not dds_available(), reason=MISSING)

#: The user's side of the paper's dialogue (Section IV-F), one copy for the tests and benchmarks.
PAPER: list[str] = json.loads(
    (Path(__file__).parents[2] / "data" / "eval" / "paper_dialogue.json").read_text("utf-8")
)["en"]


def scripted(config: LaunchConfig, tmp_path: Path) -> LaunchConfig:
    """``config`` on the paper's script, every output and journal in ``tmp_path`` (world.json,
    turns.json, reasoning.json, executed.json), learning off."""
    script = tmp_path / "paper.txt"
    script.write_text("\n".join(PAPER) + "\n")
    config = config.with_params("world", json=str(tmp_path / "world.json"))
    config = config.with_params(
        "speech_recognition", script=str(script), transcript=str(tmp_path / "turns.json")
    )
    config = config.with_params(
        "interactive_reasoning", no_learn=True, state=str(tmp_path / "reasoning.json")
    )
    return config.with_params("manipulator_control", executed=str(tmp_path / "executed.json"))


def header(frame: str = "robot") -> std.Header:
    return std.Header(std.Time(1_765_000_000, 123_456_789), frame)


def trajectory() -> std.JointTrajectory:
    point = std.JointTrajectoryPoint(
        (0.1, -0.2, 0.3), (0.0, 0.5, -0.5), (), (), std.Duration.of(0.25)
    )
    return std.JointTrajectory(header("base"), ("j1", "j2", "j3"), (point, point))


def intention() -> robot.Intention:
    act = robot.Action("move", std.Point(0.42, -0.08, 0.79))
    return robot.Intention(header(), "i-7f", 3, "sort", (4, 5), 7, (act, robot.Action("open")))


def explanation() -> robot.Explanation:
    return robot.Explanation(
        "en-sort-3",
        (0.8125,),
        "sort",
        ("Obj_name", "Obj_color", "Obj_size"),
        ("apple", "green", "小"),
        (0.0,),
        ("Obj_qty", "Des_name"),
        ("two readings",),
    )


SAMPLES: list[Any] = [
    std.String("put the two small green apples into the right basket"),
    std.String("把两个小青苹果放到右边的篮子里"),
    std.String(""),
    header(),
    std.Image(header("kinect"), 2, 3, "rgb8", 0, 9, bytes(range(18))),
    std.Image(
        header("kinect"), 1, 2, "32FC1", 0, 8, np.array([0.5, 1.5], dtype=np.float32).tobytes()
    ),
    std.CameraInfo(
        header("kinect"), 480, 640, "plumb_bob", (0.0,) * 5, (525.0,) * 9, (1.0,) * 9, (2.0,) * 12
    ),
    std.PointCloud2(
        header("kinect"),
        1,
        2,
        (std.PointField("x", 0, 7, 1), std.PointField("rgb", 12, 7, 1)),
        False,
        16,
        32,
        bytes(range(32)),
        True,
    ),
    std.JointState(header(), ("j1", "j2"), (0.5, -1.0), (0.0, 0.1), ()),
    trajectory(),
    robot.SemanticObject(4, "apple", "green", "sphere", std.Point(0.38, -0.08, 0.69), 0.065),
    robot.SemanticMap(
        header(),
        2,
        (
            robot.SemanticObject(1, "apple", "red", "sphere", std.Point(0.42, 0.05, 0.7), 0.09),
            robot.SemanticObject(
                6, "basket", "brown", "box", std.Point(0.1, 0.45, 0.65), 0.3, container=0
            ),
        ),
    ),
    intention(),
    robot.Reply(header(), "I want apples", "", "How many?", "ask", ("Obj_qty",)),
    robot.Reply(header(), "yes", "", "Okay.", "execute", (), (intention(),)),
    robot.Reply(header(), "", "outcome", "There are two.", "inform", (), (), True, 2, ()),
    robot.Reply(
        header(),
        "我要小青苹果",
        "",
        "你要几个？",
        "ask",
        ("Obj_qty",),
        explanation=explanation(),
    ),
    explanation(),
    robot.Explanation(notes=("confirmed",)),
    robot.Outcome(
        header(),
        "i-7f",
        "done",
        (robot.ObjectOutcome(4, True, 7), robot.ObjectOutcome(5, False, 0, "slipped", "it fell")),
        (3,),
        "done",
    ),
    robot.CameraMount(header(), 0.6, 0.1, 0.2, 1.1),
    robot.ControlSequence(
        header(),
        "i-7f",
        1,
        (
            robot.ControlStep("approach", trajectory()),
            robot.ControlStep("close", gripper="close", object_id=4, width=0.06),
        ),
    ),
    robot.Action("home", std.Point(0.2, 0.0, 0.9)),
    robot.ObjectOutcome(4, True, 7),
    robot.ControlStep("open", gripper="open"),
    robot.ArmStatus(header(), "i-7f", 1, 3, "failed", "collision", "the arm touched the table"),
]
