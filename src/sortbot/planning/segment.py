"""The values a plan is made of: sampled joint segments and gripper events (cross to control)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from sortbot.reasoning.intention import Intention

GripperCommand = Literal["open", "close"]


@dataclass(frozen=True)
class JointSegment:
    """A joint-space motion sampled at a fixed period, to be streamed as position commands.

    ``positions[k]`` (rad, in ``joint_names`` order) is the commanded position at
    ``k * period`` seconds after the segment starts; the first sample is the start, the last
    the goal. ``velocities`` (rad/s) are the matching feed-forward velocities.

    >>> s = JointSegment(("j1",), 0.5, ((0.0,), (0.5,), (1.0,)), ((0.0,), (1.0,), (0.0,)), "demo")
    >>> s.duration
    1.0
    """

    joint_names: tuple[str, ...]
    period: float
    positions: tuple[tuple[float, ...], ...]
    velocities: tuple[tuple[float, ...], ...]
    label: str
    object_id: int | None = None
    cartesian: bool = False

    def __post_init__(self) -> None:
        n = len(self.joint_names)
        if self.period <= 0.0:
            raise ValueError(f"segment {self.label!r}: period must be > 0, got {self.period}")
        if len(self.positions) < 2:
            raise ValueError(f"segment {self.label!r}: needs at least 2 samples")
        if len(self.velocities) != len(self.positions):
            raise ValueError(f"segment {self.label!r}: positions and velocities differ in length")
        for q, v in zip(self.positions, self.velocities, strict=True):
            if len(q) != n or len(v) != n:
                raise ValueError(f"segment {self.label!r}: each sample must have {n} joints")

    @property
    def duration(self) -> float:
        """Seconds from the first sample to the last."""
        return (len(self.positions) - 1) * self.period

    @property
    def start(self) -> tuple[float, ...]:
        return self.positions[0]

    @property
    def goal(self) -> tuple[float, ...]:
        return self.positions[-1]


@dataclass(frozen=True)
class GripperEvent:
    """Open or close the gripper; ``object_id`` is the object a close is meant to grasp.

    ``width`` (m), when given, is the gap between the pads the fingers open or close to (an
    open sized to the object keeps the fingers off its neighbours); None means fully open or
    closed until contact.
    """

    command: GripperCommand
    label: str
    object_id: int | None = None
    width: float | None = None


Step = JointSegment | GripperEvent


@dataclass(frozen=True)
class Plan:
    """An intention made executable: segments and gripper events in the order they run."""

    intention: Intention
    steps: tuple[Step, ...]
    planning_time_s: float

    @property
    def segments(self) -> tuple[JointSegment, ...]:
        return tuple(s for s in self.steps if isinstance(s, JointSegment))

    @property
    def duration(self) -> float:
        """Seconds of arm motion (gripper events not counted)."""
        return sum(s.duration for s in self.segments)
