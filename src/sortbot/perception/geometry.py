"""Size and position of an object from its own points on the table (eq. 13's size, x, y, z).

The visible part of an object is about half of it, but what stands on a table shows its whole
footprint from above and its whole height: size = the larger of the height above the table and
the longer side of the footprint's minimum-area rectangle (percentile-trimmed), position = the
rectangle's centre at half the height. Round objects use a sphere fit instead (centre and
diameter from the visible cap).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points, as_points, median_rows, percentile, unique
from sortbot.perception.errors import PerceptionError
from sortbot.perception.kernels import kernel
from sortbot.perception.linalg import lstsq_small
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


@kernel
def _sphere_lsq(pts: Points, keep: npt.NDArray[np.bool_]) -> tuple[float, float, float, float]:
    """Algebraic least-squares sphere through the kept points: |p|^2 = 2 c.p + (r^2 - |c|^2),
    by its 4x4 normal equations."""
    ata = np.zeros((4, 4))
    atb = np.zeros(4)
    row = np.empty(4)
    for i in range(pts.shape[0]):
        if not keep[i]:
            continue
        row[0], row[1], row[2], row[3] = 2 * pts[i, 0], 2 * pts[i, 1], 2 * pts[i, 2], 1.0
        b = pts[i, 0] ** 2 + pts[i, 1] ** 2 + pts[i, 2] ** 2
        for a in range(4):
            atb[a] += row[a] * b
            for c in range(4):
                ata[a, c] += row[a] * row[c]
    sol = lstsq_small(ata, atb)
    cc = sol[0] ** 2 + sol[1] ** 2 + sol[2] ** 2
    return sol[0], sol[1], sol[2], math.sqrt(max(sol[3] + cc, 0.0))


@kernel
def _fit_sphere(pts: Points, iterations: int) -> tuple[float, float, float, float]:
    n = pts.shape[0]
    keep = np.ones(n, dtype=np.bool_)
    res = np.empty(n)
    cx, cy, cz, r = 0.0, 0.0, 0.0, 0.0
    for _ in range(iterations):
        cx, cy, cz, r = _sphere_lsq(pts, keep)
        for i in range(n):
            d = math.sqrt((pts[i, 0] - cx) ** 2 + (pts[i, 1] - cy) ** 2 + (pts[i, 2] - cz) ** 2)
            res[i] = abs(d - r)
        limit = max(3.0 * np.median(res), 1e-4)
        count = 0
        for i in range(n):
            keep[i] = res[i] < limit
            count += keep[i]
        if count < 4:
            break
    return cx, cy, cz, r


def fit_sphere(points: npt.ArrayLike, iterations: int = 3) -> tuple[Points, float]:
    """Least-squares sphere (centre, radius): algebraic fit, then refits without outliers
    (residuals beyond 3x their median)."""
    pts = as_points(points)
    if len(pts) < 4:
        raise PerceptionError(f"a sphere needs at least 4 points, got {len(pts)}")
    cx, cy, cz, r = _fit_sphere(pts, iterations)
    return np.array([cx, cy, cz]), float(r)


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
    angles = unique(np.mod(np.arctan2(edges[:, 1], edges[:, 0]), np.pi / 2))
    c, s_ = np.cos(angles), np.sin(angles)
    u = hull @ np.stack([c, s_])  # (H, A): coordinates along each candidate side
    v = hull @ np.stack([-s_, c])
    du, dv = np.ptp(u, axis=0), np.ptp(v, axis=0)
    k = int(np.argmin(du * dv))
    ax_u, ax_v = np.array([c[k], s_[k]]), np.array([-s_[k], c[k]])
    mid = ax_u * (u[:, k].max() + u[:, k].min()) / 2 + ax_v * (v[:, k].max() + v[:, k].min()) / 2
    side = ax_u if du[k] >= dv[k] else ax_v
    return float(max(du[k], dv[k])), float(min(du[k], dv[k])), mid, side


def extent_on_table(points: npt.ArrayLike, plane: Plane, trim: float = 1.0) -> Extent:
    """Footprint rectangle and height of an object standing on ``plane``."""
    pts = as_points(points)
    if len(pts) < 3:
        raise PerceptionError(f"an object needs at least 3 points, got {len(pts)}")
    heights = plane.heights(pts)
    top = percentile(heights, 100 - trim)
    basis = plane_basis(plane)
    xy = pts @ basis.T
    if trim > 0 and len(xy) > 50:  # drop the trim% farthest from the median (stray points)
        d = np.linalg.norm(xy - median_rows(xy), axis=1)
        xy = xy[d <= percentile(d, 100 - trim)]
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


def sphere_extent(points: npt.ArrayLike, plane: Plane, base: Extent | None = None) -> Extent:
    """Centre and diameter of a round object from a sphere fit of its visible cap (``base``:
    its :func:`extent_on_table`, if already known)."""
    c, r = fit_sphere(points)
    base = base or extent_on_table(points, plane)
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
    b = _cross(n, a)
    c = np.array(ext.center)
    # x along a, n x a, -a, -(n x a); y = n x x (the next of them); z = n
    sides = (a, b, -a, -b)
    return [(np.stack([sides[k], sides[(k + 1) % 4], n], axis=1), c) for k in range(4)]


def _cross(u: npt.NDArray[np.float64], v: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """u x v of two 3-vectors (np.cross costs ~20 us a call, more than the product)."""
    return np.array(
        [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    )


def sphere_segments(
    points: npt.ArrayLike,
    radius_range: tuple[float, float] = (0.018, 0.065),
    threshold: float = 0.003,
    min_inliers: int = 80,
    hypotheses: int = 400,
    seed: int = 0,
) -> list[npt.NDArray[np.int64]]:
    """Round objects in a cluster, one by one: the RANSAC sphere (radius in ``radius_range``)
    with most points within ``threshold``, its points taken out, again (touching fruit)."""
    pts = as_points(points)
    rng = np.random.default_rng(seed)
    left = np.arange(len(pts))
    out: list[npt.NDArray[np.int64]] = []
    while len(left) >= min_inliers:
        p = pts[left]
        pick = rng.integers(0, len(p), size=(hypotheses, 4))
        q = p[pick]  # (H, 4, 3): solve |x - c|^2 = r^2 through 4 points
        a = 2.0 * (q[:, 1:] - q[:, :1])
        b = (q[:, 1:] ** 2).sum(2) - (q[:, :1] ** 2).sum(2)
        ok = np.abs(np.linalg.det(a)) > 1e-12
        if not ok.any():
            break
        c = np.linalg.solve(a[ok], b[ok][..., None])[..., 0]
        r = np.linalg.norm(q[ok, 0] - c, axis=1)
        good = (r >= radius_range[0]) & (r <= radius_range[1])
        if not good.any():
            break
        c, r = c[good], r[good]
        dist = np.abs(np.linalg.norm(p[None, :, :] - c[:, None, :], axis=2) - r[:, None])
        counts = (dist < threshold).sum(axis=1)
        best = int(np.argmax(counts))
        if counts[best] < min_inliers:
            break
        centre, rad = fit_sphere(p[dist[best] < threshold])
        # the object: everything within the refitted sphere's shell (and inside it)
        d = np.linalg.norm(p - centre, axis=1)
        mine = d < rad + 2 * threshold
        if mine.sum() < min_inliers:
            break
        out.append(left[mine])
        left = left[~mine]
    return out
