"""Euclidean clustering (PCL's ``EuclideanClusterExtraction``) by union-find on a grid.

Two points are in one cluster when a chain of points less than ``tolerance`` apart joins them;
clusters with fewer than ``min_size`` or more than ``max_size`` points are dropped, as in PCL.
"""

from __future__ import annotations

import numba
import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points, as_colors, as_points, positive
from sortbot.perception.grid import build_grid, radius_neighbors
from sortbot.perception.shot import rgb_to_lab


@numba.njit(cache=True, nogil=True)
def _find(parent: Index, i: int) -> int:
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@numba.njit(cache=True, nogil=True)
def _components(
    pts: Points,
    origin: npt.NDArray[np.float64],
    cell: float,
    dims: Index,
    order: Index,
    starts: Index,
    tol: float,
    lab: npt.NDArray[np.float32],
    color_tol: float,
) -> Index:
    n = pts.shape[0]
    parent = np.arange(n)
    idx = np.empty(n, dtype=np.int64)
    d2 = np.empty(n, dtype=np.float64)
    for i in range(n):
        m = radius_neighbors(pts[i], pts, origin, cell, dims, order, starts, tol, idx, d2)
        ri = _find(parent, i)
        for k in range(m):
            j = idx[k]
            if j > i:
                if color_tol > 0:  # CSHOT's colour distance (normalised CIELab L1)
                    dl = abs(lab[i, 0] - lab[j, 0])
                    dab = abs(lab[i, 1] - lab[j, 1]) + abs(lab[i, 2] - lab[j, 2])
                    if (dl + dab / 2.0) / 3.0 > color_tol:
                        continue
                rj = _find(parent, j)
                if rj != ri:
                    parent[rj] = ri
    for i in range(n):
        parent[i] = _find(parent, i)
    return parent


def euclidean_clusters(
    points: npt.ArrayLike,
    tolerance: float,
    min_size: int = 1,
    max_size: int = 10**9,
    colors: npt.ArrayLike | None = None,
    color_tolerance: float = 0.0,
) -> list[Index]:
    """Clusters as arrays of point indices, largest first.

    With ``colors`` and ``color_tolerance`` > 0, neighbours join only when their colours are
    that close (PCL's conditional Euclidean clustering): touching objects of different colours
    come apart.
    """
    pts = as_points(points)
    tolerance = positive(tolerance, "tolerance")
    if len(pts) == 0:
        return []
    g = build_grid(pts, tolerance)
    if colors is not None and color_tolerance > 0:
        lab = rgb_to_lab(as_colors(colors, len(pts)))
    else:
        lab, color_tolerance = np.zeros((len(pts), 3), np.float32), 0.0
    roots = _components(
        pts, g.origin, g.cell, g.dims, g.order, g.starts, tolerance, lab, color_tolerance
    )
    order = np.argsort(roots, kind="stable")
    bounds = np.flatnonzero(np.diff(roots[order])) + 1
    groups = [grp for grp in np.split(order, bounds) if min_size <= len(grp) <= max_size]
    groups.sort(key=len, reverse=True)
    return groups
