"""Scenes of the kinds real tables hold, for the perception benchmark (issue 15): deterministic
per seed, each built on :func:`~sortbot.sim.random_scene.random_scene`'s two containers.

- ``random``: the benchmark's usual random scene (3-8 objects of the common classes).
- ``crowded``: 14-16 loose objects.
- ``containers``: 1-4 objects of any loose class lying in each of two containers of any
  class (basket, box, tray, bin), colour and size, half of them against a wall (its walls
  hide part of them; a silver can in a gray bin, a banana in a brown box).
- ``edge``: 2-4 objects the image border cuts (30-70 % of their width in view), beside others.
- ``angled``: the elongated classes at any yaw, touching often.
- ``sizes``: every class at the smallest or largest size it comes in.
- ``beyond``: every class at a size beyond those it comes in, below its smallest or above its
  largest, as far as it is supported (``ObjectClass.supported``: a 6.5 cm cup, a 7 cm can).
- ``containers_beyond``: two containers of any class, colour and size beyond those it comes in,
  at or towards the ends of the sizes it is supported at (a 0.22 m bin, a 0.448 m tray), each
  holding 0-2 objects, beside 2-4 loose ones.
- ``lookalike``: pairs of classes that share a mesh (tomato/apple, peach/apple, lemon/mango ...)
  side by side, in a colour both have when there is one.
- ``lying``: objects in any of their stable resting poses (``sortbot.sim.rest``: a pear or a
  can on its side, a carrot on its flat end ...) at any yaw, written as ``roll``/``pitch``/
  ``yaw`` attributes (needs the ``sim`` extra: the rests are found by letting bodies settle).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Literal, get_args

import numpy as np

from sortbot.scene import SceneObject, SemanticMap
from sortbot.sensor import Mount
from sortbot.sim.camera import CameraConfig, project
from sortbot.sim.errors import SimError
from sortbot.sim.footprint import Footprint, gap
from sortbot.sim.random_scene import MIN_GAP, random_scene
from sortbot.sim.rest import Rest, resting_poses
from sortbot.workcell import TABLE
from sortbot.workcell.layout import KINECT_MOUNT
from sortbot.workcell.objects import OBJECT_CLASSES, ObjectClass

SceneKind = Literal[
    "random",
    "crowded",
    "containers",
    "edge",
    "angled",
    "sizes",
    "lookalike",
    "lying",
    "beyond",
    "containers_beyond",
]
SCENE_KINDS: tuple[SceneKind, ...] = get_args(SceneKind)

#: Loose classes (containers excluded) and the pairs that look alike (one mesh, near colours).
LOOSE = tuple(sorted(n for n, c in OBJECT_CLASSES.items() if c.container is None))
LOOKALIKE = (
    ("apple", "tomato"),
    ("apple", "peach"),
    ("apple", "plum"),
    ("orange", "tomato"),
    ("lemon", "mango"),
    ("lemon", "potato"),
    ("lemon", "egg"),
    ("potato", "egg"),
    ("can", "cup"),
)
#: Where loose objects go in these scenes (robot frame): the table in front of the robot.
AREA_X = (0.26, 0.72)
AREA_Y = (-0.22, 0.22)
_TABLE_X, _TABLE_Y = (0.14, 1.06), 0.71  # inside the table top, with a margin


def scene_of_kind(kind: SceneKind, seed: int, mount: Mount | None = None) -> SemanticMap:
    """A scene of ``kind`` (see the module docstring); ``mount``: the camera, for ``edge``."""
    if kind not in SCENE_KINDS:
        raise SimError(f"unknown scene kind {kind!r} (kinds: {', '.join(SCENE_KINDS)})")
    rng = np.random.default_rng([seed, SCENE_KINDS.index(kind)])
    if kind == "random":
        return random_scene(seed)
    if kind == "crowded":
        return random_scene(seed, n_objects=int(rng.integers(14, 17)), p_touch=0.5)
    base = random_scene(seed, n_objects=0)
    containers = list(base.objects)
    walls = [_footprint_of(o) for o in containers]
    placed: list[Footprint] = []
    loose: list[SceneObject] = []

    def put(
        cls: ObjectClass,
        color: str,
        size: float,
        spot: tuple[float, float] | None = None,
        inside: bool = False,
        rest: Rest | None = None,
        turn: float | None = None,
    ) -> bool:
        """Place one object (at ``spot``, else anywhere in the area) clear of the others and,
        unless it goes ``inside`` one, of the containers; in ``rest`` (at any yaw) if given;
        an elongated one at yaw ``turn`` if given, else at any."""
        yaw = float(rng.uniform(0.0, math.pi)) if cls.elongated else 0.0
        if turn is not None and cls.elongated:
            yaw = turn
        fp = _footprint(cls, size, yaw)
        if rest is not None:
            yaw = round(float(rng.uniform(-math.pi, math.pi)), 4)
            fp = Footprint(0.0, 0.0, rest.footprint(size), yaw)
        for _ in range(80):
            x, y = spot or (float(rng.uniform(*AREA_X)), float(rng.uniform(*AREA_Y)))
            cand = fp.moved(round(x, 4), round(y, 4))
            others = placed if inside else placed + walls
            if all(gap(cand, p) >= MIN_GAP for p in others):
                placed.append(cand)
                loose.append(_loose(cls, color, size, cand, yaw, rest, inside))
                return True
            if spot is not None:
                return False
        return False

    if kind in ("containers", "containers_beyond"):
        beyond = kind == "containers_beyond"
        containers = [_any_container(rng, c, beyond) for c in containers]
        walls = [_footprint_of(o) for o in containers]
        for c in containers:
            for _ in range(int(rng.integers(0, 3) if beyond else rng.integers(1, 5))):
                _put_inside(rng, c, put)
        for _ in range(int(rng.integers(2, 5))):
            put(*_draw(rng, LOOSE_COMMON))
    elif kind == "edge":
        view = mount or KINECT_MOUNT
        for _ in range(int(rng.integers(2, 5))):
            cls, color, size = _draw(rng, LOOSE_COMMON)
            spot = _at_image_edge(rng, cls, size, view)
            if spot is not None:
                put(cls, color, size, spot)
        for _ in range(int(rng.integers(2, 5))):
            put(*_draw(rng, LOOSE_COMMON))
    elif kind == "angled":
        elongated = tuple(n for n in LOOSE if OBJECT_CLASSES[n].elongated)
        for _ in range(int(rng.integers(4, 9))):
            put(*_draw(rng, elongated))
    elif kind == "sizes":
        for name in rng.choice(LOOSE, size=int(rng.integers(5, 8)), replace=False):
            cls = OBJECT_CLASSES[str(name)]
            lo = min(r[0] for r in cls.sizes.values())
            hi = max(r[1] for r in cls.sizes.values())
            put(cls, str(rng.choice(sorted(cls.colors))), lo if rng.random() < 0.5 else hi)
    elif kind == "beyond":
        for name in rng.choice(LOOSE, size=int(rng.integers(5, 8)), replace=False):
            cls = OBJECT_CLASSES[str(name)]
            below, above = cls.supported
            lo = min(r[0] for r in cls.sizes.values())
            hi = max(r[1] for r in cls.sizes.values())
            band = (below, lo) if rng.random() < 0.5 else (hi, above)
            size = round(float(rng.uniform(*band)), 3)
            put(cls, str(rng.choice(sorted(cls.colors))), size)
    elif kind == "lookalike":
        for k in rng.choice(len(LOOKALIKE), size=int(rng.integers(2, 4)), replace=False):
            a, b = (OBJECT_CLASSES[n] for n in LOOKALIKE[int(k)])
            shared = sorted(set(a.colors) & set(b.colors))
            for cls in (a, b):
                color = str(rng.choice(shared or sorted(cls.colors)))
                band = cls.sizes[str(rng.choice(sorted(cls.sizes)))]
                put(cls, color, round(float(rng.uniform(*band)), 3))
    elif kind == "lying":
        lying = [n for n in LOOSE if len(resting_poses(n)) > 1]
        for _ in range(int(rng.integers(4, 8))):
            cls, color, size = _draw(rng, lying)
            rests = resting_poses(cls.name)
            # mostly not the way scenes put it down without roll and pitch
            k = int(rng.integers(1, len(rests))) if rng.random() < 0.75 else 0
            put(cls, color, size, rest=rests[k])
    objects = [
        SceneObject(
            id=i + 1,
            name=o.name,
            color=o.color,
            shape=o.shape,
            x=o.x,
            y=o.y,
            z=o.z,
            size=o.size,
            extra=o.extra,
        )
        for i, o in enumerate(loose + containers)
    ]
    return SemanticMap(objects=tuple(objects))


#: How far from the robot's middle (|y|, m) a container's outer wall may reach: the camera sees
#: the whole of one there (the top of a 12 cm wall 0.67 m from the robot leaves the image at
#: |y| ~ 0.53).
_OUTER_Y = 0.52


def _any_container(rng: np.random.Generator, base: SceneObject, beyond: bool) -> SceneObject:
    """A container of any class, colour and size in ``base``'s place (random scenes hold
    baskets and boxes only; tables hold trays and bins too); ``beyond``: at a size beyond its
    bands, at the end of the sizes it is supported at half of the time, moved towards the
    middle as far as its outer wall must be to stay in view."""
    cls = OBJECT_CLASSES[str(rng.choice(CONTAINERS))]
    if beyond:
        below, above = cls.supported
        lo = min(r[0] for r in cls.sizes.values())
        hi = max(r[1] for r in cls.sizes.values())
        small = rng.random() < 0.5
        band = (below, lo) if small else (hi, above)
        end = band[0] if small else band[1]
        size = end if rng.random() < 0.5 else round(float(rng.uniform(*band)), 3)
    else:
        band = cls.sizes[str(rng.choice(sorted(cls.sizes)))]
        size = round(float(rng.uniform(*band)), 3)
    _, ey, ez = cls.geometry(size).extents
    y = math.copysign(min(abs(base.y), _OUTER_Y - ey / 2), base.y)
    color = str(rng.choice(sorted(cls.colors)))
    return SceneObject(
        id=1,
        name=cls.name,
        color=color,
        shape=cls.shape,
        x=base.x,
        y=round(y, 4),
        z=TABLE.top + ez / 2,
        size=size,
    )


def _put_inside(
    rng: np.random.Generator,
    box: SceneObject,
    put: Callable[..., bool],
) -> bool:
    """One object of any loose class that fits into the container ``box``, at any yaw when
    elongated, against one of its walls half of the time (as people put things into one)."""
    spec = OBJECT_CLASSES[box.name].container
    assert spec is not None
    ex, ey, _ = OBJECT_CLASSES[box.name].geometry(box.size).extents
    inner = (ex / 2 - spec.wall - 0.002, ey / 2 - spec.wall - 0.002)
    for _ in range(20):
        cls, color, size = _draw(rng, LOOSE)
        yaw = float(rng.uniform(0.0, math.pi)) if cls.elongated else 0.0
        hx, hy = _half_extents(_footprint(cls, size, yaw))
        room = (inner[0] - hx, inner[1] - hy)
        if min(room) <= 0.0:
            continue  # too large for this container: another class
        x = float(rng.uniform(-room[0], room[0]))
        y = float(rng.uniform(-room[1], room[1]))
        if rng.random() < 0.5:  # against a wall
            if rng.random() < 0.5:
                x = room[0] * float(rng.choice((-1.0, 1.0)))
            else:
                y = room[1] * float(rng.choice((-1.0, 1.0)))
        return put(cls, color, size, (box.x + x, box.y + y), inside=True, turn=yaw)
    return False


def _half_extents(fp: Footprint) -> tuple[float, float]:
    """Half the sides of the axis-aligned box that holds a footprint."""
    if fp.round:
        return fp.half
    c, s = abs(math.cos(fp.yaw)), abs(math.sin(fp.yaw))
    return c * fp.half[0] + s * fp.half[1], s * fp.half[0] + c * fp.half[1]


#: A container's floor (its wall's thickness): what lies in one is put down on it.
_FLOOR = max(c.container.wall for c in OBJECT_CLASSES.values() if c.container is not None)
#: The container classes (a random scene's two are baskets or boxes).
CONTAINERS = tuple(sorted(n for n, c in OBJECT_CLASSES.items() if c.container is not None))
#: The classes ordinary scenes hold (random scenes' own).
LOOSE_COMMON = ("apple", "orange", "lemon", "banana", "pear", "can", "cube")


def _draw(rng: np.random.Generator, names: Sequence[str]) -> tuple[ObjectClass, str, float]:
    cls = OBJECT_CLASSES[str(rng.choice(list(names)))]
    band = cls.sizes[str(rng.choice(sorted(cls.sizes)))]
    return cls, str(rng.choice(sorted(cls.colors))), round(float(rng.uniform(*band)), 3)


def _footprint(cls: ObjectClass, size: float, yaw: float) -> Footprint:
    ex, ey, _ = cls.geometry(size).extents
    if cls.mesh is not None and not cls.elongated:
        return Footprint(0.0, 0.0, (max(ex, ey) / 2,) * 2, 0.0, True)
    return Footprint(0.0, 0.0, (ex / 2, ey / 2), yaw)


def _footprint_of(o: SceneObject) -> Footprint:
    ex, ey, _ = OBJECT_CLASSES[o.name].geometry(o.size).extents
    return Footprint(o.x, o.y, (ex / 2 + 0.005, ey / 2 + 0.005))


def _loose(
    cls: ObjectClass,
    color: str,
    size: float,
    fp: Footprint,
    yaw: float,
    rest: Rest | None = None,
    inside: bool = False,
) -> SceneObject:
    floor = TABLE.top + (_FLOOR if inside else 0.0)  # a container's floor is above the table
    z = floor + cls.geometry(size).extents[2] / 2 + 0.0005
    extra = {"yaw": f"{yaw:.4f}"} if cls.elongated else {}
    if rest is not None:
        z = TABLE.top + rest.height * size + 0.0005
        extra = {"roll": f"{rest.roll:.4f}", "pitch": f"{rest.pitch:.4f}", "yaw": f"{yaw:.4f}"}
    return SceneObject(
        id=1,
        name=cls.name,
        color=color,
        shape=cls.shape,
        x=fp.x,
        y=fp.y,
        z=round(z, 4),
        size=size,
        extra=extra,
    )


def _at_image_edge(
    rng: np.random.Generator, cls: ObjectClass, size: float, mount: Mount
) -> tuple[float, float] | None:
    """A spot on the table where the image border cuts the object, 30-70 % of it in view."""
    config = CameraConfig()
    h = cls.geometry(size).extents[2]
    for _ in range(400):
        x = float(rng.uniform(*_TABLE_X))
        y = float(rng.uniform(-_TABLE_Y, _TABLE_Y))
        u, v, z = (float(c) for c in project([(x, y, TABLE.top + h / 2)], mount, config)[0])
        if z <= 0.3:
            continue
        r = config.intrinsics[0] * size / 2 / z  # its half width in pixels
        for border, at in ((u, 0.0), (u, 639.0), (v, 0.0), (v, 479.0)):
            inside = (border - at) if at == 0.0 else (at - border)
            if -0.4 * r <= inside <= 0.4 * r:  # 30-70 % of its width in the image
                other = v if border is u else u
                limit = 479.0 if border is u else 639.0
                if 0.0 <= other <= limit:
                    return x, y
    return None
