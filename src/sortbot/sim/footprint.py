"""2-D footprints on the table (circles and oriented rectangles) and their overlap test.

Random scenes use them to place objects touching but never interpenetrating; a footprint
always contains the object's outline seen from above.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Footprint:
    """A circle (``half == (r, r)`` and ``round``) or a rectangle of half sides ``half``,
    turned by ``yaw``, centred at (x, y)."""

    x: float
    y: float
    half: tuple[float, float]
    yaw: float = 0.0
    round: bool = False

    def moved(self, x: float, y: float) -> Footprint:
        return Footprint(x, y, self.half, self.yaw, self.round)

    @property
    def reach(self) -> float:
        """Radius of the circle around the centre that holds the footprint."""
        return self.half[0] if self.round else math.hypot(*self.half)

    def _axes(self) -> tuple[np.ndarray, np.ndarray]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([c, s]), np.array([-s, c])


def gap(a: Footprint, b: Footprint) -> float:
    """Clearance between two footprints (m); negative or 0 when they overlap.

    >>> gap(Footprint(0, 0, (1, 1), round=True), Footprint(3, 0, (1, 1), round=True))
    1.0
    """
    if a.round and b.round:
        return math.hypot(a.x - b.x, a.y - b.y) - a.half[0] - b.half[0]
    if a.round or b.round:
        circle, rect = (a, b) if a.round else (b, a)
        ux, uy = rect._axes()
        d = np.array([circle.x - rect.x, circle.y - rect.y])
        local = np.array([d @ ux, d @ uy])
        outside = np.maximum(np.abs(local) - np.array(rect.half), 0.0)
        if np.all(outside == 0.0):
            return -circle.half[0]
        return float(np.linalg.norm(outside)) - circle.half[0]
    # Two rectangles: the largest separation along the four candidate axes (SAT).
    d = np.array([b.x - a.x, b.y - a.y])
    best = -math.inf
    for axis in (*a._axes(), *b._axes()):
        ra = sum(h * abs(axis @ u) for h, u in zip(a.half, a._axes(), strict=True))
        rb = sum(h * abs(axis @ u) for h, u in zip(b.half, b._axes(), strict=True))
        best = max(best, abs(float(d @ axis)) - ra - rb)
    return best
