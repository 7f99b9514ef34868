"""Dominant-plane (table) removal: RANSAC, then a least-squares refit on the inliers.

The plane is ``n . p + d = 0`` with ``n`` a unit normal turned towards the camera (the origin),
so a point's signed distance is its height above the table.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.spatial import ConvexHull, QhullError

from sortbot.perception.arrays import Mask, Points, as_points, positive
from sortbot.perception.errors import PerceptionError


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
    c = pts.mean(axis=0)
    cov = np.cov(pts, rowvar=False)
    n = np.linalg.eigh(cov)[1][:, 0]
    d = -float(n @ c)
    if d < 0:  # the origin (camera) must be on the positive side: n . 0 + d > 0
        n, d = -n, -d
    return Plane((float(n[0]), float(n[1]), float(n[2])), d)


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
    counts = (np.abs(sub @ normals.T + ds) < threshold).sum(axis=0)
    best = int(np.argmax(counts))
    plane = Plane(tuple(float(v) for v in normals[best]), float(ds[best]))  # type: ignore[arg-type]
    inliers = np.abs(plane.heights(pts)) < threshold
    for _ in range(2):  # least-squares refinement on the whole cloud's inliers
        if inliers.sum() < 3:
            break
        plane = fit_plane_lsq(pts[inliers])
        inliers = np.abs(plane.heights(pts)) < threshold
    return plane, inliers


def hull_2d(xy: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """Convex hull (counter-clockwise vertices) of 2-D points; fewer than 3 points: as given."""
    p = np.asarray(xy, dtype=np.float64)
    if len(p) < 3:
        return p
    try:
        hull = ConvexHull(p)
    except QhullError:  # all points on a line
        return p[:0]
    out: npt.NDArray[np.float64] = p[hull.vertices]  # counter-clockwise in 2-D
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


def plane_basis(plane: Plane) -> Points:
    """Two unit vectors spanning the plane (rows), for 2-D coordinates on the table."""
    n = np.array(plane.normal)
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(n, a)
    u /= np.linalg.norm(u)
    return np.stack([u, np.cross(n, u)])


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
    h = plane.heights(pts)
    band = (h > min_height) & (h < max_height)
    basis = plane_basis(plane)
    table = as_points(table_points, "table_points")
    if len(table) > 5000:  # the hull needs only a sample of the table
        table = table[np.linspace(0, len(table) - 1, 5000).astype(np.int64)]
    hull = hull_2d(table @ basis.T)
    mask = np.zeros(len(pts), dtype=bool)
    idx = np.flatnonzero(band)
    mask[idx] = inside_hull(pts[idx] @ basis.T, hull)
    return mask
