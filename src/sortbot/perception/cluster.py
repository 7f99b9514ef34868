"""Euclidean clustering (PCL's ``EuclideanClusterExtraction``) by union-find on a grid.

Two points are in one cluster when a chain of points less than ``tolerance`` apart joins them;
clusters with fewer than ``min_size`` or more than ``max_size`` points are dropped, as in PCL.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points, as_colors, as_points, median_rows, positive
from sortbot.perception.grid import Cells, build_grid, radius_neighbors
from sortbot.perception.kernels import kernel
from sortbot.perception.shot import rgb_to_lab
from sortbot.perception.unionfind import find, sets_joined_by, union


@kernel
def _cell_keys(pts: Points, cell: float) -> tuple[Index, Index]:
    """Linear cell index of each point (cells of side ``cell`` or, if there would be too many
    for int64 keys, a multiple of it) and the grid's dims."""
    n = pts.shape[0]
    lo = np.empty(3)
    hi = np.empty(3)
    for a in range(3):
        lo[a] = pts[:, a].min()
        hi[a] = pts[:, a].max()
    dims = np.empty(3, dtype=np.int64)
    while True:
        cells = 1.0
        for a in range(3):
            cells *= np.floor((hi[a] - lo[a]) / cell) + 1
        if cells <= 2.0**62:
            break
        cell *= 2.0
    for a in range(3):
        dims[a] = int((hi[a] - lo[a]) / cell) + 1
    keys = np.empty(n, dtype=np.int64)
    for p in range(n):
        i = min(int((pts[p, 0] - lo[0]) / cell), dims[0] - 1)
        j = min(int((pts[p, 1] - lo[1]) / cell), dims[1] - 1)
        k = min(int((pts[p, 2] - lo[2]) / cell), dims[2] - 1)
        keys[p] = (i * dims[1] + j) * dims[2] + k
    return keys, dims


@kernel
def _components(
    pts: Points,
    cell_keys: Index,
    dims: Index,
    order: Index,
    tol: float,
    colors_lab: npt.NDArray[np.float32],
    color_tol: float,
) -> Index:
    """Union-find over the pairs closer than ``tol`` (and alike in colour) of the points taken
    in cell order (``order`` sorts ``cell_keys``; cells of side >= ``tol``). Each cell meets its
    own points and the 13 cells after it, so every pair is tested once. Each point's component
    is named by its smallest index."""
    n = pts.shape[0]
    xyz = np.empty((n, 3))  # in cell order: neighbours are near in memory
    lab = np.empty((n, 3), dtype=np.float32)
    keys = np.empty(n, dtype=np.int64)
    for a in range(n):
        keys[a] = cell_keys[order[a]]
        for c in range(3):
            xyz[a, c] = pts[order[a], c]
            lab[a, c] = colors_lab[order[a], c]
    parent = np.arange(n)
    r2 = tol * tol
    ctol = np.float32(3.0 * color_tol)  # CSHOT's (dL + (da + db) / 2) / 3 <= color_tol
    ny, nz = dims[1], dims[2]
    # The 13 cells after cell (i, j, k) in key order: (i, j, k + 1), and z = k - 1..k + 1 (one
    # run of keys) in each of the columns (i, j + 1), (i + 1, j - 1), (i + 1, j), (i + 1, j + 1).
    col_di = np.array([0, 1, 1, 1])
    col_dj = np.array([1, -1, 0, 1])
    ptr = np.zeros(4, dtype=np.int64)  # per column: its first point not before the run
    s = 0
    while s < n:
        key = keys[s]
        e = s
        while e < n and keys[e] == key:
            e += 1
        i, j, k = key // (ny * nz), (key // nz) % ny, key % nz
        for c in range(5):
            if c == 0:  # the cell's own points, then the cell above it in z
                lo, hi = s, e
                if k + 1 < nz:
                    while hi < n and keys[hi] == key + 1:
                        hi += 1
            else:
                ii, jj = i + col_di[c - 1], j + col_dj[c - 1]
                if ii >= dims[0] or jj < 0 or jj >= ny:
                    continue
                base = (ii * ny + jj) * nz + k
                first = base - 1 if k > 0 else base
                last = base + 1 if k + 1 < nz else base
                lo = ptr[c - 1]
                while lo < n and keys[lo] < first:  # the runs only move forward
                    lo += 1
                ptr[c - 1] = lo
                hi = lo
                while hi < n and keys[hi] <= last:
                    hi += 1
            for q in range(lo, hi):
                pq = parent[q]
                for a in range(s, min(e, q)):  # q's own cell: only the points before it
                    if parent[a] == pq:  # one component already (an ancestor is for good)
                        continue
                    dx = xyz[a, 0] - xyz[q, 0]
                    dy = xyz[a, 1] - xyz[q, 1]
                    dz = xyz[a, 2] - xyz[q, 2]
                    if dx * dx + dy * dy + dz * dz > r2:
                        continue
                    if ctol > 0:
                        dl = abs(lab[a, 0] - lab[q, 0])
                        dab = abs(lab[a, 1] - lab[q, 1]) + abs(lab[a, 2] - lab[q, 2])
                        if dl + np.float32(0.5) * dab > ctol:
                            continue
                    union(parent, a, q)
                    pq = parent[q]
        s = e
    first = np.full(n, n, dtype=np.int64)
    for a in range(n):
        r = find(parent, a)
        parent[a] = r
        first[r] = min(first[r], order[a])
    out = np.empty(n, dtype=np.int64)
    for a in range(n):
        out[order[a]] = first[parent[a]]
    return out


