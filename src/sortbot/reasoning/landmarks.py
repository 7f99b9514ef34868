"""Where a thing stands to a landmark (issue 9): "the apple next to the blue cup", 碗旁边的梨,
"the pear behind the bowl", "the one nearest the basket", "between the two apples".

Pure geometry on the belief's things, in the robot frame of contracts §1 (x forward, y left;
"front" is nearer the robot, so in front of a landmark is at smaller x). A side relation holds
inside the 90° cone around that direction from the landmark's centre (the usual reading of
projective prepositions); "next to" holds when the surfaces are at most :data:`BESIDE_GAP`
apart; "between" when the thing projects inside the segment joining two landmarks and lies
near it. Distances are between surfaces (centre distance less both half sizes), so a big
basket's neighbours are as near as a cup's.
"""

from __future__ import annotations

import math
from itertools import combinations

from sortbot.language.base import Relation
from sortbot.reasoning.belief import Thing

#: Surfaces at most this far apart (m) are "next to" each other.
BESIDE_GAP = 0.12
#: "Between A and B": at most this fraction of the A-B distance off the line joining them.
BETWEEN_OFFSET = 0.5
#: The nearer of two things is "clearly" nearer when it is nearer by this much (m).
CLEARLY = 0.02


def gap(a: Thing, b: Thing) -> float:
    """The distance between two things' surfaces on the table (0 when they touch).

    >>> t = lambda i, x, y, s: Thing(i, "cup", "red", None, (x, y, 0.7), s, False, None)
    >>> round(gap(t(1, 0.3, 0.0, 0.08), t(2, 0.3, 0.14, 0.08)), 3)
    0.06
    """
    d = math.hypot(a.xyz[0] - b.xyz[0], a.xyz[1] - b.xyz[1])
    return max(0.0, d - (a.size + b.size) / 2)


def stands(thing: Thing, relation: Relation, anchor: Thing) -> bool:
    """``thing`` stands in ``relation`` to one landmark (not "between", which needs two).

    >>> t = lambda i, x, y: Thing(i, "pear", "green", None, (x, y, 0.7), 0.07, False, None)
    >>> bowl = t(9, 0.4, 0.0)
    >>> [stands(t(1, 0.55, 0.05), r, bowl) for r in ("behind", "front_of", "left_of")]
    [True, False, False]
    """
    dx = thing.xyz[0] - anchor.xyz[0]
    dy = thing.xyz[1] - anchor.xyz[1]
    if relation == "beside":
        return gap(thing, anchor) <= BESIDE_GAP
    if relation == "left_of":
        return dy > 0 and dy >= abs(dx)
    if relation == "right_of":
        return dy < 0 and -dy >= abs(dx)
    if relation == "front_of":
        return dx < 0 and -dx >= abs(dy)
    if relation == "behind":
        return dx > 0 and dx >= abs(dy)
    return relation in ("nearest_to", "farthest_from")


def between(thing: Thing, a: Thing, b: Thing) -> bool:
    """``thing`` lies between ``a`` and ``b``: it projects inside the segment a-b and lies off
    the line by at most BETWEEN_OFFSET of its length.

    >>> t = lambda i, x, y: Thing(i, "apple", "red", None, (x, y, 0.7), 0.07, False, None)
    >>> between(t(3, 0.32, 0.0), t(1, 0.3, 0.15), t(2, 0.3, -0.15))
    True
    >>> between(t(3, 0.32, 0.3), t(1, 0.3, 0.15), t(2, 0.3, -0.15))
    False
    """
    ax, ay = a.xyz[0], a.xyz[1]
    vx, vy = b.xyz[0] - ax, b.xyz[1] - ay
    length = math.hypot(vx, vy)
    if length < 1e-6:
        return False
    px, py = thing.xyz[0] - ax, thing.xyz[1] - ay
    along = (px * vx + py * vy) / length
    off = abs(px * vy - py * vx) / length
    return 0.0 < along < length and off <= BETWEEN_OFFSET * length


def related(
    candidates: tuple[Thing, ...],
    relation: Relation,
    anchors: tuple[Thing, ...],
    second: tuple[Thing, ...] = (),
) -> tuple[Thing, ...]:
    """The candidates that stand in ``relation`` to any landmark (never a landmark itself),
    the nearest to its landmark first. "Between" takes one landmark from ``anchors`` and one
    from ``second``, or, without ``second``, any two of ``anchors`` ("between the two apples").
    """
    ids = {t.id for t in (*anchors, *second)}
    # a thing in a container landmark is in it, not beside it (the egg in the bowl)
    pool = tuple(t for t in candidates if t.id not in ids and t.inside not in ids)
    if relation == "between":
        pairs = (
            [(a, b) for a in anchors for b in second if a.id != b.id]
            if second
            else list(combinations(anchors, 2))
        )
        found = [t for t in pool if any(between(t, a, b) for a, b in pairs)]
        return tuple(sorted(found, key=lambda t: min(gap(t, x) for p in pairs for x in p)))
    found = [t for t in pool if any(stands(t, relation, a) for a in anchors)]
    far = relation == "farthest_from"
    return tuple(sorted(found, key=lambda t: _distance(t, anchors, far)))


def closest(
    found: tuple[Thing, ...], relation: Relation, anchors: tuple[Thing, ...], count: int
) -> tuple[Thing, ...]:
    """The ``count`` of ``found`` (as :func:`related` orders them) that are clearly nearest to
    their landmark (farthest, for "farthest from"); () when the next one is about as near.

    >>> t = lambda i, x, y: Thing(i, "apple", "red", None, (x, y, 0.7), 0.07, False, None)
    >>> basket = Thing(9, "basket", "brown", None, (0.4, 0.3, 0.65), 0.3, True, None)
    >>> apples = related((t(1, 0.4, 0.0), t(2, 0.4, -0.2)), "nearest_to", (basket,))
    >>> [a.id for a in closest(apples, "nearest_to", (basket,), 1)]
    [1]
    """
    if count <= 0 or count > len(found):
        return ()
    if count == len(found):
        return found
    far = relation == "farthest_from"
    key = [_distance(t, anchors, far) for t in found]
    if key[count] - key[count - 1] < CLEARLY:
        return ()
    return found[:count]


def tied(
    found: tuple[Thing, ...], relation: Relation, anchors: tuple[Thing, ...], count: int
) -> tuple[Thing, ...]:
    """Those of ``found`` about as near to their landmark as the ``count``-th nearest: the ones
    a choice is between when :func:`closest` finds no clear answer."""
    if count <= 0 or count > len(found):
        return found
    far = relation == "farthest_from"
    limit = _distance(found[count - 1], anchors, far) + CLEARLY
    return tuple(t for t in found if _distance(t, anchors, far) < limit)


def _distance(thing: Thing, anchors: tuple[Thing, ...], far: bool) -> float:
    """The sort key of a thing by its landmarks: the nearest gap (negated farthest gap)."""
    if far:
        return -max(gap(thing, a) for a in anchors)
    return min(gap(thing, a) for a in anchors)
