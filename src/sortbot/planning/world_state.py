"""What the planner knows of the world: each object's class, size and pose, and the arm's joints.

Shapes come from the object registry (:mod:`sortbot.workcell.objects`, pure geometry, no simulator):
the same shapes the simulated world builds, and what a perceived map's names and sizes mean.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from sortbot.planning.errors import PlanningError
from sortbot.scene import SemanticMap
from sortbot.workcell import WorkcellError
from sortbot.workcell.objects import Geometry, ObjectClass, object_class


@dataclass(frozen=True)
class ObjectPose:
    """One object as the planner sees it: id, class name, size (m), position and quaternion."""

    id: int
    name: str
    size: float
    xyz: tuple[float, float, float]
    quat: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)

    @property
    def cls(self) -> ObjectClass:
        return object_class(self.name)

    @property
    def geometry(self) -> Geometry:
        return self.cls.geometry(self.size)

    @property
    def is_container(self) -> bool:
        return self.cls.container is not None

    @property
    def yaw(self) -> float:
        x, y, z, w = self.quat
        return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))

    @property
    def half_height(self) -> float:
        """Half the vertical extent of its bounding box as it lies (a tilt counts)."""
        x, y, z, w = self.quat
        row = (2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y))
        return sum(abs(r) * e for r, e in zip(row, self.geometry.extents, strict=True)) / 2.0

    @property
    def top(self) -> float:
        """Height of the top of its bounding box as it lies."""
        return self.xyz[2] + self.half_height


@dataclass(frozen=True)
class WorldState:
    """The objects on the table and in the containers, and the arm's current joint positions."""

    objects: tuple[ObjectPose, ...]
    joints: tuple[float, ...]

    def __post_init__(self) -> None:
        ids = [o.id for o in self.objects]
        if len(set(ids)) != len(ids):
            raise PlanningError("invalid", "world state: object ids are not unique")
        for o in self.objects:
            try:
                o.geometry  # noqa: B018 - unknown names and sizes fail here
            except WorkcellError as err:
                raise PlanningError("invalid", f"world state: object {o.id}: {err}") from None

    def get(self, obj_id: int) -> ObjectPose:
        for o in self.objects:
            if o.id == obj_id:
                return o
        raise PlanningError("invalid", f"object {obj_id} is not in the world state", obj_id)

    @classmethod
    def from_map(cls, scene: SemanticMap, joints: tuple[float, ...]) -> WorldState:
        """A world state from a semantic map (its optional ``yaw`` attribute is honoured)."""
        objects = []
        for o in scene:
            yaw = float(o.extra.get("yaw", "0") or 0.0)
            quat = (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))
            objects.append(ObjectPose(o.id, o.name, o.size, o.xyz, quat))
        return cls(tuple(objects), tuple(joints))


class _PosedWorld(Protocol):
    @property
    def scene(self) -> SemanticMap: ...

    def pose(self, obj_id: int) -> tuple[tuple[float, float, float], tuple[float, ...]]: ...


def state_of_world(world: _PosedWorld, joints: tuple[float, ...]) -> WorldState:
    """The world state of a simulated world now (its true poses)."""
    objects = []
    for o in world.scene:
        xyz, quat = world.pose(o.id)
        q = (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3]))
        objects.append(ObjectPose(o.id, o.name, o.size, xyz, q))
    return WorldState(tuple(objects), tuple(joints))
