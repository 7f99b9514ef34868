"""A uniform grid over a point set for fixed-radius neighbour search inside numba kernels.

Points are bucketed by cell (CSR layout: ``order`` sorted by cell, ``starts`` offsets); a radius
query visits the cells within the radius. With the cell about the search radius this is the
fastest search for the dense, small clouds of a table scene (and it runs inside ``@njit``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points, as_points, positive
from sortbot.perception.kernels import kernel

MAX_CELLS = 4_000_000
#: Cells a third of the search radius: a query visits 7^3 small cells instead of 3^3 big ones,
#: about half the volume, so half the candidate points (measured: features 12% faster).
CELLS_PER_RADIUS = 3
#: Parallel kernels split their loop over points into this many chunks (load balance).
CHUNKS = 16
#: :attr:`Grid.gaps` counts a cell's distance to the nearest non-empty one up to this many cells
#: (a larger distance reads as this one: a lower bound is all :func:`nearest_within` needs).
GAP_CAP = 16


#: What a numba kernel needs of a grid besides its points: (origin, cell, dims, order, starts).
Cells = tuple[npt.NDArray[np.float64], float, Index, Index, Index]


@dataclass(frozen=True, eq=False)
class Grid:
    points: Points
    origin: npt.NDArray[np.float64]
    cell: float
    dims: Index  # (3,) cells per axis
    order: Index  # point indices sorted by cell
    starts: Index  # (ncells + 1,) CSR offsets into ``order``

    @property
    def cells(self) -> Cells:
        return (self.origin, self.cell, self.dims, self.order, self.starts)

    @functools.cached_property
    def gaps(self) -> npt.NDArray[np.uint8]:
        """Per cell (linear index, as ``starts``), the Chebyshev distance in cells to the
        nearest cell holding a point, capped at ``GAP_CAP``: the rings of
        :func:`nearest_within` nearer than that are empty (computed once per grid)."""
        return cell_gaps(self.dims, self.starts)

    @functools.cached_property
    def ordered(self) -> Points:
        """``points`` in cell order (row s is ``points[order[s]]``): what
        :func:`nearest_within` scans, one cell's points side by side in memory rather than
        read through ``order`` (its answers index this array)."""
        return np.ascontiguousarray(self.points[self.order])


def cell_gaps(dims: Index, starts: Index) -> npt.NDArray[np.uint8]:
    """:attr:`Grid.gaps` of a grid of ``dims`` cells with CSR offsets ``starts``: grown from
    the non-empty cells one ring (a 3x3x3 dilation, axis by axis) at a time.

    >>> cell_gaps(np.array([1, 1, 4]), np.array([0, 1, 1, 1, 1])).tolist()
    [0, 1, 2, 3]
    """
    near = (np.diff(starts) > 0).reshape(tuple(int(d) for d in dims))
    gaps = np.full(near.shape, GAP_CAP, dtype=np.uint8)
    gaps[near] = 0
    for ring in range(1, GAP_CAP):
        if near.all():
            break
        grown = near.copy()
        for axis in range(3):
            ahead = [slice(None)] * 3
            behind = [slice(None)] * 3
            ahead[axis], behind[axis] = slice(1, None), slice(None, -1)
            step = grown.copy()
            step[tuple(ahead)] |= grown[tuple(behind)]
            step[tuple(behind)] |= grown[tuple(ahead)]
            grown = step
        gaps[grown & ~near] = ring
        near = grown
    return gaps.ravel()


def search_grid(points: npt.ArrayLike, radius: float) -> Grid:
    """The grid for fixed-radius queries of ``radius`` over ``points``."""
    return build_grid(points, positive(radius, "radius") / CELLS_PER_RADIUS)


def build_grid(points: npt.ArrayLike, cell: float) -> Grid:
    """Bucket ``points`` (N, 3) into cubic cells of side ``cell`` (enlarged if too many)."""
    pts = as_points(points)
    cell = positive(cell, "cell")
    lo = pts.min(axis=0) if len(pts) else np.zeros(3)
    hi = pts.max(axis=0) if len(pts) else np.zeros(3)
    span = hi - lo
    while np.prod(np.floor(span / cell) + 1) > MAX_CELLS:
        cell *= 1.5
    dims = (np.floor(span / cell) + 1).astype(np.int64)
    ijk = np.minimum(((pts - lo) / cell).astype(np.int64), dims - 1)
    lin = (ijk[:, 0] * dims[1] + ijk[:, 1]) * dims[2] + ijk[:, 2]
    order = np.argsort(lin, kind="stable").astype(np.int64)
    counts = np.bincount(lin, minlength=int(np.prod(dims)))
    starts = np.zeros(len(counts) + 1, dtype=np.int64)
    np.cumsum(counts, out=starts[1:])
    return Grid(pts, lo, float(cell), dims, order, starts)


#: A hair (m) by which the searches lower their distance bounds, so that a point on a
#: cell's border (binned to either side by rounding) is never passed over.
HAIR = 1e-9


@kernel
def _gap(x: float, origin: float, cell: float, own: int, other: int) -> float:
    """Along one axis, how far coordinate ``x`` (in cell ``own``) is from cell ``other``, less
    ``HAIR``: a lower bound on the distance to any point binned there."""
    if other < own:
        g = x - (origin + (other + 1) * cell)
    elif other > own:
        g = origin + other * cell - x
    else:
        return 0.0
    return max(g - HAIR, 0.0)


@kernel
def radius_neighbors(
    q: npt.NDArray[np.float64],
    pts: Points,
    cells: Cells,
    radius: float,
    out_idx: Index,
    out_d2: npt.NDArray[np.float64],
) -> int:
    """Indices and squared distances of points within ``radius`` of ``q`` (``d2 <= r2``).

    Writes at most ``len(out_idx)`` of them (the rest are dropped) and returns the count. Of
    the cube of cells around q only the ball's are scanned: a column of cells whose box is
    farther than ``radius`` from q is skipped, and of the others the cells along z that the
    ball reaches (the same points, in the same order, as scanning the whole cube).
    """
    origin, cell, dims, order, starts = cells
    r2 = radius * radius
    reach = math.ceil(radius / cell)
    ci = math.floor((q[0] - origin[0]) / cell)
    cj = math.floor((q[1] - origin[1]) / cell)
    ck = math.floor((q[2] - origin[2]) / cell)
    n = 0
    cap = out_idx.shape[0]
    for i in range(max(ci - reach, 0), min(ci + reach, dims[0] - 1) + 1):
        gx = _gap(q[0], origin[0], cell, ci, i)
        if gx * gx > r2:
            continue
        for j in range(max(cj - reach, 0), min(cj + reach, dims[1] - 1) + 1):
            gy = _gap(q[1], origin[1], cell, cj, j)
            g2 = gx * gx + gy * gy
            if g2 > r2:
                continue
            base = (i * dims[1] + j) * dims[2]
            dz = math.sqrt(r2 - g2) + HAIR
            k0 = max(ck - reach, 0, math.floor((q[2] - dz - origin[2]) / cell))
            k1 = min(ck + reach, dims[2] - 1, math.floor((q[2] + dz - origin[2]) / cell))
            if k0 > k1:
                continue
            for s in range(starts[base + k0], starts[base + k1 + 1]):
                p = order[s]
                dx = pts[p, 0] - q[0]
                dy = pts[p, 1] - q[1]
                dz_ = pts[p, 2] - q[2]
                d2 = dx * dx + dy * dy + dz_ * dz_
                if d2 <= r2 and n < cap:
                    out_idx[n] = p
                    out_d2[n] = d2
                    n += 1
    return n


@kernel
def count_neighbors(
    pts: Points,
    cells: Cells,
    queries: Points,
    radius: float,
) -> Index:
    """Number of points within ``radius`` of each query (itself included if it is a point)."""
    out = np.zeros(queries.shape[0], dtype=np.int64)
    idx = np.empty(pts.shape[0], dtype=np.int64)
    d2 = np.empty(pts.shape[0], dtype=np.float64)
    for k in range(queries.shape[0]):
        out[k] = radius_neighbors(queries[k], pts, cells, radius, idx, d2)
    return out


def neighbor_counts(grid: Grid, queries: npt.ArrayLike, radius: float) -> Index:
    """Points of ``grid`` within ``radius`` of each query (N, 3)."""
    q = as_points(queries, "queries")
    return count_neighbors(grid.points, grid.cells, q, radius)


@kernel
def _scan(
    q: npt.NDArray[np.float64],
    pts: Points,
    lo: int,
    hi: int,
    best: int,
    best_d2: float,
) -> tuple[int, float]:
    for s in range(lo, hi):
        dx = pts[s, 0] - q[0]
        dy = pts[s, 1] - q[1]
        dz = pts[s, 2] - q[2]
        d2 = dx * dx + dy * dy + dz * dz
        if d2 <= best_d2:
            best, best_d2 = s, d2
    return best, best_d2


@kernel
def nearest_within(
    q: npt.NDArray[np.float64],
    pts: Points,
    cells: Cells,
    gaps: npt.NDArray[np.uint8],
    radius: float,
) -> tuple[int, float]:
    """The point nearest ``q`` within ``radius`` and its squared distance; (-1, inf) if none.
    ``pts`` is the grid's :attr:`Grid.ordered` (its points in cell order), and so is the index
    returned: a row of it.

    Cells are visited in rings of growing Chebyshev distance around q's cell; every point of
    ring r + 1 is farther than r cells plus q's distance to the nearest face of its own cell,
    so the search stops once the best is nearer than that. The rings nearer than ``gaps``
    (:attr:`Grid.gaps`) of q's cell (or of the grid cell nearest it, when q is outside) hold no
    point and are skipped; when even the first ring that may hold one is farther than
    ``radius``, nothing is (a query far from the model returns at once instead of visiting
    every cell within the radius). Within a ring, a column of cells (and the part of it) that
    lies farther from q than the best so far is not scanned: none of its points could replace
    the best, so the answer is the full scan's, ties included (the last of equals scanned).
    """
    origin, cell, dims, _, starts = cells
    best, best_d2 = -1, radius * radius
    reach = math.ceil(radius / cell)
    ci = math.floor((q[0] - origin[0]) / cell)
    cj = math.floor((q[1] - origin[1]) / cell)
    ck = math.floor((q[2] - origin[2]) / cell)
    i0 = min(max(ci, 0), dims[0] - 1)
    j0 = min(max(cj, 0), dims[1] - 1)
    k0_ = min(max(ck, 0), dims[2] - 1)
    first = int(gaps[(i0 * dims[1] + j0) * dims[2] + k0_])
    if (first - 1) * cell > radius:
        return -1, math.inf
    fx = q[0] - (origin[0] + ci * cell)  # q within its own cell
    fy = q[1] - (origin[1] + cj * cell)
    fz = q[2] - (origin[2] + ck * cell)
    face = max(min(fx, cell - fx, fy, cell - fy, fz, cell - fz) - HAIR, 0.0)
    for r in range(first, reach + 1):
        for i in range(max(ci - r, 0), min(ci + r, dims[0] - 1) + 1):
            gx = _gap(q[0], origin[0], cell, ci, i)
            if gx * gx > best_d2:
                continue
            for j in range(max(cj - r, 0), min(cj + r, dims[1] - 1) + 1):
                gy = _gap(q[1], origin[1], cell, cj, j)
                g2 = gx * gx + gy * gy
                if g2 > best_d2:
                    continue
                base = (i * dims[1] + j) * dims[2]
                if abs(i - ci) == r or abs(j - cj) == r:  # a face of the ring: all of k near q
                    dz = math.sqrt(best_d2 - g2) + HAIR
                    k0 = max(ck - r, 0, math.floor((q[2] - dz - origin[2]) / cell))
                    k1 = min(ck + r, dims[2] - 1, math.floor((q[2] + dz - origin[2]) / cell))
                    if k0 <= k1:
                        best, best_d2 = _scan(
                            q, pts, starts[base + k0], starts[base + k1 + 1], best, best_d2
                        )
                else:  # inside the ring's x-y square: only its two k layers
                    for k in (ck - r, ck + r):
                        if 0 <= k < dims[2]:
                            gz = _gap(q[2], origin[2], cell, ck, k)
                            if g2 + gz * gz <= best_d2:
                                best, best_d2 = _scan(
                                    q,
                                    pts,
                                    starts[base + k],
                                    starts[base + k + 1],
                                    best,
                                    best_d2,
                                )
        if best >= 0 and best_d2 <= (r * cell + face) ** 2:
            break
    if best < 0:
        return -1, math.inf
    return best, best_d2
