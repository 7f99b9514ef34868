"""Dominant-plane (table) removal: RANSAC, then a least-squares refit on the inliers.

The plane is ``n . p + d = 0`` with ``n`` a unit normal turned towards the camera (the origin),
so a point's signed distance is its height above the table.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Mask, Points, as_points, positive
from sortbot.perception.errors import PerceptionError
from sortbot.perception.kernels import kernel
from sortbot.perception.linalg import scatter3


@dataclass(frozen=True)
class Plane:
    normal: tuple[float, float, float]
    d: float

    def heights(self, points: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Signed distances of (N, 3) points from the plane (positive on the camera side)."""
        out: npt.NDArray[np.float64] = np.asarray(points, np.float64) @ np.array(self.normal)
        return out + self.d


def fit_plane_lsq(points: npt.ArrayLike) -> Plane:
    """Least-squares plane through (N >= 3) points (smallest principal axis), normal to origin."""
    pts = as_points(points)
    if len(pts) < 3:
        raise PerceptionError(f"a plane needs at least 3 points, got {len(pts)}")
    return _plane_from_moments(pts.mean(axis=0), np.cov(pts, rowvar=False))


def _plane_from_moments(mean: npt.NDArray[np.float64], cov: npt.NDArray[np.float64]) -> Plane:
    n = np.linalg.eigh(cov)[1][:, 0]
    d = -float(n @ mean)
    if d < 0:  # the origin (camera) must be on the positive side: n . 0 + d > 0
        n, d = -n, -d
    return Plane((float(n[0]), float(n[1]), float(n[2])), d)


@kernel
def _inlier_counts(
    pts: Points, normals: Points, ds: npt.NDArray[np.float64], threshold: float
) -> Index:
    counts = np.zeros(normals.shape[0], dtype=np.int64)
    for h in range(normals.shape[0]):
        nx, ny, nz, d = normals[h, 0], normals[h, 1], normals[h, 2], ds[h]
        c = 0
        for p in range(pts.shape[0]):
            if abs(pts[p, 0] * nx + pts[p, 1] * ny + pts[p, 2] * nz + d) < threshold:
                c += 1
        counts[h] = c
    return counts


