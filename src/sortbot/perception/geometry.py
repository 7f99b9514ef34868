"""Size and position of an object from its own points on the table (eq. 13's size, x, y, z).

The visible part of an object is about half of it, but what stands on a table shows its whole
footprint from above and its whole height: size = the larger of the height above the table and
the longer side of the footprint's minimum-area rectangle (percentile-trimmed), position = the
rectangle's centre at half the height. Round objects use a sphere fit instead (centre and
diameter from the visible cap).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points, as_points
from sortbot.perception.errors import PerceptionError
from sortbot.perception.plane import Plane, hull_2d, plane_basis


@dataclass(frozen=True)
class Extent:
    center: tuple[float, float, float]  # in the cloud's frame
    size: float  # largest extent (m)
    height: float
    length: float
    width: float
    axis: tuple[float, float, float] = (1.0, 0.0, 0.0)  # the footprint's long side (unit)
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)  # the table's normal (up)


def fit_sphere(points: npt.ArrayLike, iterations: int = 3) -> tuple[Points, float]:
    """Least-squares sphere (centre, radius): algebraic fit, then refits without outliers."""
    pts = as_points(points)
    if len(pts) < 4:
        raise PerceptionError(f"a sphere needs at least 4 points, got {len(pts)}")
    keep = np.ones(len(pts), dtype=bool)
    c, r = pts.mean(axis=0), 0.0
    for _ in range(iterations):
        p = pts[keep]
        a = np.c_[2 * p, np.ones(len(p))]
        sol, *_ = np.linalg.lstsq(a, (p**2).sum(1), rcond=None)
        c = sol[:3]
        r = float(np.sqrt(max(sol[3] + c @ c, 0.0)))
        res = np.abs(np.linalg.norm(pts - c, axis=1) - r)
        keep = res < max(3.0 * np.median(res), 1e-4)
        if keep.sum() < 4:
            break
    return c, r


def _min_area_rect(
    xy: npt.NDArray[np.float64],
) -> tuple[float, float, npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """(length, width, centre, long-side direction) of the minimum-area rectangle (2-D)."""
    hull = hull_2d(xy)
    if len(hull) < 3:
        span = np.ptp(xy, axis=0) if len(xy) else np.zeros(2)
        mid = (xy.max(0) + xy.min(0)) / 2 if len(xy) else np.zeros(2)
        return float(span.max()), float(span.min()), mid, np.array([1.0, 0.0])
    edges = np.roll(hull, -1, axis=0) - hull
    angles = np.unique(np.mod(np.arctan2(edges[:, 1], edges[:, 0]), np.pi / 2))
    best = (np.inf, 0.0, 0.0, np.zeros(2), np.array([1.0, 0.0]))
    for a in angles:
        rot = np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])
        q = hull @ rot.T
        lo, hi = q.min(0), q.max(0)
        area = float(np.prod(hi - lo))
        if area < best[0]:
            mid = rot.T @ ((lo + hi) / 2)
            side = rot[0] if (hi - lo)[0] >= (hi - lo)[1] else rot[1]
            best = (area, float((hi - lo).max()), float((hi - lo).min()), mid, side)
    return best[1], best[2], best[3], best[4]


def extent_on_table(points: npt.ArrayLike, plane: Plane, trim: float = 1.0) -> Extent:
    """Footprint rectangle and height of an object standing on ``plane``."""
    pts = as_points(points)
    if len(pts) < 3:
        raise PerceptionError(f"an object needs at least 3 points, got {len(pts)}")
    heights = plane.heights(pts)
    top = float(np.percentile(heights, 100 - trim))
    basis = plane_basis(plane)
    xy = pts @ basis.T
    if trim > 0 and len(xy) > 50:  # drop the trim% farthest from the median (stray points)
        d = np.linalg.norm(xy - np.median(xy, axis=0), axis=1)
        xy = xy[d <= np.percentile(d, 100 - trim)]
    length, width, mid, side = _min_area_rect(xy)
    n = np.array(plane.normal)
    on_plane = mid @ basis - plane.d * n  # the footprint centre, on the plane
    centre = on_plane + n * top / 2
    axis = side @ basis
    return Extent(
        (float(centre[0]), float(centre[1]), float(centre[2])),
        max(top, length),
        top,
        length,
        width,
        (float(axis[0]), float(axis[1]), float(axis[2])),
        (float(n[0]), float(n[1]), float(n[2])),
    )


def sphere_extent(points: npt.ArrayLike, plane: Plane) -> Extent:
    """Centre and diameter of a round object from a sphere fit of its visible cap."""
    c, r = fit_sphere(points)
    base = extent_on_table(points, plane)
    return Extent(
        (float(c[0]), float(c[1]), float(c[2])),
        2 * r,
        base.height,
        2 * r,
        2 * r,
        base.axis,
        base.normal,
    )


def standing_poses(ext: Extent) -> list[tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]]:
    """Pose hypotheses (R, t: object frame -> cloud frame) of an upright object: z along the
    table normal, x along the footprint's long side, each of the four quarter turns."""
    n = np.array(ext.normal)
    a = np.array(ext.axis)
    out = []
    for k in range(4):
        x = a if k % 2 == 0 else np.cross(n, a)
        x = x if k < 2 else -x
        r = np.stack([x, np.cross(n, x), n], axis=1)
        out.append((r, np.array(ext.center)))
    return out
