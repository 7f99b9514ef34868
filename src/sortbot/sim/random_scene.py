"""Random ground-truth scenes: fruit and distractors on the table, a container on each side.

Deterministic per seed. Objects may touch (and so partly occlude each other from the camera)
but never interpenetrate; elongated objects get a random ``yaw`` attribute (radians), which
the world honours.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from sortbot.scene import SceneObject, SemanticMap
from sortbot.sim.errors import SimError
from sortbot.sim.footprint import Footprint, gap
from sortbot.workcell import TABLE
from sortbot.workcell.objects import OBJECT_CLASSES, ObjectClass, object_class

#: Classes placed on the table and how often (apples dominate, as in the paper's platform).
DEFAULT_WEIGHTS = {
    "apple": 4.0,
    "orange": 1.0,
    "lemon": 1.0,
    "banana": 1.0,
    "pear": 1.0,
    "can": 0.5,
    "cube": 0.5,
}
#: Where loose objects go (robot frame, m): in front of the robot, between the containers.
AREA_X = (0.28, 0.68)
AREA_Y = (-0.20, 0.20)
MIN_GAP = 0.001  # touching means this close


def _footprint(cls: ObjectClass, size: float, yaw: float) -> Footprint:
    ex, ey, _ = cls.geometry(size).extents
    round_ = cls.mesh is not None and not cls.elongated
    if round_:
        return Footprint(0.0, 0.0, (max(ex, ey) / 2,) * 2, 0.0, True)
    return Footprint(0.0, 0.0, (ex / 2, ey / 2), yaw)


def _free(fp: Footprint, placed: Sequence[Footprint]) -> bool:
    return all(gap(fp, other) >= MIN_GAP for other in placed)


def _touching(
    fp: Footprint, other: Footprint, angle: float, placed: Sequence[Footprint]
) -> Footprint | None:
    # Slide ``fp`` in from ``angle`` until it is just clear of ``other``.
    ux, uy = math.cos(angle), math.sin(angle)
    lo, hi = 0.0, fp.reach + other.reach + 2 * MIN_GAP
    for _ in range(30):
        mid = (lo + hi) / 2
        probe = fp.moved(other.x + mid * ux, other.y + mid * uy)
        lo, hi = (mid, hi) if gap(probe, other) < MIN_GAP + 2e-4 else (lo, mid)
    cand = fp.moved(round(other.x + hi * ux, 4), round(other.y + hi * uy, 4))
    inside = AREA_X[0] <= cand.x <= AREA_X[1] and AREA_Y[0] <= cand.y <= AREA_Y[1]
    return cand if inside and _free(cand, placed) else None


def random_scene(
    seed: int,
    *,
    n_objects: int | None = None,
    weights: dict[str, float] | None = None,
    p_touch: float = 0.35,
) -> SemanticMap:
    """A random scene: ``n_objects`` loose objects (3-8 when None) and two containers.

    >>> random_scene(3) == random_scene(3)
    True
    """
    rng = np.random.default_rng(seed)
    table = weights or DEFAULT_WEIGHTS
    names = sorted(table)
    for name in names:
        object_class(name)  # unknown names fail here
    probs = np.array([table[n] for n in names], dtype=np.float64)
    if np.any(probs < 0) or probs.sum() <= 0:
        raise SimError("random_scene: weights must be non-negative and not all zero")
    probs /= probs.sum()
    count = int(rng.integers(3, 9)) if n_objects is None else n_objects
    if not 0 <= count <= 30:
        raise SimError(f"random_scene: n_objects must be 0-30, got {count}")

    # Containers first (so loose objects keep clear of them), numbered after the rest.
    containers: list[tuple[ObjectClass, str, float, float, float, dict[str, str]]] = []
    placed: list[Footprint] = []
    for side in (1.0, -1.0):  # left (+y) then right (-y)
        ccls = OBJECT_CLASSES[str(rng.choice(["basket", "box"]))]
        ccolor = str(rng.choice(sorted(ccls.colors)))
        csize = round(float(rng.uniform(*ccls.sizes[str(rng.choice(["small", "big"]))])), 3)
        x = round(float(rng.uniform(0.39, 0.45)), 4)
        y = side * round(float(rng.uniform(0.37, 0.40)), 4)
        containers.append((ccls, ccolor, csize, x, y, {}))
        ex, ey, _ = ccls.geometry(csize).extents
        placed.append(Footprint(x, y, (ex / 2 + 0.005, ey / 2 + 0.005)))
    n_containers = len(placed)

    objects: list[SceneObject] = []
    for _ in range(count):
        cls = OBJECT_CLASSES[names[int(rng.choice(len(names), p=probs))]]
        color = str(rng.choice(sorted(cls.colors)))
        lo, hi = cls.sizes[str(rng.choice(["small", "big"]))]
        size = round(float(rng.uniform(lo, hi)), 3)
        yaw = round(float(rng.uniform(0.0, math.pi)), 4) if cls.elongated else 0.0
        fp = _footprint(cls, size, yaw)
        spot = None
        for _attempt in range(60):
            if len(placed) > n_containers and rng.random() < p_touch:
                other = placed[int(rng.integers(n_containers, len(placed)))]
                spot = _touching(fp, other, float(rng.uniform(0, 2 * math.pi)), placed)
            else:
                cand = fp.moved(
                    round(float(rng.uniform(*AREA_X)), 4), round(float(rng.uniform(*AREA_Y)), 4)
                )
                spot = cand if _free(cand, placed) else None
            if spot is not None:
                break
        if spot is None:
            continue  # the table is full: fewer objects
        placed.append(spot)
        extra = {"yaw": f"{yaw:.4f}"} if cls.elongated else {}
        objects.append(_object(len(objects) + 1, cls, color, size, spot.x, spot.y, extra))

    objects += [_object(len(objects) + 1 + i, *c) for i, c in enumerate(containers)]
    return SemanticMap(objects=tuple(objects))


def _object(
    obj_id: int,
    cls: ObjectClass,
    color: str,
    size: float,
    x: float,
    y: float,
    extra: dict[str, str],
) -> SceneObject:
    z = TABLE.top + cls.geometry(size).extents[2] / 2 + 0.0005
    return SceneObject(
        id=obj_id,
        name=cls.name,
        color=color,
        shape=cls.shape,
        x=round(x, 4),
        y=round(y, 4),
        z=round(z, 4),
        size=size,
        extra=extra,
    )