def _cluster_roots(
    pts: Points, tolerance: float, lab: npt.NDArray[np.float32], color_tolerance: float
) -> Index:
    """Each point's component, named by its smallest index."""
    keys, dims = _cell_keys(pts, tolerance)
    return _components(pts, keys, dims, np.argsort(keys), tolerance, lab, color_tolerance)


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
    if colors is not None and color_tolerance > 0:
        lab = rgb_to_lab(as_colors(colors, len(pts)))
    else:
        lab, color_tolerance = np.zeros((len(pts), 3), np.float32), 0.0
    roots = _cluster_roots(pts, tolerance, lab, color_tolerance)
    sizes = np.bincount(roots, minlength=len(pts))
    sel = np.flatnonzero(((sizes >= min_size) & (sizes <= max_size))[roots])  # kept, ascending
    order = sel[np.argsort(roots[sel], kind="stable")]
    bounds = np.flatnonzero(np.diff(roots[order])) + 1
    groups = np.split(order, bounds) if len(order) else []
    groups.sort(key=len, reverse=True)  # ties: the one with the first point first
    return groups


def merge_stacked(
    points: npt.ArrayLike,
    clusters: list[Index],
    basis: npt.ArrayLike,
    max_size: float = 0.2,
) -> list[Index]:
    """Join clusters that lie one above the other on the table: parts of one object.

    Seen from above, an object can come apart (a pear's neck hidden between its bulb and top);
    nothing on a table stands on something else that small, so two clusters whose footprint
    centres (on the plane spanned by the two rows of ``basis``) are closer than half the
    smaller footprint are one object. Containers (``max_size`` and above) are never joined:
    what lies in a basket is not the basket.
    """
    pts = as_points(points)
    b = np.ascontiguousarray(basis, dtype=np.float64)
    n = len(clusters)
    if n < 2:
        return clusters
    starts = np.zeros(n + 1, dtype=np.int64)
    np.cumsum([len(c) for c in clusters], out=starts[1:])
    centre, sizes = _footprints(pts, np.concatenate(clusters).astype(np.int64), starts, b)
    apart = np.linalg.norm(centre[:, None] - centre[None], axis=2).tolist()
    span = sizes.tolist()
    joined = [
        (i, j)
        for i in range(n)
        for j in range(i + 1, n)
        if max(span[i], span[j]) < max_size and apart[i][j] < 0.5 * min(span[i], span[j])
    ]
    out = [np.sort(np.concatenate([clusters[k] for k in g])) for g in sets_joined_by(n, joined)]
    out.sort(key=len, reverse=True)
    return out


