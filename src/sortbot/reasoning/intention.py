"""The intention: a reused case solution filled with the map's coordinates (contracts §2)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

Op = Literal["move", "open", "close", "home"]


@dataclass(frozen=True)
class Action:
    """One step of a solution: a move of the end-effector, the gripper, or going home."""

    op: Op
    xyz: tuple[float, float, float]

    def to_json(self) -> dict[str, Any]:
        return {"op": self.op, "xyz": [round(v, 4) for v in self.xyz]}


@dataclass(frozen=True)
class Intention:
    """What the robot will do: sort ``objects`` (map ids) into container ``to``."""

    act: Literal["sort"]
    objects: tuple[int, ...]
    to: int
    solution: tuple[Action, ...]

    def to_json(self) -> dict[str, Any]:
        return {
            "act": self.act,
            "objects": list(self.objects),
            "to": self.to,
            "solution": [a.to_json() for a in self.solution],
        }
