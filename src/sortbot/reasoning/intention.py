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


def reuse_solution(
    steps: tuple[tuple[str, str, float], ...],
    objects: tuple[tuple[int, tuple[float, float, float]], ...],
    destination: tuple[int, tuple[float, float, float]],
    home: tuple[float, float, float],
) -> Intention:
    """Case reuse (Section IV-F): the solution template filled with the map's coordinates.

    ``steps`` are ``(op, at, dz)`` with ``at`` in object/destination/home; the template is
    repeated for each object, so two apples give two pick-and-place sequences.

    >>> tpl = (("move", "object", 0.1), ("close", "object", 0.0), ("home", "home", 0.0))
    >>> it = reuse_solution(tpl, ((4, (0.3, 0.1, 0.6)),), (7, (0.4, -0.4, 0.65)), (0, 0, 0.789))
    >>> [(a.op, a.xyz) for a in it.solution]
    [('move', (0.3, 0.1, 0.7)), ('close', (0.3, 0.1, 0.6)), ('home', (0, 0, 0.789))]
    """
    actions: list[Action] = []
    dest_id, dest_xyz = destination
    for _, obj_xyz in objects:
        for op, at, dz in steps:
            base = {"object": obj_xyz, "destination": dest_xyz, "home": home}[at]
            xyz = (base[0], base[1], round(base[2] + dz, 6))
            actions.append(Action(op=op, xyz=xyz))  # type: ignore[arg-type]
    return Intention(
        act="sort", objects=tuple(i for i, _ in objects), to=dest_id, solution=tuple(actions)
    )
