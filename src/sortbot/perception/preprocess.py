"""Preprocessing (Fig. 9): pass-through filter, voxel grid, outlier removal.

Semantics follow PCL's ``PassThrough``, ``VoxelGrid`` (centroid of each occupied voxel, colour
averaged) and ``StatisticalOutlierRemoval`` / ``RadiusOutlierRemoval``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Colors, Index, Mask, Points, as_colors, as_points, positive
from sortbot.perception.errors import PerceptionError
from sortbot.perception.grid import build_grid, neighbor_counts
from sortbot.perception.kernels import kernel


def pass_through(points: npt.ArrayLike, axis: int = 2, low: float = 0.3, high: float = 3.0) -> Mask:
    """Mask of finite points whose coordinate ``axis`` lies in [low, high] (NaN rows: False)."""
    pts = as_points(points, finite=False)
    if axis not in (0, 1, 2) or not low < high:
        raise PerceptionError(f"pass_through: bad axis {axis} or range [{low}, {high}]")
    finite = np.isfinite(pts).all(axis=1)
    with np.errstate(invalid="ignore"):
        mask: Mask = finite & (pts[:, axis] >= low) & (pts[:, axis] <= high)
    return mask


def voxel_grid(
    points: npt.ArrayLike, colors: npt.ArrayLike | None, leaf: float
) -> tuple[Points, Colors | None]:
    """One point per occupied voxel of side ``leaf``: the centroid (and mean colour).

    The voxels come sorted by their (x, y, z) indices.
    """
    pts = as_points(points)
    leaf = positive(leaf, "leaf")
    if len(pts) == 0:
        return pts, None if colors is None else np.zeros((0, 3), np.uint8)
    key, cells = _voxel_keys(pts, leaf)
    if cells >= 2.0**62:  # as PCL, which refuses when its integer indices would overflow
        raise PerceptionError(f"voxel grid: leaf {leaf} is too small for the cloud's extent")
    n = len(pts)
    if cells < 2**62 // n:  # a stable sort at quicksort's speed: unique keys
        order = np.argsort(key * n + np.arange(n)) % n
    else:
        order = np.argsort(key, kind="stable")
    col = None if colors is None else as_colors(colors, len(pts))
    out, mean = _voxel_means(pts, col, key, order)
    if col is None:
        return out, None
    return out, np.clip(np.rint(mean), 0, 255).astype(np.uint8)


@kernel
def _voxel_keys(pts: Points, leaf: float) -> tuple[Index, float]:
    """Each point's voxel, (i * ny + j) * nz + k of its indices from the lowest; the count."""
    n = pts.shape[0]
    ijk = np.empty((n, 3), dtype=np.int64)
    lo = np.full(3, np.iinfo(np.int64).max)
    hi = np.full(3, np.iinfo(np.int64).min)
    for p in range(n):
        for a in range(3):
            v = np.int64(np.floor(pts[p, a] / leaf))
            ijk[p, a] = v
            lo[a] = min(lo[a], v)
            hi[a] = max(hi[a], v)
    ny, nz = hi[1] - lo[1] + 1, hi[2] - lo[2] + 1
    key = np.empty(n, dtype=np.int64)
    for p in range(n):
        key[p] = ((ijk[p, 0] - lo[0]) * ny + ijk[p, 1] - lo[1]) * nz + ijk[p, 2] - lo[2]
    return key, float(hi[0] - lo[0] + 1) * float(ny) * float(nz)


@kernel
def _voxel_means(
    pts: Points, col: Colors | None, key: Index, order: Index
) -> tuple[Points, npt.NDArray[np.float64]]:
    n = order.shape[0]
    out = np.empty((n, 3))
    mean = np.empty((n if col is not None else 0, 3))
    m = 0
    s = 0
    while s < n:
        x = y = z = r = g = b = 0.0
        e = s
        while e < n and key[order[e]] == key[order[s]]:
            p = order[e]
            x += pts[p, 0]
            y += pts[p, 1]
            z += pts[p, 2]
            if col is not None:
                r += col[p, 0]
                g += col[p, 1]
                b += col[p, 2]
            e += 1
        c = e - s
        out[m, 0], out[m, 1], out[m, 2] = x / c, y / c, z / c
        if col is not None:
            mean[m, 0], mean[m, 1], mean[m, 2] = r / c, g / c, b / c
        m += 1
        s = e
    return out[:m], mean[:m]


def statistical_outliers(points: npt.ArrayLike, k: int = 20, std_mul: float = 1.0) -> Mask:
    """Mask of inliers: mean distance to the ``k`` nearest is within mean + std_mul * std."""
    pts = as_points(points)
    if len(pts) <= k:
        return np.ones(len(pts), dtype=bool)
    from scipy.spatial import cKDTree  # here: scipy.spatial takes ~0.2 s to import

    d, _ = cKDTree(pts).query(pts, k=k + 1)
    mean_d = d[:, 1:].mean(axis=1)
    limit = mean_d.mean() + std_mul * mean_d.std()
    mask: Mask = mean_d <= limit
    return mask


def radius_outliers(points: npt.ArrayLike, radius: float, min_neighbors: int) -> Mask:
    """Mask of points with at least ``min_neighbors`` others within ``radius``."""
    pts = as_points(points)
    if len(pts) == 0:
        return np.zeros(0, dtype=bool)
    counts = neighbor_counts(build_grid(pts, radius), pts, positive(radius, "radius"))
    mask: Mask = counts - 1 >= min_neighbors
    return mask
