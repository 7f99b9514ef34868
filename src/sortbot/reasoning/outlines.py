"""What a thing looks like in outline (round, long, flat; issue 9: 圆圆的那个, 长长的那个黑的), from
what is known of it: the map's shape word first (contracts §1 ``shape``: a sphere is round and
neither long nor flat), then, where that leaves a question open, the proportions of its class in
the object registry (:data:`sortbot.workcell.objects.OBJECT_CLASSES`: a banana's mesh is long, a
can's is not). What neither tells stays unknown, and a shape word about such things is said
back, never guessed.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from sortbot.language.base import OUTLINES, Outline
from sortbot.workcell.objects import OBJECT_CLASSES

#: Map shape words (either language) and the outlines each settles: True it has it, False it
#: has not; an outline a solid leaves open is missing (a cylinder may be a coaster or a straw).
_SOLID_LOOKS: tuple[tuple[tuple[str, ...], tuple[tuple[Outline, bool], ...]], ...] = (
    (
        ("sphere", "ball", "球体", "球", "球形", "圆球"),
        (("round", True), ("long", False), ("flat", False)),
    ),
    (("ellipsoid", "egg", "椭球体", "椭球", "椭圆体"), (("round", True), ("flat", False))),
    (("box", "cuboid", "长方体", "方块", "盒形"), (("round", False),)),
    (("cube", "正方体", "立方体"), (("round", False), ("long", False), ("flat", False))),
)
_SOLIDS: Mapping[str, Mapping[Outline, bool]] = {
    word: dict(settled) for words, settled in _SOLID_LOOKS for word in words
}
#: Map shape words of a cylinder: round where it is not long (a can, a coaster), long where it
#: is (a straw); which of the two only its class's proportions tell.
_CYLINDERS = frozenset({"cylinder", "圆柱体", "圆柱", "圆柱形"})
#: Proportions of a class's mesh (extents sorted small to large): long where the largest is at
#: least this many times the middle one (a banana 3.9, a carrot 5.6; a can 1.8, a lemon 1.4).
LONG_RATIO = 2.0
#: Flat where the smallest is at most this part of the middle one (a coin, a plate).
FLAT_RATIO = 0.4
#: Registry shapes that are round whatever their proportions (an apple, a lemon, a pear).
_ROUND_CLASSES = frozenset({"sphere", "ellipsoid", "pear"})


@dataclass(frozen=True)
class Looks:
    """The outlines a thing is known to have (``has``) and those not known either way
    (``unknown``); every other outline it is known not to have."""

    has: frozenset[Outline] = frozenset()
    unknown: frozenset[Outline] = frozenset(OUTLINES)


def looks_of(name: str, shape: str, size: float) -> Looks:
    """The outlines a thing called ``name`` (a canonical name) with the map's ``shape`` word and
    ``size`` (its largest extent, m) is known to have.

    >>> looks_of("bead", "sphere", 0.03).has
    frozenset({'round'})
    >>> sorted(looks_of("stylus", "cylinder", 0.14).unknown)
    ['flat', 'long', 'round']
    >>> sorted(looks_of("banana", "cylinder", 0.16).has)
    ['long']
    >>> looks_of("can", "cylinder", 0.12).has, looks_of("can", "cylinder", 0.12).unknown
    (frozenset({'round'}), frozenset())
    """
    solid = shape.strip().lower()
    known: dict[Outline, bool] = {**_class_looks(name, size), **_SOLIDS.get(solid, {})}
    if solid in _CYLINDERS and "long" in known:
        known["round"] = not known["long"]  # a can is round, a carrot or a straw is long
    return Looks(
        has=frozenset(o for o, v in known.items() if v),
        unknown=frozenset(o for o in OUTLINES if o not in known),
    )


def _class_looks(name: str, size: float) -> dict[Outline, bool]:
    """What the registry's class of ``name`` tells of its outline at ``size``; nothing for a
    name the registry lacks, a container or a size it cannot build."""
    cls = OBJECT_CLASSES.get(name)
    if cls is None or cls.container is not None:
        return {}
    lo, hi = cls.supported
    small, middle, large = sorted(cls.geometry(min(max(size, lo), hi)).extents)
    long = large >= LONG_RATIO * middle
    return {
        "long": long,
        "flat": small <= FLAT_RATIO * middle,
        "round": cls.shape in _ROUND_CLASSES or (cls.shape == "cylinder" and not long),
    }
