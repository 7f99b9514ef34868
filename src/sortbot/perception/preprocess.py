"""Preprocessing (Fig. 9): pass-through filter, voxel grid, outlier removal.

Semantics follow PCL's ``PassThrough``, ``VoxelGrid`` (centroid of each occupied voxel, colour
averaged) and ``StatisticalOutlierRemoval`` / ``RadiusOutlierRemoval``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy.spatial import cKDTree

from sortbot.perception.arrays import Colors, Mask, Points, as_colors, as_points, positive
from sortbot.perception.errors import PerceptionError
from sortbot.perception.grid import build_grid, neighbor_counts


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
    """One point per occupied voxel of side ``leaf``: the centroid (and mean colour)."""
    pts = as_points(points)
    leaf = positive(leaf, "leaf")
    if len(pts) == 0:
        return pts, None if colors is None else np.zeros((0, 3), np.uint8)
    ijk = np.floor(pts / leaf).astype(np.int64)
    ijk -= ijk.min(axis=0)
    dims = ijk.max(axis=0) + 1
    key = (ijk[:, 0] * dims[1] + ijk[:, 1]) * dims[2] + ijk[:, 2]
    _, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    out = np.stack([np.bincount(inverse, pts[:, k]) for k in range(3)], axis=1) / counts[:, None]
    if colors is None:
        return out, None
    col = as_colors(colors, len(pts)).astype(np.float64)
    mean = np.stack([np.bincount(inverse, col[:, k]) for k in range(3)], axis=1) / counts[:, None]
    return out, np.clip(np.rint(mean), 0, 255).astype(np.uint8)


def statistical_outliers(points: npt.ArrayLike, k: int = 20, std_mul: float = 1.0) -> Mask:
    """Mask of inliers: mean distance to the ``k`` nearest is within mean + std_mul * std."""
    pts = as_points(points)
    if len(pts) <= k:
        return np.ones(len(pts), dtype=bool)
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
