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
    b = np.asarray(basis, dtype=np.float64)
    n = len(clusters)
    if n < 2:
        return clusters
    xy = [pts[c] @ b.T for c in clusters]
    centre = [p.mean(axis=0) for p in xy]
    span = [float(np.ptp(p, axis=0).max()) for p in xy]
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if max(span[i], span[j]) >= max_size:
                continue
            if np.linalg.norm(centre[i] - centre[j]) < 0.5 * min(span[i], span[j]):
                parent[find(j)] = find(i)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    out = [np.sort(np.concatenate([clusters[k] for k in g])) for g in groups.values()]
    out.sort(key=len, reverse=True)
    return out


@numba.njit(cache=True, nogil=True)
def _convex_components(
    pts: Points,
    nrm: Points,
    origin: npt.NDArray[np.float64],
    cell: float,
    dims: Index,
    order: Index,
    starts: Index,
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
        m = radius_neighbors(pts[i], pts, origin, cell, dims, order, starts, tol, idx, d2)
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
            ri, rj = _find(parent, i), _find(parent, j)
            if ri != rj:
                parent[rj] = ri
    for i in range(n):
        parent[i] = _find(parent, i)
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
    roots = _convex_components(
        pts, nrm, g.origin, g.cell, g.dims, g.order, g.starts, tolerance, concavity
    )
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
        centres = np.stack([np.median(lab[labels == k], axis=0) for k in (0, 1)])
    if np.linalg.norm(centres[0] - centres[1]) < min_delta_e:
        return None
    return labels
