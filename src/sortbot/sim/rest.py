"""The stable resting poses of an object class: how it can lie on the table.

Found the way a table finds them: the body is let down with each of its six axes pointing down
and left to settle; where it comes to rest, less its turn about the vertical (any yaw is the
same rest), is a resting pose. Rests that put the body's points at the same heights (a pear
on either side, a can on either end) are one. The first is the upright one when the body stands
upright (as scenes place it without ``roll``/``pitch``). Needs the ``sim`` extra (PyBullet).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.scene import SceneObject, SemanticMap
from sortbot.workcell.objects import Geometry, object_class

#: Roll and pitch (rad) that point each body axis down: -z (upright), +z, +-x, +-y.
_DROPS = (
    (0.0, 0.0),
    (math.pi, 0.0),
    (0.0, math.pi / 2),
    (0.0, -math.pi / 2),
    (math.pi / 2, 0.0),
    (-math.pi / 2, 0.0),
)
#: Each drop is a little off the axis, so that a balance no table keeps (a lemon on its tip)
#: falls.
_NUDGE = 0.02
#: Two rests whose sorted point heights differ by less than this (a fraction of the size)
#: are one rest.
_SAME = 0.08


@dataclass(frozen=True)
class Rest:
    """A resting pose of class ``name``: the body turned by ``roll`` about x then ``pitch``
    about y (its yaw 0), its origin ``height`` above the support (a fraction of its size)."""

    name: str
    roll: float
    pitch: float
    height: float

    @property
    def rotation(self) -> npt.NDArray[np.float64]:
        """Body to world, its yaw 0."""
        return euler_matrix(self.roll, self.pitch, 0.0)

    @property
    def upright(self) -> bool:
        return bool(self.rotation[2, 2] > 0.999)

    def footprint(self, size: float) -> tuple[float, float]:
        """Half sides (x, y, before any yaw) of the body's outline from above, at ``size``."""
        pts = body_points(object_class(self.name).geometry(size)) @ self.rotation.T
        span = np.ptp(pts[:, :2], axis=0) / 2
        return float(span[0]), float(span[1])


def euler_matrix(roll: float, pitch: float, yaw: float) -> npt.NDArray[np.float64]:
    """Rz(yaw) Ry(pitch) Rx(roll), PyBullet's ``getQuaternionFromEuler`` convention.

    >>> bool(np.allclose(euler_matrix(0.0, math.pi / 2, 0.0) @ [0, 0, 1], [1, 0, 0]))
    True
    """
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    out: npt.NDArray[np.float64] = rz @ ry @ rx
    return out


def body_points(geometry: Geometry) -> npt.NDArray[np.float64]:
    """The points that bound a body: its mesh's vertices or its boxes' corners."""
    if geometry.mesh is not None:
        return np.asarray(geometry.mesh.vertices, dtype=np.float64)
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)]) / 2
    return np.vstack([np.array(b.centre) + signs * np.array(b.extents) for b in geometry.boxes])


def surface_points(geometry: Geometry, n: int = 20000) -> npt.NDArray[np.float64]:
    """Points spread evenly over a body's surface (by area; deterministic)."""
    rng = np.random.default_rng(0)
    if geometry.mesh is None:
        tri = []
        for box in geometry.boxes:
            c, e = np.array(box.centre), np.array(box.extents) / 2
            for axis in range(3):
                for sign in (-1.0, 1.0):
                    u, v = [a for a in range(3) if a != axis]
                    quad = []
                    for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                        p = c.copy()
                        p[axis] += sign * e[axis]
                        p[u] += du * e[u]
                        p[v] += dv * e[v]
                        quad.append(p)
                    tri += [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
        corners = np.array(tri)
    else:
        corners = geometry.mesh.vertices[geometry.mesh.faces]
    a, b, c = corners[:, 0], corners[:, 1], corners[:, 2]
    area = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    pick = rng.choice(len(area), size=n, p=area / area.sum())
    r1, r2 = rng.random((2, n, 1))
    s1 = np.sqrt(r1)
    out: npt.NDArray[np.float64] = (1 - s1) * a[pick] + s1 * (1 - r2) * b[pick] + s1 * r2 * c[pick]
    return out


def _heights(
    points: npt.NDArray[np.float64], rotation: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]:
    z = points @ rotation[2]
    out: npt.NDArray[np.float64] = np.quantile(z - z.min(), np.linspace(0.0, 1.0, 41))
    return out


@functools.cache
def resting_poses(name: str) -> tuple[Rest, ...]:
    """The distinct stable resting poses of class ``name`` (containers: upright only)."""
    cls = object_class(name)
    if cls.container is not None:
        return (Rest(cls.name, 0.0, 0.0, 0.5 * cls.geometry(_size(name)).extents[2] / _size(name)),)
    from sortbot.sim.world import World

    size = _size(name)
    pts = body_points(cls.geometry(size))
    surface = surface_points(cls.geometry(size))
    objects = tuple(
        SceneObject(
            k + 1,
            cls.name,
            next(iter(cls.colors)),
            cls.shape,
            0.3 + 0.4 * (k // 3),  # apart from each other
            -0.4 + 0.4 * (k % 3),
            0.0,  # put down on the table
            size,
            extra={"roll": f"{roll + _NUDGE:.6f}", "pitch": f"{pitch + _NUDGE:.6f}", "yaw": "0"},
        )
        for k, (roll, pitch) in enumerate(_DROPS)
    )
    rests: list[Rest] = []
    seen: list[npt.NDArray[np.float64]] = []
    with World(SemanticMap(objects=objects)) as world:
        world.settle(10.0)
        for obj in objects:
            _, quat = world.pose(obj.id)
            roll, pitch, _ = world.pybullet.getEulerFromQuaternion(quat)
            rest = Rest(cls.name, round(roll, 4), round(pitch, 4), 0.0)
            profile = _heights(surface, rest.rotation) / size
            if any(np.abs(profile - other).max() < _SAME for other in seen):
                continue
            seen.append(profile)
            top = float(-(pts @ rest.rotation[2]).min())  # the origin above the lowest point
            rests.append(Rest(cls.name, rest.roll, rest.pitch, round(top / size, 4)))
    return tuple(rests)


def _size(name: str) -> float:
    """A class's middle size (rests do not depend on size: the bodies scale alike)."""
    lo = min(r[0] for r in object_class(name).sizes.values())
    hi = max(r[1] for r in object_class(name).sizes.values())
    return round((lo + hi) / 2, 4)
