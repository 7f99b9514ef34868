"""Errors of the planning package: every failure says which kind it is and why."""

from __future__ import annotations

from typing import Literal

from sortbot.errors import SortbotError

PlanningFailureKind = Literal["unreachable", "no_ik", "collision", "invalid"]

PLANNING_FAILURE_KINDS: tuple[PlanningFailureKind, ...] = (
    "unreachable",  # the point is farther from the shoulder than the arm can stretch
    "no_ik",  # within reach, but no joint solution within the limits (orientation, elbow)
    "collision",  # a trajectory would touch the table, a container or another object
    "invalid",  # the intention or the world state does not make sense (unknown id, bad ops)
)


class PlanningError(SortbotError, ValueError):
    """A plan could not be made; ``kind`` says why, ``object_id`` which object it was for."""

    def __init__(
        self, kind: PlanningFailureKind, message: str, object_id: int | None = None
    ) -> None:
        super().__init__(message)
        self.kind: PlanningFailureKind = kind
        self.object_id = object_id