@kernel
def _inlier_moments(
    pts: Points, normal: npt.NDArray[np.float64], d: float, threshold: float
) -> tuple[int, npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Count, mean and covariance of the points within ``threshold`` of the plane."""
    inl = np.empty(pts.shape[0], dtype=np.int64)
    m = 0
    mean = np.zeros(3)
    for p in range(pts.shape[0]):
        h = pts[p, 0] * normal[0] + pts[p, 1] * normal[1] + pts[p, 2] * normal[2] + d
        if abs(h) < threshold:
            inl[m] = p
            m += 1
            for a in range(3):
                mean[a] += pts[p, a]
    cov = np.zeros((3, 3))
    if m < 3:
        return m, mean, cov
    mean /= m
    scatter3(pts, inl, m, mean, np.empty(0), cov)
    return m, mean, cov / (m - 1)


def ransac_plane(
    points: npt.ArrayLike,
    threshold: float = 0.01,
    iterations: int = 200,
    sample: int = 4000,
    up: npt.ArrayLike | None = None,
    max_tilt_deg: float = 30.0,
    seed: int = 0,
) -> tuple[Plane, Mask]:
    """The plane with most points within ``threshold``, refit by least squares; its inliers.

    RANSAC runs on a random subsample (all hypotheses at once, vectorised); the refit uses the
    inliers of the whole cloud, twice. With ``up`` (a unit vector in the cloud's frame, e.g.
    the robot's z from eq. 12) only planes within ``max_tilt_deg`` of horizontal count.
    """
    pts = as_points(points)
    threshold = positive(threshold, "threshold")
    if len(pts) < 3:
        raise PerceptionError(f"no plane in {len(pts)} points")
    rng = np.random.default_rng(seed)
    sub = pts[rng.choice(len(pts), size=min(sample, len(pts)), replace=False)]
    tri = sub[rng.integers(0, len(sub), size=(iterations, 3))]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norms = np.linalg.norm(normals, axis=1)
    ok = norms > 1e-12
    normals = normals[ok] / norms[ok, None]
    ds = -np.einsum("ij,ij->i", normals, tri[ok, 0])
    if up is not None:
        u = np.asarray(up, dtype=np.float64)
        u = u / np.linalg.norm(u)
        keep = np.abs(normals @ u) >= np.cos(np.radians(max_tilt_deg))
        normals, ds = normals[keep], ds[keep]
    if len(normals) == 0:
        raise PerceptionError("no plane hypothesis fits the constraints")
    counts = _inlier_counts(sub, np.ascontiguousarray(normals), np.ascontiguousarray(ds), threshold)
    best = int(np.argmax(counts))
    plane = Plane(tuple(float(v) for v in normals[best]), float(ds[best]))  # type: ignore[arg-type]
    for _ in range(2):  # least-squares refinement on the whole cloud's inliers
        m, mean, cov = _inlier_moments(pts, np.array(plane.normal), plane.d, threshold)
        if m < 3:
            break
        plane = _plane_from_moments(mean, cov)
    inliers: Mask = np.abs(plane.heights(pts)) < threshold
    return plane, inliers


#: Above this many points :func:`hull_2d` sorts only those not well inside the quadrilateral
#: of the extreme points (Akl and Toussaint's heuristic: about a third of a round footprint).
HULL_FILTER_FROM = 32


@kernel
def _hull_candidates(p: npt.NDArray[np.float64]) -> Index:
    """The points (indices, ascending) not inside the quadrilateral of the lowest and highest
    x and y by more than a hair (1e-9 of its span squared, far above the rounding of the
    cross products): the hull's vertices are among them, and the monotone chain finds the
    same ones (a point it drops is well inside, never a turn it decides)."""
    n = p.shape[0]
    ext = np.zeros(4, dtype=np.int64)  # lowest x, lowest y, highest x, highest y: CCW
    for i in range(1, n):
        if p[i, 0] < p[ext[0], 0]:
            ext[0] = i
        if p[i, 1] < p[ext[1], 1]:
            ext[1] = i
        if p[i, 0] > p[ext[2], 0]:
            ext[2] = i
        if p[i, 1] > p[ext[3], 1]:
            ext[3] = i
    span = max(p[ext[2], 0] - p[ext[0], 0], p[ext[3], 1] - p[ext[1], 1])
    hair = 1e-9 * span * span
    out = np.empty(n, dtype=np.int64)
    k = 0
    for i in range(n):
        inside = True
        for e in range(4):
            a, b = ext[e], ext[(e + 1) % 4]
            cross = (p[b, 0] - p[a, 0]) * (p[i, 1] - p[a, 1]) - (p[b, 1] - p[a, 1]) * (
                p[i, 0] - p[a, 0]
            )
            if not cross > hair:
                inside = False
                break
        if not inside:
            out[k] = i
            k += 1
    return out[:k]


@kernel
def _monotone_chain(p: npt.NDArray[np.float64]) -> Index:
    """Andrew's monotone chain on points sorted by x, then y: the hull's vertices
    counter-clockwise from the leftmost (collinear points are not vertices)."""
    n = p.shape[0]
    hull = np.empty(2 * n, dtype=np.int64)
    k = 0
    for rnd in range(2):  # the lower chain left to right, then the upper one back
        start = k + 1
        for t in range(n) if rnd == 0 else range(n - 2, -1, -1):
            while k >= (2 if rnd == 0 else start):
                a, b = hull[k - 2], hull[k - 1]
                cross = (p[b, 0] - p[a, 0]) * (p[t, 1] - p[a, 1]) - (p[b, 1] - p[a, 1]) * (
                    p[t, 0] - p[a, 0]
                )
                if cross > 0.0:
                    break
                k -= 1
            hull[k] = t
            k += 1
    return hull[: k - 1]


def hull_2d(xy: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """Convex hull (counter-clockwise vertices) of 2-D points; fewer than 3 points: as given;
    all on one line: none."""
    p = np.asarray(xy, dtype=np.float64)
    if len(p) < 3:
        return p
    if len(p) > HULL_FILTER_FROM:  # the points well inside cannot be vertices: sort the rest
        c = p[_hull_candidates(np.ascontiguousarray(p))]
        s = np.ascontiguousarray(c[np.lexsort((c[:, 1], c[:, 0]))])
    else:
        s = np.ascontiguousarray(p[np.lexsort((p[:, 1], p[:, 0]))])
    vertices = _monotone_chain(s)
    if len(vertices) < 3:  # all points on a line
        return p[:0]
    out: npt.NDArray[np.float64] = s[vertices]
    return out


def inside_hull(xy: npt.ArrayLike, hull: npt.ArrayLike) -> Mask:
    """Mask of 2-D points inside (or on) a counter-clockwise convex polygon."""
    pts = np.asarray(xy, dtype=np.float64)
    h = np.asarray(hull, dtype=np.float64)
    if len(h) < 3:
        return np.zeros(len(pts), dtype=bool)
    a, b = h, np.roll(h, -1, axis=0)
    ex, ey = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]
    cross = ex[None, :] * (pts[:, 1, None] - a[None, :, 1])
    cross -= ey[None, :] * (pts[:, 0, None] - a[None, :, 0])
    mask: Mask = np.all(cross >= -1e-9, axis=1)
    return mask


@functools.lru_cache(maxsize=16)
def plane_basis(plane: Plane) -> Points:
    """Two unit vectors spanning the plane (rows), for 2-D coordinates on the table (computed
    once per plane: read-only)."""
    n = np.array(plane.normal)
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(n, a)
    u /= np.linalg.norm(u)
    out = np.stack([u, np.cross(n, u)])
    out.setflags(write=False)
    return out


def table_hull(
    plane: Plane, table_points: npt.ArrayLike, inliers: Mask | None = None
) -> npt.NDArray[np.float64]:
    """Convex hull of the table's points (``table_points[inliers]`` if given) on the plane, in
    :func:`plane_basis` coordinates."""
    table = as_points(table_points, "table_points")
    idx = np.arange(len(table)) if inliers is None else np.flatnonzero(inliers)
    if len(idx) > 5000:  # the hull needs only a sample of the table
        idx = idx[np.linspace(0, len(idx) - 1, 5000).astype(np.int64)]
    return hull_2d(table[idx] @ plane_basis(plane).T)


@kernel
def _over_hull(pts: Points, basis: Points, hull: npt.NDArray[np.float64]) -> Mask:
    n = hull.shape[0]
    ax, ay = hull[:, 0].copy(), hull[:, 1].copy()
    ex, ey = np.empty(n), np.empty(n)
    for k in range(n):
        ex[k] = hull[(k + 1) % n, 0] - hull[k, 0]
        ey[k] = hull[(k + 1) % n, 1] - hull[k, 1]
    b00, b01, b02 = basis[0, 0], basis[0, 1], basis[0, 2]
    b10, b11, b12 = basis[1, 0], basis[1, 1], basis[1, 2]
    mask = np.zeros(pts.shape[0], dtype=np.bool_)
    if n < 3:
        return mask
    for p in range(pts.shape[0]):
        x, y, z = pts[p, 0], pts[p, 1], pts[p, 2]
        px = x * b00 + y * b01 + z * b02
        py = x * b10 + y * b11 + z * b12
        inside = True
        for k in range(n):  # left of (or on) every counter-clockwise edge, as inside_hull
            if ex[k] * (py - ay[k]) - ey[k] * (px - ax[k]) < -1e-9:
                inside = False
                break
        mask[p] = inside
    return mask


def over_hull(points: npt.ArrayLike, plane: Plane, hull: npt.ArrayLike) -> Mask:
    """Mask of points whose foot on the plane is inside (or on) ``hull``, a counter-clockwise
    polygon in :func:`plane_basis` coordinates (:func:`inside_hull` of the projections)."""
    pts = as_points(points)
    h = np.ascontiguousarray(hull, dtype=np.float64).reshape(-1, 2)
    return _over_hull(pts, plane_basis(plane), h)


def height_band(points: npt.ArrayLike, plane: Plane, min_height: float, max_height: float) -> Mask:
    """Mask of points strictly between ``min_height`` and ``max_height`` above the plane."""
    h = plane.heights(as_points(points))
    mask: Mask = (h > min_height) & (h < max_height)
    return mask


def above_table(
    points: npt.ArrayLike,
    plane: Plane,
    table_points: npt.ArrayLike,
    min_height: float = 0.008,
    max_height: float = 0.5,
) -> Mask:
    """Points between ``min_height`` and ``max_height`` above the plane, over the table's hull.

    PCL's ``ExtractPolygonalPrismData`` on the convex hull of the table inliers: what stands on
    the table, not the wall behind it or the floor beside it.
    """
    pts = as_points(points)
    idx = np.flatnonzero(height_band(pts, plane, min_height, max_height))
    mask = np.zeros(len(pts), dtype=bool)
    mask[idx] = over_hull(pts[idx], plane, table_hull(plane, table_points))
    return mask