@kernel
def _footprints(
    pts: Points, idx: Index, starts: Index, basis: Points
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Each cluster's footprint on the plane of ``basis``: its centre and its larger side."""
    m = starts.shape[0] - 1
    centre = np.full((m, 2), np.nan)
    span = np.zeros(m)
    for c in range(m):
        sx = sy = 0.0
        x0 = y0 = np.inf
        x1 = y1 = -np.inf
        for t in range(starts[c], starts[c + 1]):
            p = idx[t]
            x = pts[p, 0] * basis[0, 0] + pts[p, 1] * basis[0, 1] + pts[p, 2] * basis[0, 2]
            y = pts[p, 0] * basis[1, 0] + pts[p, 1] * basis[1, 1] + pts[p, 2] * basis[1, 2]
            sx += x
            sy += y
            x0, x1, y0, y1 = min(x0, x), max(x1, x), min(y0, y), max(y1, y)
        k = starts[c + 1] - starts[c]
        if k > 0:
            centre[c, 0], centre[c, 1] = sx / k, sy / k
            span[c] = max(x1 - x0, y1 - y0)
    return centre, span


@kernel
def _convex_components(
    pts: Points,
    nrm: Points,
    cells: Cells,
    tol: float,
    concavity: float,
) -> Index:
    n = pts.shape[0]
    parent = np.arange(n)
    idx = np.empty(n, dtype=np.int64)
    d2 = np.empty(n, dtype=np.float64)
    for i in range(n):
        if not np.isfinite(nrm[i, 0]):
            continue
        m = radius_neighbors(pts[i], pts, cells, tol, idx, d2)
        for k in range(m):
            j = idx[k]
            if j <= i or not np.isfinite(nrm[j, 0]) or d2[k] == 0.0:
                continue
            # (n_i - n_j) . (p_i - p_j) < 0: the normals turn towards each other (a crease)
            dot = 0.0
            for a in range(3):
                dot += (nrm[i, a] - nrm[j, a]) * (pts[i, a] - pts[j, a])
            if dot < -concavity * np.sqrt(d2[k]):
                continue
            union(parent, i, j)
    for i in range(n):
        parent[i] = find(parent, i)
    return parent


def convex_segments(
    points: npt.ArrayLike,
    normals: npt.ArrayLike,
    tolerance: float,
    concavity: float = 0.2,
    min_size: int = 1,
) -> list[Index]:
    """Split a cluster at concave creases (where touching objects meet), largest part first.

    Neighbours closer than ``tolerance`` stay joined unless their normals converge by more
    than ``concavity`` (radians, about) per unit of distance: the locally convex connectivity
    of LCCP (Stein et al. 2014) on points. Points without a normal stay alone.
    """
    pts = as_points(points)
    nrm = as_points(normals, "normals", finite=False)
    if nrm.shape != pts.shape:
        raise ValueError(f"normals shape {nrm.shape} != points shape {pts.shape}")
    if len(pts) == 0:
        return []
    g = build_grid(pts, positive(tolerance, "tolerance"))
    roots = _convex_components(pts, nrm, g.cells, tolerance, concavity)
    order = np.argsort(roots, kind="stable")
    bounds = np.flatnonzero(np.diff(roots[order])) + 1
    groups = [grp for grp in np.split(order, bounds) if len(grp) >= min_size]
    groups.sort(key=len, reverse=True)
    return groups


def color_split(
    colors: npt.ArrayLike, min_delta_e: float = 5.0, iterations: int = 10
) -> npt.NDArray[np.int64] | None:
    """Two-means split of a cluster by CIELab colour: a label (0/1) per point, or None when
    the two means are closer than ``min_delta_e`` (one colour, nothing to split)."""
    lab = rgb_to_lab(as_colors(colors, len(np.asarray(colors)))).astype(np.float64)
    lab *= np.array([100.0, 120.0, 120.0])
    if len(lab) < 2:
        return None
    # start from the two points farthest apart along the main colour axis
    centred = lab - lab.mean(axis=0)
    axis = np.linalg.svd(centred, full_matrices=False)[2][0]
    proj = centred @ axis
    centres = np.stack([lab[int(np.argmin(proj))], lab[int(np.argmax(proj))]])
    labels = np.zeros(len(lab), dtype=np.int64)
    for _ in range(iterations):
        d = np.linalg.norm(lab[:, None, :] - centres[None], axis=2)
        labels = np.argmin(d, axis=1).astype(np.int64)
        if labels.min() == labels.max():
            return None
        centres = np.stack([median_rows(lab[labels == k]) for k in (0, 1)])
    if np.linalg.norm(centres[0] - centres[1]) < min_delta_e:
        return None
    return labels
