"""Surface normals as PCL's ``NormalEstimation``: PCA of the neighbours within a radius
(mean-centred covariance, smallest eigenvector), turned towards the viewpoint."""

from __future__ import annotations

import numba
import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points, as_points, positive
from sortbot.perception.grid import CHUNKS, Cells, radius_neighbors, search_grid
from sortbot.perception.linalg import eigvals3, eigvec3, scaled_copy, scatter3


@numba.njit(cache=True, nogil=True)
def _normals_range(
    pts: Points,
    cells: Cells,
    radius: float,
    vp: npt.NDArray[np.float64],
    out: Points,
    lo: int,
    hi: int,
) -> None:
    n = pts.shape[0]
    idx = np.empty(n, dtype=np.int64)
    d2 = np.empty(n, dtype=np.float64)
    cov = np.empty((3, 3))
    sc = np.empty((3, 3))
    v = np.empty(3)
    mean = np.empty(3)
    unweighted = np.empty(0)
    for i in range(lo, hi):
        m = radius_neighbors(pts[i], pts, cells, radius, idx, d2)
        if m < 3:
            continue
        cx = cy = cz = 0.0
        for k in range(m):
            p = idx[k]
            cx += pts[p, 0]
            cy += pts[p, 1]
            cz += pts[p, 2]
        mean[0], mean[1], mean[2] = cx / m, cy / m, cz / m
        scatter3(pts, idx, m, mean, unweighted, cov)  # about the neighbours' mean
        scaled_copy(cov, sc)
        e1, _, _ = eigvals3(sc)
        if not eigvec3(sc, e1, v):
            continue
        # flipNormalTowardsViewpoint
        if v[0] * (vp[0] - pts[i, 0]) + v[1] * (vp[1] - pts[i, 1]) + v[2] * (vp[2] - pts[i, 2]) < 0:
            v[:] = -v
        out[i, 0], out[i, 1], out[i, 2] = v[0], v[1], v[2]


@numba.njit(cache=True, nogil=True, parallel=True)
def _normals(
    pts: Points,
    cells: Cells,
    radius: float,
    vp: npt.NDArray[np.float64],
) -> Points:
    n = pts.shape[0]
    out = np.full((n, 3), np.nan)
    chunks = min(CHUNKS, max(n, 1))
    for c in numba.prange(chunks):  # on all cores: each chunk writes its own rows
        lo, hi = c * n // chunks, (c + 1) * n // chunks
        _normals_range(pts, cells, radius, vp, out, lo, hi)
    return out


def estimate_normals(
    points: npt.ArrayLike, radius: float, viewpoint: npt.ArrayLike = (0.0, 0.0, 0.0)
) -> Points:
    """(N, 3) unit normals (NaN where fewer than 3 neighbours), facing ``viewpoint``."""
    pts = as_points(points)
    radius = positive(radius, "radius")
    g = search_grid(pts, radius)
    vp = np.asarray(viewpoint, dtype=np.float64).reshape(3)
    return _normals(pts, g.cells, radius, vp)
