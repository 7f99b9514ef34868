"""Errors and failure kinds of the control package."""

from __future__ import annotations

from typing import Literal

from sortbot.errors import SortbotError

ControlFailureKind = Literal[
    "not_ready",  # not set up, or not enabled
    "invalid",  # a segment that does not fit this arm (names, limits, jumps)
    "fault",  # a joint drive reported a fault
    "estop",  # the emergency stop is engaged
    "tracking",  # a joint did not follow its command (following error too large)
    "timeout",  # no feedback in time
    "communication",  # the bus or the simulator connection failed
    "collision",  # the arm touched something it must not touch
    "slipped_grasp",  # nothing between the fingers on close, or the object did not follow
]

CONTROL_FAILURE_KINDS: tuple[ControlFailureKind, ...] = (
    "not_ready",
    "invalid",
    "fault",
    "estop",
    "tracking",
    "timeout",
    "communication",
    "collision",
    "slipped_grasp",
)


class ControlError(SortbotError, RuntimeError):
    """A manipulator could not do what it was asked; ``kind`` says which way it failed."""

    def __init__(self, kind: ControlFailureKind, message: str) -> None:
        super().__init__(message)
        self.kind: ControlFailureKind = kind
