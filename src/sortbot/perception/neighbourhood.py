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

A kernel that asks for every point of a cloud (normals, ISS) goes through the points cell by
cell instead (:func:`cell_at`): the points of the cells around a cell (:func:`gather_block`)
are the candidates of each point in it, copied side by side once, and each point keeps those
within the radius (:func:`block_within`), in :func:`~sortbot.perception.grid.radius_neighbors`'
order, so :func:`block_covariance` sums what :func:`found_covariance` sums, in the same order,
to the last bit (the normals of a frame's clouds ~1.7x faster: the search visited the same
columns of cells for each point of a cell, reading the points through the grid's order).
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


#: :func:`gather_block`'s buffers: the candidates' indices into the cloud, their coordinates
#: (3, n: one row an axis, side by side for :func:`block_within`'s loop), and the positions
#: among them of a point's neighbours (:func:`block_within`).
Block = tuple[Index, Floats, Index]


@kernel
def block_buffers(n: int) -> Block:
    """Room for the candidates of any cell of a cloud of ``n`` points (each point is one)."""
    return np.empty(n, dtype=np.int64), np.empty((3, n)), np.empty(n, dtype=np.int64)


@kernel
def cell_at(starts: Index, s: int) -> int:
    """The cell (linear index) whose run of the grid's ``order`` holds position ``s``."""
    return int(np.searchsorted(starts, s, side="right")) - 1


@kernel
def gather_block(pts: Points, cells: Cells, c: int, radius: float, blk: Block) -> int:
    """The candidates of the points of cell ``c`` (linear index) for neighbours within
    ``radius``: the points of the cells within ``ceil(radius / cell)`` cells of it, in the
    order :func:`~sortbot.perception.grid.radius_neighbors` scans them (column by column of
    cells along z, each column's points in the grid's order), into ``blk``; returns how many.
    The columns that search skips for a point of the cell hold none of its neighbours, so
    keeping those of the candidates within the radius gives its neighbours in its order."""
    _, cell, dims, order, starts = cells
    idx, xyz, _ = blk
    reach = math.ceil(radius / cell)
    ny, nz = dims[1], dims[2]
    ci, cj, ck = c // (ny * nz), (c // nz) % ny, c % nz
    k0 = max(ck - reach, 0)
    k1 = min(ck + reach, nz - 1)
    n = 0
    for i in range(max(ci - reach, 0), min(ci + reach, dims[0] - 1) + 1):
        for j in range(max(cj - reach, 0), min(cj + reach, ny - 1) + 1):
            base = (i * ny + j) * nz
            for s in range(starts[base + k0], starts[base + k1 + 1]):
                p = order[s]
                idx[n] = p
                xyz[0, n], xyz[1, n], xyz[2, n] = pts[p, 0], pts[p, 1], pts[p, 2]
                n += 1
    return n


@kernel
def block_within(blk: Block, nc: int, q: Floats, radius: float) -> int:
    """Of the ``nc`` candidates in ``blk``, the positions of those within ``radius`` of ``q``
    (``d2 <= r2``, as :func:`~sortbot.perception.grid.radius_neighbors`), into ``blk[2]``;
    returns how many. Each position is written and the count moves on only when it is within
    (no branch on the distance)."""
    _, xyz, near = blk
    r2 = radius * radius
    qx, qy, qz = q[0], q[1], q[2]
    m = 0
    for t in range(nc):
        dx = xyz[0, t] - qx
        dy = xyz[1, t] - qy
        dz = xyz[2, t] - qz
        near[m] = t
        m += dx * dx + dy * dy + dz * dz <= r2
    return m


@kernel
def block_covariance(q: Floats, blk: Block, m: int, centre: int, cov: Floats) -> float:
    """:func:`found_covariance` (``ABOUT_MEAN`` or ``ABOUT_POINT``) of the ``m`` neighbours
    :func:`block_within` found, the same sums in the same order: the scatter divided by its
    largest entry into ``cov`` (3, 3); returns the scale."""
    _, xyz, near = blk
    if centre == ABOUT_MEAN:
        sx = sy = sz = 0.0
        for k in range(m):
            t = near[k]
            sx += xyz[0, t]
            sy += xyz[1, t]
            sz += xyz[2, t]
        cx, cy, cz = sx / m, sy / m, sz / m
    else:
        cx, cy, cz = q[0], q[1], q[2]
    c00 = c01 = c02 = c11 = c12 = c22 = 0.0
    for k in range(m):
        t = near[k]
        dx, dy, dz = xyz[0, t] - cx, xyz[1, t] - cy, xyz[2, t] - cz
        c00 += dx * dx
        c01 += dx * dy
        c02 += dx * dz
        c11 += dy * dy
        c12 += dy * dz
        c22 += dz * dz
    cov[0, 0], cov[0, 1], cov[0, 2] = c00, c01, c02
    cov[1, 0], cov[1, 1], cov[1, 2] = c01, c11, c12
    cov[2, 0], cov[2, 1], cov[2, 2] = c02, c12, c22
    return scaled_copy(cov, cov)
