"""The robot as a library: one object that owns a simulated world, a camera, a dialogue session
and an arm, and exposes what the robot does — look, talk, act, or a whole turn — with typed
events for whoever watches (a terminal, the web console, the DDS nodes)::

    from sortbot.robot import Robot

    with Robot.simulated(Path("data/scenes/platform.xml"), "en") as robot:
        robot.turn("put the big red apple into the left basket")
        print(robot.turn("yes").acts[0].told)  # done: a big red apple is in the left basket

The robot needs the ``sim`` and ``perception`` extras; its names are imported on first use, so
that its parts (``scene_check``, ``self_filter``, ``events``) work with the ``sim`` extra alone.
See ``docs/robot.md``.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sortbot.robot.arms import ARM_KINDS, ArmKind, CanBus
    from sortbot.robot.errors import RobotError
    from sortbot.robot.events import (
        Acted,
        Event,
        FrameSeen,
        JointsMoved,
        MapMade,
        ReplyGiven,
        Subscriber,
        Waiting,
    )
    from sortbot.robot.look import Look
    from sortbot.robot.result import ActProblem, ActResult, TurnResult
    from sortbot.robot.robot import ArmFactory, Robot
    from sortbot.robot.scene_check import SceneCheck, check_scene

#: Each public name and the submodule that defines it.
_WHERE = {
    "ARM_KINDS": "arms",
    "ActProblem": "result",
    "ActResult": "result",
    "Acted": "events",
    "ArmFactory": "robot",
    "ArmKind": "arms",
    "CanBus": "arms",
    "Event": "events",
    "FrameSeen": "events",
    "JointsMoved": "events",
    "Look": "look",
    "MapMade": "events",
    "ReplyGiven": "events",
    "Robot": "robot",
    "RobotError": "errors",
    "SceneCheck": "scene_check",
    "Subscriber": "events",
    "TurnResult": "result",
    "Waiting": "events",
    "check_scene": "scene_check",
}

__all__ = [
    "ARM_KINDS",
    "ActProblem",
    "ActResult",
    "Acted",
    "ArmFactory",
    "ArmKind",
    "CanBus",
    "Event",
    "FrameSeen",
    "JointsMoved",
    "Look",
    "MapMade",
    "ReplyGiven",
    "Robot",
    "RobotError",
    "SceneCheck",
    "Subscriber",
    "TurnResult",
    "Waiting",
    "check_scene",
]


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_WHERE[name]}"), name)
