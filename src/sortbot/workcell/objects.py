"""The object registry: a class name (+ colour, size) to the geometry the world builds.

A new fruit is one entry in :data:`OBJECT_CLASSES`: a mesh builder (or boxes for a container),
its colours, and the sizes random scenes draw from. Every geometry is centred on its bounding
box, and ``size`` is its largest extent (contracts §1).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from sortbot.workcell import meshes
from sortbot.workcell.errors import WorkcellError

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class Box:
    """One box of a compound shape: full ``extents`` and ``centre`` in the body frame."""

    extents: tuple[float, float, float]
    centre: tuple[float, float, float]


@dataclass(frozen=True, eq=False)
class Geometry:
    """What the world turns into a body: a mesh (convex-hull collision) or a set of boxes."""

    extents: tuple[float, float, float]
    mass: float
    mesh: meshes.Mesh | None = None
    boxes: tuple[Box, ...] = ()


@dataclass(frozen=True)
class Container:
    """The open-box dimensions of a container (a basket, a box) of outer side ``size``."""

    height: float
    wall: float = 0.008
    aspect: float = 1.0  # depth (x) over width (y)


@dataclass(frozen=True, eq=False)
class ObjectClass:
    """One kind of object: its map words, colours, size ranges and geometry builder."""

    name: str
    shape: str
    colors: Mapping[str, RGBA]
    sizes: Mapping[str, tuple[float, float]]  # "small"/"big" -> (min, max) largest extent
    mesh: Callable[[float], meshes.Mesh] | None = None
    container: Container | None = None
    density: float = 800.0  # kg/m^3 (fruit is a little lighter than water)
    elongated: bool = False  # random scenes give it a random yaw
    is_fruit: bool = True

    def rgba(self, color: str) -> RGBA:
        try:
            return self.colors[color]
        except KeyError:
            known = ", ".join(sorted(self.colors))
            raise WorkcellError(
                f"no {color!r} {self.name} in the simulator (colours: {known})"
            ) from None

    @property
    def supported(self) -> tuple[float, float]:
        """The sizes it is supported at (``supported_sizes``: its bands and beyond)."""
        lo = min(b[0] for b in self.sizes.values())
        hi = max(b[1] for b in self.sizes.values())
        return supported_sizes(lo, hi, self.container is not None)

    def geometry(self, size: float) -> Geometry:
        if not 0.005 <= size <= 1.0:
            raise WorkcellError(f"{self.name}: size {size} m is outside 0.005-1.0 m")
        return _geometry(self, round(size, 6))


#: How far beyond the sizes a class comes in by default (its ``sizes``, the bands random scenes
#: draw from) it is supported, as a ratio either way: the world builds any class at any size,
#: and tables hold 6.5 cm cups, 7 cm cans and 9.5 cm tomatoes. The bench's ``beyond`` kind puts
#: objects there (the model database is built at the bands only: docs/perception.md, Supported
#: sizes).
SIZE_REACH = 1.4
#: Loose objects are supported below this size and containers from it (m): perception takes a
#: model this large for a container (described coarser, holding what lies in it).
CONTAINER_FROM = 0.22


def supported_sizes(lo: float, hi: float, container: bool) -> tuple[float, float]:
    """The sizes (m) a class whose bands run from ``lo`` to ``hi`` is supported at: ``lo /
    SIZE_REACH`` to ``hi * SIZE_REACH`` (to the millimetre), a loose object's below
    ``CONTAINER_FROM``, a container's from it.

    >>> supported_sizes(0.08, 0.105, False)
    (0.057, 0.147)
    >>> supported_sizes(0.11, 0.2, False)
    (0.079, 0.219)
    >>> supported_sizes(0.24, 0.3, True)
    (0.22, 0.42)
    """
    below, above = round(lo / SIZE_REACH, 3), round(hi * SIZE_REACH, 3)
    if container:
        return max(below, CONTAINER_FROM), above
    return below, min(above, round(CONTAINER_FROM - 0.001, 3))


def _box_of_wood(size: float, spec: Container) -> Geometry:
    # Floor and four walls; the origin is the centre of the outer bounding box.
    sx, sy, h, w = (
        size * min(1.0, spec.aspect),
        size * min(1.0, 1.0 / spec.aspect),
        spec.height,
        spec.wall,
    )
    bottom = -h / 2.0
    boxes = (
        Box((sx, sy, w), (0.0, 0.0, bottom + w / 2.0)),
        Box((w, sy, h), ((sx - w) / 2.0, 0.0, 0.0)),
        Box((w, sy, h), (-(sx - w) / 2.0, 0.0, 0.0)),
        Box((sx - 2 * w, w, h), (0.0, (sy - w) / 2.0, 0.0)),
        Box((sx - 2 * w, w, h), (0.0, -(sy - w) / 2.0, 0.0)),
    )
    wood = sum(b.extents[0] * b.extents[1] * b.extents[2] for b in boxes)
    return Geometry(extents=(sx, sy, h), mass=wood * 500.0, boxes=boxes)


@functools.lru_cache(maxsize=256)
def _geometry(cls: ObjectClass, size: float) -> Geometry:
    if cls.container is not None:
        return _box_of_wood(size, cls.container)
    if cls.mesh is None:  # a plain cube
        return Geometry(
            extents=(size, size, size),
            mass=size**3 * cls.density,
            boxes=(Box((size, size, size), (0.0, 0.0, 0.0)),),
        )
    mesh = cls.mesh(size)
    mesh = mesh.scaled(*(size / max(mesh.extents),) * 3)  # largest extent is exactly ``size``
    ex, ey, ez = mesh.extents
    mass = math.pi / 6.0 * ex * ey * ez * cls.density  # the ellipsoid in the box, near enough
    return Geometry(extents=(ex, ey, ez), mass=mass, mesh=mesh)


def _rgb(r: int, g: int, b: int) -> RGBA:
    return (r / 255.0, g / 255.0, b / 255.0, 1.0)


OBJECT_CLASSES: Mapping[str, ObjectClass] = {
    c.name: c
    for c in (
        ObjectClass(
            "apple",
            "sphere",
            {"red": _rgb(200, 30, 35), "green": _rgb(120, 190, 50), "yellow": _rgb(230, 200, 60)},
            {"small": (0.060, 0.068), "big": (0.085, 0.095)},
            mesh=meshes.apple,
        ),
        ObjectClass(
            "orange",
            "sphere",
            {"orange": _rgb(250, 140, 20)},
            {"small": (0.062, 0.068), "big": (0.075, 0.085)},
            mesh=meshes.orange,
        ),
        ObjectClass(
            "lemon",
            "ellipsoid",
            {"yellow": _rgb(245, 230, 60)},
            {"small": (0.065, 0.072), "big": (0.080, 0.088)},
            mesh=meshes.lemon,
            elongated=True,
        ),
        ObjectClass(
            "banana",
            "cylinder",
            {"yellow": _rgb(240, 210, 50), "green": _rgb(160, 200, 60)},
            {"small": (0.150, 0.165), "big": (0.185, 0.200)},
            mesh=meshes.banana,
            elongated=True,
        ),
        ObjectClass(
            "pear",
            "pear",
            {"green": _rgb(170, 200, 70), "yellow": _rgb(225, 205, 80)},
            {"small": (0.080, 0.088), "big": (0.100, 0.110)},
            mesh=meshes.pear,
        ),
        ObjectClass(
            "can",
            "cylinder",
            {"red": _rgb(190, 20, 30), "blue": _rgb(30, 70, 180), "silver": _rgb(190, 190, 195)},
            {"small": (0.100, 0.105), "big": (0.120, 0.125)},
            mesh=lambda size: meshes.cylinder(0.55 * size, size),
            density=400.0,
            is_fruit=False,
        ),
        ObjectClass(
            "cube",
            "box",
            {
                "blue": _rgb(40, 80, 200),
                "red": _rgb(200, 40, 40),
                "white": _rgb(235, 235, 235),
                "green": _rgb(40, 160, 60),
                "yellow": _rgb(240, 210, 40),
            },
            {"small": (0.040, 0.045), "big": (0.055, 0.060)},
            density=300.0,
            elongated=True,
            is_fruit=False,
        ),
        ObjectClass(
            "tomato",
            "sphere",
            {"red": _rgb(215, 40, 30), "green": _rgb(110, 170, 60)},
            {"small": (0.055, 0.062), "big": (0.080, 0.088)},
            mesh=meshes.orange,
        ),
        ObjectClass(
            "peach",
            "sphere",
            {
                "pink": _rgb(240, 150, 130),
                "orange": _rgb(245, 160, 80),
                "yellow": _rgb(240, 200, 100),
            },
            {"small": (0.060, 0.066), "big": (0.075, 0.082)},
            mesh=meshes.apple,
        ),
        ObjectClass(
            "plum",
            "sphere",
            {"purple": _rgb(100, 40, 90), "red": _rgb(160, 30, 50)},
            {"small": (0.040, 0.045), "big": (0.050, 0.056)},
            mesh=meshes.apple,
        ),
        ObjectClass(
            "mango",
            "ellipsoid",
            {
                "yellow": _rgb(240, 190, 50),
                "green": _rgb(120, 170, 50),
                "orange": _rgb(240, 150, 40),
                "red": _rgb(200, 60, 50),
            },
            {"small": (0.090, 0.100), "big": (0.110, 0.125)},
            mesh=meshes.lemon,
            elongated=True,
        ),
        ObjectClass(
            "potato",
            "ellipsoid",
            {"brown": _rgb(170, 130, 80)},
            {"small": (0.060, 0.070), "big": (0.080, 0.095)},
            mesh=meshes.lemon,
            elongated=True,
            is_fruit=False,
        ),
        ObjectClass(
            "carrot",
            "cylinder",
            {"orange": _rgb(240, 120, 30)},
            {"small": (0.120, 0.135), "big": (0.150, 0.170)},
            mesh=meshes.carrot,
            elongated=True,
            is_fruit=False,
        ),
        ObjectClass(
            "egg",
            "ellipsoid",
            {"white": _rgb(240, 235, 220), "brown": _rgb(200, 150, 100)},
            {"small": (0.050, 0.055), "big": (0.058, 0.064)},
            mesh=meshes.lemon,
            elongated=True,
            is_fruit=False,
        ),
        ObjectClass(
            "ball",
            "sphere",
            {
                "red": _rgb(210, 30, 40),
                "blue": _rgb(30, 80, 200),
                "green": _rgb(40, 160, 60),
                "yellow": _rgb(240, 210, 40),
                "white": _rgb(240, 240, 240),
            },
            {"small": (0.055, 0.065), "big": (0.095, 0.105)},
            mesh=meshes.sphere,
            density=150.0,
            is_fruit=False,
        ),
        ObjectClass(
            "bottle",
            "cylinder",
            {"blue": _rgb(40, 90, 190), "green": _rgb(40, 140, 70), "white": _rgb(235, 235, 235)},
            {"small": (0.110, 0.125), "big": (0.180, 0.200)},
            mesh=lambda size: meshes.cylinder(0.45 * size, size),
            density=300.0,
            is_fruit=False,
        ),
        ObjectClass(
            "cup",
            "cylinder",
            {"white": _rgb(240, 240, 240), "red": _rgb(200, 40, 40)},
            {"small": (0.080, 0.090), "big": (0.095, 0.105)},
            mesh=lambda size: meshes.cylinder(0.85 * size, size),
            density=300.0,
            is_fruit=False,
        ),
        ObjectClass(
            "tray",
            "box",
            {"white": _rgb(235, 235, 230), "gray": _rgb(128, 128, 128)},
            {"small": (0.26, 0.28), "big": (0.30, 0.32)},
            container=Container(height=0.04),
            is_fruit=False,
        ),
        ObjectClass(
            "bin",
            "box",
            {"gray": _rgb(128, 128, 128), "black": _rgb(40, 40, 40)},
            {"small": (0.24, 0.26), "big": (0.28, 0.30)},
            container=Container(height=0.12),
            is_fruit=False,
        ),
        ObjectClass(
            "basket",
            "box",
            {"brown": _rgb(140, 90, 45), "black": _rgb(40, 40, 40)},
            {"small": (0.26, 0.28), "big": (0.30, 0.32)},
            container=Container(height=0.10),
            is_fruit=False,
        ),
        ObjectClass(
            "box",
            "box",
            {"brown": _rgb(175, 135, 85), "white": _rgb(230, 230, 225)},
            {"small": (0.26, 0.28), "big": (0.30, 0.32)},
            container=Container(height=0.12, aspect=0.75),
            is_fruit=False,
        ),
    )
}

#: Chinese names of the classes (contracts §1: a Chinese-valued map builds the same world).
_ALIASES = {
    "苹果": "apple",
    "橙子": "orange",
    "柠檬": "lemon",
    "香蕉": "banana",
    "梨": "pear",
    "罐子": "can",
    "方块": "cube",
    "篮子": "basket",
    "箱子": "box",
    "桃子": "peach",
    "李子": "plum",
    "芒果": "mango",
    "西红柿": "tomato",
    "番茄": "tomato",
    "土豆": "potato",
    "胡萝卜": "carrot",
    "鸡蛋": "egg",
    "球": "ball",
    "瓶子": "bottle",
    "杯子": "cup",
    "托盘": "tray",
    "桶": "bin",
    "盒子": "box",
}
_COLOR_ALIASES = {
    "红": "red",
    "红色": "red",
    "绿": "green",
    "绿色": "green",
    "黄": "yellow",
    "黄色": "yellow",
    "橙": "orange",
    "橙色": "orange",
    "棕": "brown",
    "棕色": "brown",
    "蓝": "blue",
    "蓝色": "blue",
    "白": "white",
    "白色": "white",
    "黑": "black",
    "黑色": "black",
    "银": "silver",
    "银色": "silver",
    "粉": "pink",
    "粉色": "pink",
    "粉红色": "pink",
    "紫": "purple",
    "紫色": "purple",
    "灰": "gray",
    "灰色": "gray",
    "grey": "gray",
}


def object_class(name: str) -> ObjectClass:
    """The registry entry for a map ``name``; an unknown name is a :class:`WorkcellError`.

    >>> object_class("apple").shape
    'sphere'
    """
    key = _ALIASES.get(name, name).strip().lower()
    try:
        return OBJECT_CLASSES[key]
    except KeyError:
        known = ", ".join(sorted(OBJECT_CLASSES))
        raise WorkcellError(
            f"unknown object class {name!r} (the simulator knows: {known})"
        ) from None


def color_word(color: str) -> str:
    """The English colour word the registry uses for a map colour (Chinese words mapped)."""
    return _COLOR_ALIASES.get(color, color).strip().lower()
