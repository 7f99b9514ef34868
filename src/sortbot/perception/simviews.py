"""Views of single simulated objects for offline modelling (Fig. 9's object modelling).

Each object class is put alone on the simulated table (``sortbot.sim``, the ``sim`` extra) and
seen by the simulated Kinect from several azimuths (the object turned) and tilts; the
simulator's segmentation gives its pixels and its pose registers every view into the object's
own frame (origin at the bounding-box centre, the map's x y z).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points
from sortbot.perception.models import Table
from sortbot.scene import SceneObject, SemanticMap
from sortbot.sensor import Mount
from sortbot.workcell import TABLE

if TYPE_CHECKING:
    from sortbot.sim.rest import Rest


@dataclass(frozen=True)
class ModelSpec:
    label: str
    shape: str
    size: float
    colors: tuple[str, ...]
    size_range: tuple[float, float]
    rgb: tuple[tuple[int, int, int], ...]
    usual: bool = True  # one of the class's own bands (the rest: sizes beyond them)


def model_specs() -> list[ModelSpec]:
    """One model per simulated class and size band (the band's middle size): its own bands
    and bands over the rest of the sizes it is supported at (:mod:`.bands`; a container's
    narrower: its walls keep their height whatever its size)."""
    from sortbot.perception.bands import class_bands
    from sortbot.workcell.objects import OBJECT_CLASSES

    out = []
    for cls in OBJECT_CLASSES.values():
        rgb = tuple(
            (round(255 * c[0]), round(255 * c[1]), round(255 * c[2])) for c in cls.colors.values()
        )
        for (lo, hi), own in class_bands(cls.sizes, cls.supported, cls.container is not None):
            lo, hi = round(lo, 4), round(hi, 4)
            mid = round((lo + hi) / 2, 4)
            spec = ModelSpec(cls.name, cls.shape, mid, tuple(cls.colors), (lo, hi), rgb, own)
            out.append(spec)
    return out


def _quat_matrix(q: tuple[float, ...]) -> npt.NDArray[np.float64]:
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def model_rests(spec: ModelSpec) -> list[Rest]:
    """The resting poses a model covers beside upright: the class's (``sim.rest``) other than
    the one it stands in without roll and pitch; none for round things (a sphere's pose
    hypotheses do not turn it). A carrot's other rest is on its cut end: without it a carrot
    standing so was posed lying, a pose the camera sees through, and missed."""
    from sortbot.sim.rest import resting_poses

    if spec.shape == "sphere":
        return []
    return list(resting_poses(spec.label)[1:])


def rests_viewed(spec: ModelSpec) -> bool:
    """Whether the model is built from views of its other rests too, or they are posed from
    its upright views' cloud alone: not for the classes that already lie (the catalogue's
    elongated ones, a carrot): views of a carrot on its end made the lying fits worse (angled
    2001's carrot was lost), while the lying views' cloud covers the whole carrot already."""
    from sortbot.workcell.objects import object_class

    return not object_class(spec.label).elongated


def sim_views(
    spec: ModelSpec,
    azimuths: int = 8,
    tilts: tuple[float, ...] = (50.0, 62.0),
    seed: int = 0,
    rest: Rest | None = None,
) -> Iterator[tuple[Points, npt.NDArray[np.uint8], npt.NDArray[np.float64], Table]]:
    """(points in camera frame, colours, camera-to-object 4x4, the table in the object frame)
    for each view of the object standing upright, or lying in ``rest``. The table is the one
    the simulator put it on (its normal and the origin's height above it): measured against
    the views' lowest point instead, a silhouette noise outlier, a model's height read ~3 mm
    high."""
    from sortbot.sim.camera import DEFAULT_MOUNT, KinectCamera
    from sortbot.sim.world import World
    from sortbot.workcell.objects import object_class

    half = np.array(object_class(spec.label).geometry(spec.size).extents) / 2 + 0.004

    color = spec.colors[0]
    for k in range(azimuths):
        yaw = 2 * math.pi * k / azimuths
        turn = {"yaw": f"{yaw:.4f}"}
        if rest is not None:
            turn |= {"roll": f"{rest.roll:.4f}", "pitch": f"{rest.pitch:.4f}"}
        z = 0.7 if rest is None else 0.0  # dropped upright, put down lying (no tumbling)
        obj = SceneObject(1, spec.label, color, spec.shape, 0.45, 0.0, z, spec.size, extra=turn)
        with World(SemanticMap(objects=(obj,))) as world:
            world.settle()
            pos, quat = world.pose(1)
            world_from_obj = np.eye(4)
            world_from_obj[:3, :3] = _quat_matrix(quat)
            world_from_obj[:3, 3] = pos
            obj_from_world = np.linalg.inv(world_from_obj)
            table = (obj_from_world[:3, :3] @ np.array([0.0, 0.0, 1.0]), float(pos[2]) - TABLE.top)
            for ti, tilt in enumerate(tilts):
                mount = Mount(math.radians(tilt), DEFAULT_MOUNT.d, DEFAULT_MOUNT.l, DEFAULT_MOUNT.h)
                render = KinectCamera(mount=mount).render(world, seed=seed + 31 * k + ti)
                xyz = render.frame.points()
                sel = (render.mask == 1) & np.isfinite(xyz).all(axis=2)
                if sel.sum() < 50:
                    continue
                cam_to_obj = obj_from_world @ mount.robot_from_camera()
                pts = xyz[sel].astype(np.float64)
                # the mask is exact but noisy depth at the silhouette lands on the table
                local = pts @ cam_to_obj[:3, :3].T + cam_to_obj[:3, 3]
                inside = (np.abs(local) <= half).all(axis=1)
                yield pts[inside], render.frame.rgb[sel][inside], cam_to_obj, table
