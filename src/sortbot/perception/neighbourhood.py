"""The neighbourhood covariance of a point, for numba kernels: the points of a cloud within a
radius of it and their scatter about a centre, conditioned for :mod:`~sortbot.perception.linalg`'s
closed-form eigen-decomposition. Normals, ISS and the SHOT frame differ only in the centre and
the weights, after PCL:

- ``ABOUT_MEAN``: about the neighbours' mean, unweighted (``NormalEstimation``);
- ``ABOUT_POINT``: about the point itself, unweighted (``ISSKeypoint3D``);
- ``WEIGHTED``: about the point itself, each neighbour weighted by ``radius - distance``
  (``SHOTLocalReferenceFrameEstimation``; the division by the sum of weights is left out, as
  it changes no eigenvector).

A kernel makes one :func:`workspace` per thread and calls :func:`neighbourhood_covariance` per
point; CSHOT, which needs only the neighbours, takes :func:`neighbour_buffers`.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points
from sortbot.perception.grid import Cells, radius_neighbors
from sortbot.perception.kernels import kernel
from sortbot.perception.linalg import scaled_copy, scatter3

ABOUT_MEAN = 0
ABOUT_POINT = 1
WEIGHTED = 2

Floats = npt.NDArray[np.float64]
#: Per-thread buffers: neighbour indices, their squared distances, their weights (``WEIGHTED``),
#: the centre, and the scaled scatter (3, 3).
Workspace = tuple[Index, Floats, Floats, Floats, Floats]


@kernel
def neighbour_buffers(n: int) -> tuple[Index, Floats]:
    """Room for the indices and squared distances of up to ``n`` neighbours
    (:func:`~sortbot.perception.grid.radius_neighbors`)."""
    return np.empty(n, dtype=np.int64), np.empty(n, dtype=np.float64)


@kernel
def workspace(n: int) -> Workspace:
    """The buffers :func:`neighbourhood_covariance` writes, for a cloud of ``n`` points."""
    idx, d2 = neighbour_buffers(n)
    return idx, d2, np.empty(n), np.empty(3), np.empty((3, 3))


@kernel
def neighbourhood_covariance(
    q: Floats,
    pts: Points,
    cells: Cells,
    radius: float,
    centre: int,
    min_count: int,
    ws: Workspace,
) -> tuple[int, float]:
    """The ``m`` points of ``pts`` within ``radius`` of ``q`` (``ws``: indices, squared
    distances and, for ``WEIGHTED``, weights, each ``[:m]``) and, when ``m >= min_count``,
    their scatter about ``centre`` (one of ``ABOUT_MEAN``, ``ABOUT_POINT``, ``WEIGHTED``)
    divided by its largest entry, in ``ws[4]``. Returns ``(m, scale)``: the scatter is
    ``ws[4] * scale``; scale 0.0 when there are fewer than ``min_count`` neighbours."""
    m = radius_neighbors(q, pts, cells, radius, ws[0], ws[1])
    if m < min_count:
        return m, 0.0
    return m, found_covariance(q, pts, m, radius, centre, ws)


@kernel
def found_covariance(
    q: Floats, pts: Points, m: int, radius: float, centre: int, ws: Workspace
) -> float:
    """:func:`neighbourhood_covariance` of neighbours already found: the ``m`` in ``ws``'s
    indices and squared distances (a search that needs the same neighbours for more, CSHOT,
    finds them once). Returns the scale."""
    idx, d2, w, c, cov = ws
    if centre == ABOUT_MEAN:
        cx = cy = cz = 0.0
        for k in range(m):
            p = idx[k]
            cx += pts[p, 0]
            cy += pts[p, 1]
            cz += pts[p, 2]
        c[0], c[1], c[2] = cx / m, cy / m, cz / m
    else:
        c[0], c[1], c[2] = q[0], q[1], q[2]
    if centre == WEIGHTED:
        for k in range(m):
            w[k] = radius - math.sqrt(d2[k])
        scatter3(pts, idx, m, c, w[:m], cov)
    else:
        scatter3(pts, idx, m, c, w[:0], cov)
    return scaled_copy(cov, cov)
