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

    @functools.cached_property
    def listed(self) -> tuple[npt.NDArray[np.int32], npt.NDArray[np.int32]]:
        """Per cell near a point, the rows of :attr:`ordered` that can be nearest somewhere
        in it (CSR: ``heads``, ``rows``; :func:`cell_candidates`), which
        :func:`nearest_listed` scans instead of searching ring by ring (computed once)."""
        return cell_candidates(self.ordered, self.cells, self.gaps)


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
    order, starts = _bucket(pts, lo, float(cell), dims)
    return Grid(pts, lo, float(cell), dims, order, starts)


@kernel
def _bucket(
    pts: Points, lo: npt.NDArray[np.float64], cell: float, dims: Index
) -> tuple[Index, Index]:
    """The points' indices sorted by cell, in index order within a cell (a stable sort of
    their linear cell indices, by counting: linear in the points and cells), and the CSR
    offsets of each cell's run."""
    n = pts.shape[0]
    lin = np.empty(n, dtype=np.int64)
    starts = np.zeros(dims[0] * dims[1] * dims[2] + 1, dtype=np.int64)
    for i in range(n):
        key = 0
        for a in range(3):
            key = key * dims[a] + min(int((pts[i, a] - lo[a]) / cell), dims[a] - 1)
        lin[i] = key
        starts[key + 1] += 1
    for c in range(1, starts.shape[0]):
        starts[c] += starts[c - 1]
    fill = starts[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        order[fill[lin[i]]] = i
        fill[lin[i]] += 1
    return order, starts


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
    the cube of cells around q a column of cells (along z) whose box is farther than
    ``radius`` from q is skipped, and each other column is scanned over the cube's height:
    trimming it to the cells the ball reaches (a square root and two divisions a column)
    cost more than the points it saved on a table scene's surfaces (normals 1.7x faster
    without). The points found and their order are those of scanning the whole cube.

    With room for every point (``len(out_idx) >= len(pts)``, as every caller here gives) each
    candidate is written and the count moves on only when it is within the radius: no branch
    on the distance, whose outcome a surface's candidates make a coin toss (the searches of
    normals, ISS and CSHOT ~30 % faster, the same neighbours in the same order).
    """
    origin, cell, dims, order, starts = cells
    r2 = radius * radius
    reach = math.ceil(radius / cell)
    ci = math.floor((q[0] - origin[0]) / cell)
    cj = math.floor((q[1] - origin[1]) / cell)
    ck = math.floor((q[2] - origin[2]) / cell)
    n = 0
    cap = out_idx.shape[0]
    k0 = max(ck - reach, 0)
    k1 = min(ck + reach, dims[2] - 1)
    if k0 > k1:
        return 0
    roomy = cap >= pts.shape[0]  # each point is scanned once: n < cap at every write
    for i in range(max(ci - reach, 0), min(ci + reach, dims[0] - 1) + 1):
        gx = _gap(q[0], origin[0], cell, ci, i)
        if gx * gx > r2:
            continue
        for j in range(max(cj - reach, 0), min(cj + reach, dims[1] - 1) + 1):
            gy = _gap(q[1], origin[1], cell, cj, j)
            if gx * gx + gy * gy > r2:
                continue
            base = (i * dims[1] + j) * dims[2]
            if roomy:
                for s in range(starts[base + k0], starts[base + k1 + 1]):
                    p = order[s]
                    dx = pts[p, 0] - q[0]
                    dy = pts[p, 1] - q[1]
                    dz_ = pts[p, 2] - q[2]
                    d2 = dx * dx + dy * dy + dz_ * dz_
                    out_idx[n] = p
                    out_d2[n] = d2
                    n += d2 <= r2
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
    every cell within the radius). Within a ring, a column of cells that lies farther from q
    than the best so far is not scanned: none of its points could replace the best, so the
    answer is the full scan's, ties included (the last of equals scanned). A face column is
    scanned over the ring's whole height (trimming it to the cells nearer than the best, a
    square root and two divisions a column, cost more than it saved: queries 1.5 cm off a
    model ~15 % slower with it).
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
                if abs(i - ci) == r or abs(j - cj) == r:  # a face of the ring: all its k
                    k0 = max(ck - r, 0)
                    k1 = min(ck + r, dims[2] - 1)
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


#: Cells nearer a point than this many cells (:attr:`Grid.gaps`) keep a list of the points that
#: can be nearest anywhere in them (:attr:`Grid.listed`); a query elsewhere (far from the
#: model, or outside its grid) is answered by the ring search. 7 reaches as far as the pose's
#: start search asks (2 cm, twice the pose threshold, on a model's 3 mm cells): with 2 a third
#: of its queries, the scene points 6 mm-2 cm off a start's model, went to the ring search,
#: four fifths of its time (the starts ranked ~2x faster, the lists ~30 % more rows).
LISTED_GAP = 7
#: How much nearer (m^2, in squared distance) a point must be than another all over a cell for
#: the other to be left off its list: far above the rounding of either distance.
DOMINANCE = 1e-15


@kernel
def cell_candidates(
    pts: Points, cells: Cells, gaps: npt.NDArray[np.uint8]
) -> tuple[npt.NDArray[np.int32], npt.NDArray[np.int32]]:
    """:attr:`Grid.listed` of a grid (``pts`` its :attr:`Grid.ordered`): per cell (linear
    index) the rows of the points that can be nearest some point of the cell, in CSR layout
    (``heads``, ``rows``); cells farther than ``LISTED_GAP`` cells from any point list none.

    The cell's box is widened by ``HAIR``. Of the points, the one whose farthest distance from
    the box is least bounds the nearest distance from anywhere in it (``U``); a point nearer
    the box than ``U`` nowhere is never nearest there. Of those left, a point is dropped when
    an earlier one (by farthest distance) is nearer than it all over the box, by
    ``DOMINANCE``: where two points are equally near is a plane, so that holds when it holds
    at the box's corner that favours the dropped point most. Nearer-than is transitive, so
    what is dropped is never nearest (nor tied) anywhere in the box: the nearest point of a
    query in the box is always on its list.
    """
    origin, cell, dims, _, starts = cells
    ny, nz = dims[1], dims[2]
    ncell = dims[0] * ny * nz
    heads = np.zeros(ncell + 1, dtype=np.int32)
    rows = np.empty(max(64, 4 * pts.shape[0]), dtype=np.int32)
    m = pts.shape[0]
    idx = np.empty(m, dtype=np.int64)
    far2 = np.empty(m)
    kept = np.empty(m, dtype=np.int64)
    lo = np.empty(3)
    hi = np.empty(3)
    n = 0
    for c in range(ncell):
        heads[c] = n
        g = int(gaps[c])
        if g > LISTED_GAP:
            continue
        ci, cj, ck = c // (ny * nz), (c // nz) % ny, c % nz
        own = (ci, cj, ck)
        for a in range(3):
            lo[a] = origin[a] + own[a] * cell - HAIR
            hi[a] = origin[a] + (own[a] + 1) * cell + HAIR
        # U: the least farthest distance, over the points in the cells within g of this one
        # (one holds a point); then every point whose box-distance is within U
        bound = math.inf
        for pass_ in range(2):
            reach = g if pass_ == 0 else int(math.sqrt(bound) / cell) + 2
            count = 0
            for i in range(max(ci - reach, 0), min(ci + reach, dims[0] - 1) + 1):
                for j in range(max(cj - reach, 0), min(cj + reach, ny - 1) + 1):
                    base = (i * ny + j) * nz
                    k0 = max(ck - reach, 0)
                    k1 = min(ck + reach, nz - 1)
                    for s in range(starts[base + k0], starts[base + k1 + 1]):
                        near2, away2 = 0.0, 0.0
                        for a in range(3):
                            x = pts[s, a]
                            gap = max(lo[a] - x, x - hi[a], 0.0)
                            span = max(x - lo[a], hi[a] - x)
                            near2 += gap * gap
                            away2 += span * span
                        if pass_ == 0:
                            bound = min(bound, away2)
                        elif near2 <= bound * (1.0 + 1e-9) + 1e-18:
                            idx[count] = s
                            far2[count] = away2
                            count += 1
        order = np.argsort(far2[:count], kind="mergesort")
        nk = 0
        for o in range(count):
            p = idx[order[o]]
            dropped = False
            for t in range(nk):
                r = kept[t]
                # min over the box of |q - p|^2 - |q - r|^2 = 2 q.(r - p) + |p|^2 - |r|^2
                low = 0.0
                for a in range(3):
                    w = pts[r, a] - pts[p, a]
                    low += 2.0 * min(lo[a] * w, hi[a] * w)
                    low += pts[p, a] * pts[p, a] - pts[r, a] * pts[r, a]
                if low > DOMINANCE:
                    dropped = True
                    break
            if not dropped:
                kept[nk] = p
                nk += 1
        if n + nk > rows.shape[0]:
            grown = np.empty(2 * rows.shape[0] + nk, dtype=np.int32)
            grown[:n] = rows[:n]
            rows = grown
        sel = np.sort(kept[:nk])
        for t in range(nk):
            rows[n + t] = sel[t]
        n += nk
    heads[ncell] = n
    return heads, rows[:n].copy()


@kernel
def listed_cell(
    qx: float, qy: float, qz: float, origin: npt.NDArray[np.float64], cell: float, dims: Index
) -> int:
    """The linear index of the grid cell holding (qx, qy, qz), -1 outside the grid."""
    ci = math.floor((qx - origin[0]) / cell)
    cj = math.floor((qy - origin[1]) / cell)
    ck = math.floor((qz - origin[2]) / cell)
    if 0 <= ci < dims[0] and 0 <= cj < dims[1] and 0 <= ck < dims[2]:
        return int((ci * dims[1] + cj) * dims[2] + ck)
    return -1


@kernel
def nearest_listed(
    pts: Points,
    rows: npt.NDArray[np.int32],
    a: int,
    b: int,
    qx: float,
    qy: float,
    qz: float,
    r2: float,
) -> tuple[int, float]:
    """Of the listed rows ``rows[a:b]`` of ``pts``, the one nearest (qx, qy, qz) within
    squared distance ``r2`` (ties to the last listed) and its squared distance; (-1, inf) if
    none. A leaf (it calls nothing), so the compiled loops that call it once per query pay
    no reference counting of its arrays: the per-query search loops (``pose._nearest``,
    ``pose._best_start``) unpack the grid once and call this and :func:`listed_cell` (and
    :func:`nearest_within` where the cell lists nothing), where calling one kernel with the
    grid's eight arrays per query spent as long counting references to them as searching
    (3x slower on queries near the model)."""
    best, best_d2 = -1, r2
    for s in range(a, b):
        p = rows[s]
        dx = pts[p, 0] - qx
        dy = pts[p, 1] - qy
        dz = pts[p, 2] - qz
        d2 = dx * dx + dy * dy + dz * dz
        if d2 <= best_d2:
            best, best_d2 = p, d2
    if best < 0:
        return -1, math.inf
    return best, best_d2
