"""SHOT local reference frames with PCL's semantics (``SHOTLocalReferenceFrameEstimation``).

The covariance of the neighbours within ``radius`` about the keypoint (not their mean), each
weighted by ``radius - distance`` and divided by the sum of weights; x is the eigenvector of
the largest eigenvalue, z of the smallest, each turned to where most neighbours lie (ties: the
five neighbours around the median distance decide), and y = z × x. Fewer than 5 neighbours
(the keypoint itself not counted): NaN.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points, as_points, positive
from sortbot.perception.grid import CHUNKS, Cells, Grid, search_grid
from sortbot.perception.kernels import kernel, prange
from sortbot.perception.linalg import eigvals3, eigvec3
from sortbot.perception.neighbourhood import (
    WEIGHTED,
    Workspace,
    neighbourhood_covariance,
    workspace,
)

Frames = npt.NDArray[np.float64]  # (K, 3, 3): rows x, y, z axes


@kernel
def _disambiguate(
    vij: Points, dist: npt.NDArray[np.float64], m: int, v: npt.NDArray[np.float64]
) -> None:
    plus = 0
    for k in range(m):
        if vij[k, 0] * v[0] + vij[k, 1] * v[1] + vij[k, 2] * v[2] >= 0:
            plus += 1
    plus = 2 * plus - m
    if plus == 0:  # a tie: the five neighbours around the median distance vote
        by_dist = np.argsort(dist[:m])
        med = m // 2
        plus = 0
        for i in range(-2, 3):
            r = by_dist[med - i]
            if vij[r, 0] * v[0] + vij[r, 1] * v[1] + vij[r, 2] * v[2] > 0:
                plus += 1
        if plus < 3:
            v[:] = -v
    elif plus < 0:
        v[:] = -v


@kernel
def _frames_range(
    pts: Points,
    cells: Cells,
    kps: Points,
    radius: float,
    out: Frames,
    lo: int,
    hi: int,
) -> None:
    n = pts.shape[0]
    ws = workspace(n)
    fb = frame_buffers(n)
    for k in range(lo, hi):
        m, _ = neighbourhood_covariance(kps[k], pts, cells, radius, WEIGHTED, 5, ws)
        if m >= 5:  # fewer than 5 besides the keypoint either: NaN
            frame_of(kps[k], pts, m, ws, fb, out[k])


#: :func:`frame_of`'s buffers: the neighbours' offsets and squared distances, x and z.
FrameBuffers = tuple[
    Points, npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]
]


@kernel
def frame_buffers(n: int) -> FrameBuffers:
    """Room for :func:`frame_of`'s work, for a cloud of ``n`` points."""
    return np.empty((n, 3)), np.empty(n), np.empty(3), np.empty(3)


@kernel
def frame_of(
    c: npt.NDArray[np.float64],
    pts: Points,
    m: int,
    ws: Workspace,
    fb: FrameBuffers,
    out: npt.NDArray[np.float64],
) -> None:
    """The frame at ``c`` from its ``m`` >= 5 neighbours and their ``WEIGHTED`` scatter in
    ``ws`` (:func:`~sortbot.perception.neighbourhood.neighbourhood_covariance`) into ``out``
    (3, 3), left as it is (NaN) when there is none."""
    idx, d2, w, _, sc = ws
    vij, dist, x, z = fb
    wsum = 0.0
    valid = 0
    for t in range(m):
        p = idx[t]
        dx, dy, dz = pts[p, 0] - c[0], pts[p, 1] - c[1], pts[p, 2] - c[2]
        if dx == 0.0 and dy == 0.0 and dz == 0.0:
            continue  # the keypoint itself (it adds nothing to the scatter either)
        vij[valid, 0], vij[valid, 1], vij[valid, 2] = dx, dy, dz
        dist[valid] = d2[t]
        wsum += w[t]
        valid += 1
    if valid < 5 or wsum <= 0.0:
        return
    e_min, _, e_max = eigvals3(sc)
    if not (eigvec3(sc, e_max, x) and eigvec3(sc, e_min, z)):
        return
    dot = x[0] * z[0] + x[1] * z[1] + x[2] * z[2]
    x -= dot * z
    x /= math.sqrt(x[0] ** 2 + x[1] ** 2 + x[2] ** 2)
    _disambiguate(vij, dist, valid, x)
    _disambiguate(vij, dist, valid, z)
    out[0] = x
    out[2] = z
    out[1, 0] = z[1] * x[2] - z[2] * x[1]
    out[1, 1] = z[2] * x[0] - z[0] * x[2]
    out[1, 2] = z[0] * x[1] - z[1] * x[0]


@kernel(parallel=True)
def _frames(
    pts: Points,
    cells: Cells,
    kps: Points,
    radius: float,
) -> Frames:
    n = kps.shape[0]
    out = np.full((n, 3, 3), np.nan)
    chunks = min(CHUNKS, max(n, 1))
    for c in prange(chunks):  # on all cores: each chunk writes its own keypoints
        lo, hi = c * n // chunks, (c + 1) * n // chunks
        _frames_range(pts, cells, kps, radius, out, lo, hi)
    return out


def shot_frames(
    points: npt.ArrayLike, keypoints: npt.ArrayLike, radius: float, grid: Grid | None = None
) -> Frames:
    """(K, 3, 3) frames (rows: x, y, z axes) at each keypoint (K, 3) over the cloud (N, 3).
    ``grid``: the cloud's :func:`~sortbot.perception.grid.search_grid` for ``radius``, when the
    caller has it (CSHOT searches the same neighbourhoods)."""
    pts = as_points(points)
    kps = as_points(keypoints, "keypoints")
    radius = positive(radius, "radius")
    if len(pts) == 0:
        return np.full((len(kps), 3, 3), np.nan)
    g = search_grid(pts, radius) if grid is None else grid
    return _frames(pts, g.cells, kps, radius)
