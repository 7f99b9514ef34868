"""Intrinsic Shape Signatures keypoints with PCL's semantics (``ISSKeypoint3D``).

For each point, the scatter matrix of its neighbours within the salient radius about the point
itself (not their mean); it is salient when λ2/λ1 < γ21 and λ3/λ2 < γ32 (λ1 ≥ λ2 ≥ λ3) and it has
at least ``min_neighbors``; a keypoint is a salient point whose λ3 is the largest within the
non-maxima radius (which must also hold ``min_neighbors`` points). No border estimation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points, as_points, positive
from sortbot.perception.grid import CHUNKS, Cells, search_grid
from sortbot.perception.kernels import kernel, prange
from sortbot.perception.linalg import eigvals3
from sortbot.perception.neighbourhood import (
    ABOUT_POINT,
    block_buffers,
    block_covariance,
    block_within,
    cell_at,
    gather_block,
)


@dataclass(frozen=True)
class ISSParams:
    salient_radius: float
    non_max_radius: float
    gamma_21: float = 0.975
    gamma_32: float = 0.975
    min_neighbors: int = 5

    @classmethod
    def for_resolution(cls, resolution: float) -> ISSParams:
        """The usual choice: salient radius 6x and non-maxima radius 4x the cloud resolution."""
        return cls(6.0 * resolution, 4.0 * resolution)


@kernel
def _third_eigenvalues_range(
    pts: Points,
    cells: Cells,
    radius: float,
    g21: float,
    g32: float,
    min_n: int,
    lam3: npt.NDArray[np.float64],
    lo: int,
    hi: int,
) -> None:
    """λ3 of the salient points at positions ``lo:hi`` of the grid's order, cell by cell
    (:func:`~sortbot.perception.neighbourhood.gather_block`)."""
    order, starts = cells[3], cells[4]
    blk = block_buffers(pts.shape[0])
    sc = np.empty((3, 3))
    s = lo
    while s < hi:
        c = cell_at(starts, s)
        end = min(starts[c + 1], hi)
        nc = gather_block(pts, cells, c, radius, blk)
        for t in range(s, end):
            i = order[t]
            m = block_within(blk, nc, pts[i], radius)
            if m < min_n:
                continue
            scale = block_covariance(pts[i], blk, m, ABOUT_POINT, sc)
            e3, e2, e1 = eigvals3(sc)  # ascending: e3 smallest
            if e3 < 0 or e2 <= 0 or e1 <= 0:
                continue
            if e2 / e1 < g21 and e3 / e2 < g32:
                lam3[i] = e3 * scale
        s = end


@kernel(parallel=True)
def _third_eigenvalues(
    pts: Points,
    cells: Cells,
    radius: float,
    g21: float,
    g32: float,
    min_n: int,
) -> npt.NDArray[np.float64]:
    n = pts.shape[0]
    lam3 = np.zeros(n)
    chunks = min(CHUNKS, max(n, 1))
    for c in prange(chunks):  # on all cores: each chunk writes its own points
        lo, hi = c * n // chunks, (c + 1) * n // chunks
        _third_eigenvalues_range(pts, cells, radius, g21, g32, min_n, lam3, lo, hi)
    return lam3


@kernel
def _non_max_range(
    pts: Points,
    cells: Cells,
    radius: float,
    lam3: npt.NDArray[np.float64],
    min_n: int,
    keep: npt.NDArray[np.bool_],
    lo: int,
    hi: int,
) -> None:
    """Which salient points at positions ``lo:hi`` of the grid's order have the largest λ3
    within ``radius``, cell by cell (the candidates of a cell gathered only when it holds a
    salient point)."""
    order, starts = cells[3], cells[4]
    blk = block_buffers(pts.shape[0])
    idx, near = blk[0], blk[2]
    s = lo
    while s < hi:
        c = cell_at(starts, s)
        end = min(starts[c + 1], hi)
        nc = -1
        for t in range(s, end):
            i = order[t]
            if lam3[i] <= 0.0:
                continue
            if nc < 0:
                nc = gather_block(pts, cells, c, radius, blk)
            m = block_within(blk, nc, pts[i], radius)
            if m < min_n:
                continue
            is_max = True
            for k in range(m):
                if lam3[i] < lam3[idx[near[k]]]:
                    is_max = False
                    break
            keep[i] = is_max
        s = end


@kernel(parallel=True)
def _non_max(
    pts: Points,
    cells: Cells,
    radius: float,
    lam3: npt.NDArray[np.float64],
    min_n: int,
) -> npt.NDArray[np.bool_]:
    n = pts.shape[0]
    keep = np.zeros(n, dtype=np.bool_)
    chunks = min(CHUNKS, max(n, 1))
    for c in prange(chunks):  # on all cores: each chunk writes its own points
        lo, hi = c * n // chunks, (c + 1) * n // chunks
        _non_max_range(pts, cells, radius, lam3, min_n, keep, lo, hi)
    return keep


def iss_keypoints(points: npt.ArrayLike, params: ISSParams) -> Index:
    """Indices of the ISS keypoints of an (N, 3) cloud, ascending."""
    pts = as_points(points)
    r_sal = positive(params.salient_radius, "salient_radius")
    r_nm = positive(params.non_max_radius, "non_max_radius")
    if len(pts) == 0:
        return np.zeros(0, dtype=np.int64)
    g = search_grid(pts, max(r_sal, r_nm))
    args = (pts, g.cells)
    lam3 = _third_eigenvalues(*args, r_sal, params.gamma_21, params.gamma_32, params.min_neighbors)
    keep = _non_max(*args, r_nm, lam3, params.min_neighbors)
    return np.flatnonzero(keep).astype(np.int64)


def uniform_keypoints(points: npt.ArrayLike, spacing: float) -> Index:
    """One point per cube of side ``spacing``: the one nearest the cube's centroid.

    ISS alone finds only a handful of keypoints on a smooth fruit; eq. 6's set statistics need
    more, so descriptors are also computed on this uniform subsample.
    """
    pts = as_points(points)
    spacing = positive(spacing, "spacing")
    if len(pts) == 0:
        return np.zeros(0, dtype=np.int64)
    ijk = np.floor(pts / spacing).astype(np.int64)
    ijk -= ijk.min(axis=0)
    dims = ijk.max(axis=0) + 1
    key = (ijk[:, 0] * dims[1] + ijk[:, 1]) * dims[2] + ijk[:, 2]
    # one stable sort by cube: each cube a run, its points in index order (np.unique and a
    # lexsort by cube and distance sorted twice: ~1.7x slower, the same points)
    order = np.argsort(key, kind="stable")
    return np.sort(_nearest_centroids(pts, order, key[order]))


@kernel
def _nearest_centroids(pts: Points, order: Index, sk: Index) -> Index:
    """Of each run of equal ``sk`` (the cubes' keys, sorted stably: ``order``), the point
    nearest the run's centroid, the first of equals. The sums, the division and the distances
    are numpy's ``bincount``, ``/`` and ``linalg.norm`` of the same numbers in the same order
    (each cube's points added in index order from 0.0), so the points are the same."""
    n = order.shape[0]
    out = np.empty(n, dtype=np.int64)
    runs = 0
    lo = 0
    while lo < n:
        hi = lo + 1
        while hi < n and sk[hi] == sk[lo]:
            hi += 1
        sx, sy, sz = 0.0, 0.0, 0.0
        for t in range(lo, hi):
            p = order[t]
            sx += pts[p, 0]
            sy += pts[p, 1]
            sz += pts[p, 2]
        count = float(hi - lo)
        cx, cy, cz = sx / count, sy / count, sz / count
        best, at = np.inf, order[lo]
        for t in range(lo, hi):
            p = order[t]
            dx, dy, dz = pts[p, 0] - cx, pts[p, 1] - cy, pts[p, 2] - cz
            d = math.sqrt(dx * dx + dy * dy + dz * dz)
            if d < best:
                best, at = d, p
        out[runs] = at
        runs += 1
        lo = hi
    return out[:runs]
