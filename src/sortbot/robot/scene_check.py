"""What a scene file asks that this workcell cannot do, found when the world is built: objects
the camera cannot see whole, and objects (or containers) the arm cannot reach."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel, xarm6
from sortbot.planning.ik import within_reach
from sortbot.planning.kinematics import top_down
from sortbot.scene.model import SceneObject, SemanticMap
from sortbot.sim.camera import KinectCamera, project
from sortbot.workcell import WorkcellError, object_class

DROP_CLEARANCE = 0.10  # m above a container's rim where the gripper lets go


@dataclass(frozen=True)
class SceneCheck:
    """The ids of objects the camera does not see whole and of those the arm cannot reach."""

    unseen: tuple[int, ...] = ()
    unreachable: tuple[int, ...] = ()

    @property
    def ok(self) -> bool:
        return not self.unseen and not self.unreachable

    def problems(self) -> list[str]:
        """One line per kind of problem, naming the ids (for a command's warnings)."""
        out = []
        if self.unseen:
            out.append(f"{_objects(self.unseen)} not wholly in the camera's view")
        if self.unreachable:
            out.append(f"{_objects(self.unreachable)} out of the arm's reach")
        return out


def check_scene(
    scene: SemanticMap, camera: KinectCamera | None = None, model: ArmModel | None = None
) -> SceneCheck:
    """Which objects of ``scene`` the ``camera`` cannot see whole (a corner of the object's
    box projects outside the image or outside the depth range) and which the arm cannot reach
    (its grasp, or for a container the point above it where it lets go, is beyond the arm's
    stretch)."""
    cam = camera or KinectCamera()
    arm = model or xarm6()
    unseen = tuple(o.id for o in scene if not _in_view(o, cam))
    unreachable = tuple(o.id for o in scene if not within_reach(arm, _hand_pose(o)))
    return SceneCheck(unseen, unreachable)


def _box(o: SceneObject) -> tuple[float, float, float]:
    try:
        return object_class(o.name).geometry(o.size).extents
    except WorkcellError:  # a class the workcell does not build: its size every way
        return (o.size, o.size, o.size)


def _is_container(o: SceneObject) -> bool:
    try:
        return object_class(o.name).container is not None
    except WorkcellError:
        return False


def _in_view(o: SceneObject, camera: KinectCamera) -> bool:
    half = np.asarray(_box(o)) / 2
    corners = np.array(list(itertools.product(*((-h, h) for h in half)))) + o.xyz
    u, v, z = project(corners, camera.mount, camera.config).T
    cfg = camera.config
    return bool(
        np.all((u >= 0) & (u <= cfg.width - 1) & (v >= 0) & (v <= cfg.height - 1))
        and np.all((z > cfg.near) & (z < cfg.far))
    )


def _hand_pose(o: SceneObject) -> npt.NDArray[np.float64]:
    if _is_container(o):
        return top_down(o.x, o.y, o.z + _box(o)[2] / 2 + DROP_CLEARANCE, 0.0)
    return top_down(o.x, o.y, o.z, 0.0)  # the fingertips come down around its middle


def _objects(ids: tuple[int, ...]) -> str:
    words = ", ".join(map(str, ids))
    return f"object {words} is" if len(ids) == 1 else f"objects {words} are"
