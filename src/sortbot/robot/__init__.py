"""The robot as a library: one object that owns a simulated world, a camera, a dialogue session
and an arm, and exposes what the robot does — look, talk, act, or a whole turn — with typed
events for whoever watches (a terminal, the web console, the DDS nodes)::

    from sortbot.robot import Robot

    with Robot.simulated(Path("data/scenes/platform.xml"), "en") as robot:
        robot.turn("put the big red apple into the left basket")
        print(robot.turn("yes").acted.told)  # done: a big red apple is in the left basket

Needs the ``sim`` and ``perception`` extras. See ``docs/robot.md``.
"""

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
    "Subscriber",
    "TurnResult",
    "Waiting",
]
