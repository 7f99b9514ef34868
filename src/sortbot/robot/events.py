"""What the robot tells its subscribers (:meth:`sortbot.robot.Robot.subscribe`), as typed values.

Each event is a frozen dataclass; ``Event`` is their union, so a subscriber matches on the type::

    def on_event(event: Event) -> None:
        match event:
            case JointsMoved(positions=q):
                ...

Callbacks run in the thread that drives the robot (the arm's motion included), in the order
the robot does things: keep them short, or hand the event to a queue.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sortbot.dialogue.reply import Reply
from sortbot.robot.look import Look
from sortbot.robot.result import ActResult
from sortbot.sensor.frame import RGBDFrame


@dataclass(frozen=True)
class FrameSeen:
    """The camera took a frame (before perception)."""

    index: int
    frame: RGBDFrame


@dataclass(frozen=True)
class MapMade:
    """Perception made a semantic map of the frame, matched to the world's objects."""

    look: Look


@dataclass(frozen=True)
class ReplyGiven:
    """The robot answered ``said`` (None for the greeting) with ``reply``."""

    said: str | None
    reply: Reply


@dataclass(frozen=True)
class JointsMoved:
    """The arm's measured joint positions (radians) while it moves, ~30 times a simulated
    second; ``time_s`` is the simulated time since the world was built."""

    names: tuple[str, ...]
    positions: tuple[float, ...]
    time_s: float


@dataclass(frozen=True)
class Acted:
    """An intention was carried out (or could not start); ``result.told`` is what is said."""

    result: ActResult


@dataclass(frozen=True)
class Waiting:
    """The robot starts something that may take a while (``what``: a phrasebook sentence)."""

    what: str


Event = FrameSeen | MapMade | ReplyGiven | JointsMoved | Acted | Waiting
Subscriber = Callable[[Event], None]
