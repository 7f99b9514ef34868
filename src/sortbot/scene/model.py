"""The semantic map of eq. 13: ``object_i = {obj ID, name, color, shape, x, y, z, size}``."""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field

from sortbot.scene.errors import SceneError


@dataclass(frozen=True)
class SceneObject:
    """One object of the semantic map (eq. 13), coordinates and size in metres."""

    id: int
    name: str
    color: str
    shape: str
    x: float
    y: float
    z: float
    size: float
    #: Optional attributes the file carried that the reader does not interpret (kept on write).
    extra: Mapping[str, str] = field(default_factory=dict, compare=False, hash=False)

    def __post_init__(self) -> None:
        if self.id <= 0:
            raise SceneError(f"object id must be a positive integer, got {self.id}")
        for attr in ("name", "color", "shape"):
            if not getattr(self, attr).strip():
                raise SceneError(f"object {self.id}: attribute '{attr}' is empty")
        for attr in ("x", "y", "z", "size"):
            if not math.isfinite(getattr(self, attr)):
                raise SceneError(f"object {self.id}: attribute '{attr}' is not a finite number")
        if self.size < 0:
            raise SceneError(f"object {self.id}: size must not be negative")

    @property
    def xyz(self) -> tuple[float, float, float]:
        return (self.x, self.y, self.z)


@dataclass(frozen=True)
class SemanticMap:
    """All objects the robot believes are on the table, in one coordinate frame."""

    objects: tuple[SceneObject, ...] = ()
    frame: str = "robot"

    def __post_init__(self) -> None:
        seen: set[int] = set()
        for obj in self.objects:
            if obj.id in seen:
                raise SceneError(f"object id {obj.id} appears twice")
            seen.add(obj.id)

    def __iter__(self) -> Iterator[SceneObject]:
        return iter(self.objects)

    def __len__(self) -> int:
        return len(self.objects)

    def by_id(self, obj_id: int) -> SceneObject:
        for obj in self.objects:
            if obj.id == obj_id:
                return obj
        raise KeyError(obj_id)
