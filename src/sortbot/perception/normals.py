"""Surface normals as PCL's ``NormalEstimation``: PCA of the neighbours within a radius
(mean-centred covariance, smallest eigenvector), turned towards the viewpoint."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points, as_points, positive
from sortbot.perception.grid import CHUNKS, Cells, search_grid
from sortbot.perception.kernels import kernel, prange
from sortbot.perception.linalg import eigvals3, eigvec3
from sortbot.perception.neighbourhood import (
    ABOUT_MEAN,
    block_buffers,
    block_covariance,
    block_within,
    cell_at,
    gather_block,
)


@kernel
def _normals_range(
    pts: Points,
    cells: Cells,
    radius: float,
    vp: npt.NDArray[np.float64],
    out: Points,
    lo: int,
    hi: int,
) -> None:
    """The normals of the points at positions ``lo:hi`` of the grid's order, cell by cell
    (:func:`~sortbot.perception.neighbourhood.gather_block`)."""
    order, starts = cells[3], cells[4]
    blk = block_buffers(pts.shape[0])
    sc = np.empty((3, 3))
    v = np.empty(3)
    s = lo
    while s < hi:
        c = cell_at(starts, s)
        end = min(starts[c + 1], hi)
        nc = gather_block(pts, cells, c, radius, blk)
        for t in range(s, end):
            i = order[t]
            m = block_within(blk, nc, pts[i], radius)
            if m < 3:
                continue
            block_covariance(pts[i], blk, m, ABOUT_MEAN, sc)
            e1, _, _ = eigvals3(sc)
            if not eigvec3(sc, e1, v):
                continue
            # flipNormalTowardsViewpoint
            if (
                v[0] * (vp[0] - pts[i, 0]) + v[1] * (vp[1] - pts[i, 1]) + v[2] * (vp[2] - pts[i, 2])
                < 0
            ):
                v[:] = -v
            out[i, 0], out[i, 1], out[i, 2] = v[0], v[1], v[2]
        s = end


@kernel(parallel=True)
def _normals(
    pts: Points,
    cells: Cells,
    radius: float,
    vp: npt.NDArray[np.float64],
) -> Points:
    n = pts.shape[0]
    out = np.full((n, 3), np.nan)
    chunks = min(CHUNKS, max(n, 1))
    for c in prange(chunks):  # on all cores: each chunk writes its own points' rows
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
