"""Pose by least-squares fitting of two point sets (eqs. 9-11; Arun, Huang and Blostein 1987),
with RANSAC over descriptor correspondences and an ICP refinement.

A pose maps model coordinates to scene (Kinect) coordinates: ``q = R p + t`` (eq. 9). The
model's origin is the object's reference point, so ``t`` is where the object is; composing
with the Kinect's own pose is eq. 11.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points, as_points
from sortbot.perception.errors import PerceptionError
from sortbot.perception.grid import (
    Cells,
    Grid,
    build_grid,
    listed_cell,
    nearest_listed,
    nearest_within,
)
from sortbot.perception.kernels import kernel
from sortbot.perception.linalg import det3, svd_small
from sortbot.perception.plane import Plane


@dataclass(frozen=True, eq=False)
class Pose:
    R: npt.NDArray[np.float64]
    t: npt.NDArray[np.float64]

    def apply(self, points: npt.ArrayLike) -> Points:
        out: Points = np.asarray(points, dtype=np.float64) @ self.R.T + self.t
        return out

    def matrix(self) -> npt.NDArray[np.float64]:
        m = np.eye(4)
        m[:3, :3], m[:3, 3] = self.R, self.t
        return m

    def compose(self, inner: Pose) -> Pose:
        """``self ∘ inner`` (eq. 11: M_K^Q = M_K^C · M_C^Q)."""
        return Pose(self.R @ inner.R, self.R @ inner.t + self.t)


def rigid_fit(model: npt.ArrayLike, scene: npt.ArrayLike) -> Pose:
    """R, t minimising sum ||R p_i + t - q_i||^2 (eq. 10), by SVD of the cross-covariance."""
    p = as_points(model, "model points")
    q = as_points(scene, "scene points")
    if p.shape != q.shape or len(p) < 3:
        raise PerceptionError(f"rigid_fit needs two equal sets of >= 3 points: {p.shape} {q.shape}")
    return _fit(p, q)


def _fit(p: Points, q: Points) -> Pose:
    cp, cq = p.mean(0), q.mean(0)
    h = (p - cp).T @ (q - cq)
    u, _, vt = np.linalg.svd(h)
    s = np.diag([1.0, 1.0, np.sign(np.linalg.det(vt.T @ u.T)) or 1.0])  # no reflection
    r = vt.T @ s @ u.T
    return Pose(r, cq - r @ cp)


@kernel
def _best_triple(
    p: Points,
    q: Points,
    pick: npt.NDArray[np.int64],
    threshold: float,
    inliers: npt.NDArray[np.bool_],
) -> int:
    """RANSAC's hypotheses: of the correspondence triples ``pick`` (rows of indices) that a
    rigid motion can map (their distances agree within 2 ``threshold``, not collinear), the
    one whose Arun fit (eq. 10) brings most correspondences within ``threshold`` (the first
    such); its inliers into ``inliers``, their count returned (-1: no triple qualifies)."""
    n = p.shape[0]
    best = -1
    h = np.empty((3, 3))
    r = np.empty((3, 3))
    here = np.empty(n, dtype=np.bool_)
    e1 = np.empty(3)
    e2 = np.empty(3)
    for b in range(pick.shape[0]):
        i0, i1, i2 = pick[b, 0], pick[b, 1], pick[b, 2]
        worst, shortest = 0.0, math.inf
        for u, v in ((i0, i1), (i0, i2), (i1, i2)):
            dp = math.sqrt(
                (p[u, 0] - p[v, 0]) ** 2 + (p[u, 1] - p[v, 1]) ** 2 + (p[u, 2] - p[v, 2]) ** 2
            )
            dq = math.sqrt(
                (q[u, 0] - q[v, 0]) ** 2 + (q[u, 1] - q[v, 1]) ** 2 + (q[u, 2] - q[v, 2]) ** 2
            )
            worst = max(worst, abs(dp - dq))
            shortest = min(shortest, dp)
        for a in range(3):
            e1[a] = p[i1, a] - p[i0, a]
            e2[a] = p[i2, a] - p[i0, a]
        cx = e1[1] * e2[2] - e1[2] * e2[1]
        cy = e1[2] * e2[0] - e1[0] * e2[2]
        cz = e1[0] * e2[1] - e1[1] * e2[0]
        area = math.sqrt(cx * cx + cy * cy + cz * cz)
        if not (worst <= 2 * threshold and area > 1e-6 and shortest > 0):
            continue
        cp = np.zeros(3)
        cq = np.zeros(3)
        for k in (i0, i1, i2):
            for a in range(3):
                cp[a] += p[k, a] / 3.0
                cq[a] += q[k, a] / 3.0
        h[:] = 0.0
        for k in (i0, i1, i2):
            for a in range(3):
                for c in range(3):
                    h[a, c] += (p[k, a] - cp[a]) * (q[k, c] - cq[c])
        u_, _, vt = svd_small(h)
        d = 1.0 if det3(u_) * det3(vt) >= 0 else -1.0
        for a in range(3):  # V diag(1, 1, d) U^T
            for c in range(3):
                r[a, c] = vt[0, a] * u_[c, 0] + vt[1, a] * u_[c, 1] + d * vt[2, a] * u_[c, 2]
        count = 0
        for k in range(n):
            if count + n - k <= best:
                break  # no more inliers than the best's, whatever the rest give
            dist2 = 0.0
            for a in range(3):
                m = r[a, 0] * (p[k, 0] - cp[0]) + r[a, 1] * (p[k, 1] - cp[1])
                m += r[a, 2] * (p[k, 2] - cp[2]) + cq[a] - q[k, a]
                dist2 += m * m
            here[k] = math.sqrt(dist2) < threshold
            if here[k]:
                count += 1
        if count > best:
            best = count
            inliers[:] = here
    return best


def ransac_pose(
    model_pts: npt.ArrayLike,
    scene_pts: npt.ArrayLike,
    threshold: float = 0.008,
    iterations: int = 500,
    seed: int = 0,
) -> tuple[Pose, npt.NDArray[np.bool_]]:
    """Robust pose from corresponding points (row i of each): the 3-point hypothesis with most
    inliers (all hypotheses at once, vectorised), refit by least squares on its inliers."""
    p = as_points(model_pts, "model points")
    q = as_points(scene_pts, "scene points")
    n = len(p)
    if n < 3 or q.shape != p.shape:
        raise PerceptionError(f"ransac_pose needs >= 3 correspondences, got {n}")
    rng = np.random.default_rng(seed)
    if n <= 64:  # three distinct ones a row: the ranks of its three smallest draws
        draws = rng.random((iterations, n))
        three = np.argpartition(draws, 2, axis=1)[:, :3]
        pick = np.take_along_axis(
            three, np.argsort(np.take_along_axis(draws, three, axis=1), axis=1), axis=1
        )
    else:
        pick = rng.integers(0, n, size=(iterations, 3))
    best_in = np.zeros(n, dtype=np.bool_)
    if _best_triple(p, q, pick.astype(np.int64), float(threshold), best_in) < 0:
        raise PerceptionError("no consistent pose among the correspondences")
    if best_in.sum() < 3:
        raise PerceptionError("no consistent pose among the correspondences")
    pose = rigid_fit(p[best_in], q[best_in])
    inliers = np.linalg.norm(pose.apply(p) - q, axis=1) < threshold
    if inliers.sum() >= 3:
        pose = rigid_fit(p[inliers], q[inliers])
    return pose, inliers


MODEL_CELL = 0.003  # m: the finest grid cell of a model cloud's nearest-point search


def model_grid(cloud: npt.ArrayLike) -> Grid:
    """The nearest-point search grid of a model cloud (built once per model and reused): cells
    of 3 mm, or 1/40 of the model's extent for big ones (a basket's grid stays small)."""
    m = as_points(cloud, "model cloud")
    extent = float(np.ptp(m, axis=0).max()) if len(m) else 0.0
    return build_grid(m, max(MODEL_CELL, extent / 40.0))


@kernel
def _nearest(
    m: Points,
    cells: Cells,
    gaps: npt.NDArray[np.uint8],
    heads: npt.NDArray[np.int32],
    rows: npt.NDArray[np.int32],
    scene: Points,
    rot: npt.NDArray[np.float64],
    t: npt.NDArray[np.float64],
    scale: float,
    radius: float,
    out_j: Index,
    out_d2: npt.NDArray[np.float64],
) -> None:
    """For each scene point, taken into model coordinates (R^T (q - t) / s), the nearest model
    point within ``radius`` (model units): its index (-1 if none) and squared distance. ``m``
    is the model grid's :attr:`~sortbot.perception.grid.Grid.ordered` points, which the
    indices are rows of."""
    origin, cell, dims, _, _ = cells  # once: per query only leaves are called (nearest_listed)
    r2 = radius * radius
    q = np.empty(3)
    for i in range(scene.shape[0]):
        dx, dy, dz = scene[i, 0] - t[0], scene[i, 1] - t[1], scene[i, 2] - t[2]
        for a in range(3):
            q[a] = (rot[0, a] * dx + rot[1, a] * dy + rot[2, a] * dz) / scale
        c = listed_cell(q[0], q[1], q[2], origin, cell, dims)
        if c >= 0 and heads[c + 1] > heads[c]:
            out_j[i], out_d2[i] = nearest_listed(
                m, rows, heads[c], heads[c + 1], q[0], q[1], q[2], r2
            )
        else:
            out_j[i], out_d2[i] = nearest_within(q, m, cells, gaps, radius)


@kernel
def _best_start(
    m: Points,
    cells: Cells,
    gaps: npt.NDArray[np.uint8],
    heads: npt.NDArray[np.int32],
    rows: npt.NDArray[np.int32],
    scene: Points,
    rots: npt.NDArray[np.float64],
    ts: npt.NDArray[np.float64],
    radius: float,
    out: npt.NDArray[np.float64],
) -> int:
    """Of the start poses (``rots[k]``, ``ts[k]``), the one whose posed model has most scene
    points within ``radius`` of it, then the smallest RMS distance of those (the first such):
    its index, and its fitness and RMS into ``out``. A pose is given up as soon as more of
    its points are unmatched than the best one so far has: it can no longer be the best, so
    the answer is that of scoring every pose in full (``residual``), at a fraction of it."""
    n = scene.shape[0]
    origin, cell, dims, _, _ = cells  # as in _nearest
    r2 = radius * radius
    q = np.empty(3)
    best, best_hits, best_rmse = -1, -1, math.inf
    for k in range(rots.shape[0]):
        rot, t = rots[k], ts[k]
        hits, misses, s2 = 0, 0, 0.0
        for i in range(n):
            dx, dy, dz = scene[i, 0] - t[0], scene[i, 1] - t[1], scene[i, 2] - t[2]
            for a in range(3):
                q[a] = rot[0, a] * dx + rot[1, a] * dy + rot[2, a] * dz
            c = listed_cell(q[0], q[1], q[2], origin, cell, dims)
            if c >= 0 and heads[c + 1] > heads[c]:
                j, d2 = nearest_listed(m, rows, heads[c], heads[c + 1], q[0], q[1], q[2], r2)
            else:
                j, d2 = nearest_within(q, m, cells, gaps, radius)
            if j >= 0:
                hits += 1
                s2 += d2
            else:
                misses += 1
                if misses > n - best_hits:
                    break  # fewer hits than the best's, whatever the rest give
        if misses > n - best_hits:
            continue
        rmse = math.sqrt(s2 / hits) if hits > 0 else math.inf
        if hits > best_hits or (hits == best_hits and rmse < best_rmse):
            best, best_hits, best_rmse = k, hits, rmse
    out[0] = best_hits / n if n > 0 else 0.0
    out[1] = best_rmse
    return best


def best_start(
    grid: Grid, scene_cloud: Points, poses: list[Pose], max_distance: float
) -> tuple[int, float, float]:
    """Of start ``poses`` of a model (its :func:`model_grid`), the one that explains most of
    the scene points (within ``max_distance``), then fits them closest (the first such): its
    index, fitness and RMS distance, as :func:`residual` of each would rank them; one kernel
    call for all of them."""
    s = as_points(scene_cloud, "scene cloud")
    if not poses:
        raise PerceptionError("best_start needs at least one pose")
    rots = np.ascontiguousarray([p.R for p in poses], dtype=np.float64)
    ts = np.ascontiguousarray([p.t for p in poses], dtype=np.float64)
    out = np.zeros(2)
    k = _best_start(
        grid.ordered, grid.cells, grid.gaps, *grid.listed, s, rots, ts, float(max_distance), out
    )
    return int(k), float(out[0]), float(out[1])


@kernel
def _umeyama(
    m: Points,
    scene: Points,
    j: Index,
    max_scale: float,
    rot: npt.NDArray[np.float64],
    t: npt.NDArray[np.float64],
) -> float:
    """Least-squares similarity q ~ s R p + t (eq. 10 with a scale; Umeyama 1991) of the
    matched pairs (model j[i] -> scene i, j >= 0) into ``rot``, ``t``; returns s, clamped to
    1 +- ``max_scale`` (``t`` follows the clamped s)."""
    n = 0
    cp = np.zeros(3)
    cq = np.zeros(3)
    for i in range(scene.shape[0]):
        if j[i] >= 0:
            n += 1
            for a in range(3):
                cp[a] += m[j[i], a]
                cq[a] += scene[i, a]
    cp /= n
    cq /= n
    cov = np.zeros((3, 3))
    var = 0.0
    for i in range(scene.shape[0]):
        if j[i] >= 0:
            for a in range(3):
                pa = m[j[i], a] - cp[a]
                var += pa * pa
                for b in range(3):
                    cov[a, b] += (scene[i, a] - cq[a]) * (m[j[i], b] - cp[b])
    cov /= n
    var /= n
    u, d, vt = svd_small(cov)
    sign = np.ones(3)
    if det3(u) * det3(vt) < 0:
        sign[2] = -1.0
    for a in range(3):  # u diag(sign) vt, and below rot cp: no BLAS (module docstring)
        for b in range(3):
            rot[a, b] = u[a, 0] * sign[0] * vt[0, b] + u[a, 1] * sign[1] * vt[1, b]
            rot[a, b] += u[a, 2] * sign[2] * vt[2, b]
    s = (d * sign).sum() / var if var > 0 else 1.0
    s = min(max(s, 1.0 - max_scale), 1.0 + max_scale)
    for a in range(3):
        t[a] = cq[a] - s * (rot[a, 0] * cp[0] + rot[a, 1] * cp[1] + rot[a, 2] * cp[2])
    return s


@kernel
def percentile_in_place(a: npt.NDArray[np.float64], q: float) -> float:
    """``np.percentile(a, q)`` (its linear interpolation between the two nearest ranks) of a
    non-empty array without NaN, found by selection in ``a`` itself (reordered): without the
    copy and the NaN scan, ~2x faster (the ICP takes it of every model point each step)."""
    n = a.shape[0]
    rank = 1 + (n - 1) * (q / 100.0)
    f = math.floor(rank)
    frac = rank - f
    k = int(f - 1)
    lo, hi = 0, n - 1
    while lo < hi:  # Hoare's selection: a[:k] <= a[k] <= a[k + 1:]
        pivot = a[(lo + hi) // 2]
        i, j = lo, hi
        while i <= j:
            while a[i] < pivot:
                i += 1
            while a[j] > pivot:
                j -= 1
            if i <= j:
                a[i], a[j] = a[j], a[i]
                i += 1
                j -= 1
        if k <= j:
            hi = j
        elif k >= i:
            lo = i
        else:
            break
    lower = a[k]
    if k + 1 >= n:
        return float(lower)
    upper = a[k + 1]
    for t in range(k + 2, n):
        upper = min(upper, a[t])
    return float(lower * (1 - frac) + upper * frac)


#: How far (m) a posed model's lowest points may go under the floor: the model clouds' own
#: noise near the table, and the voxel grid's.
SINK = 0.004
#: The posed model's point (percentile of its heights) that is held ``SINK`` above the floor.
FLOOR_PERCENTILE = 2.0


@kernel
def _floor_rank(n: int) -> int:
    """The lower rank (0-based) :func:`percentile_in_place` takes ``FLOOR_PERCENTILE`` of n
    values at."""
    return int(math.floor(1 + (n - 1) * (FLOOR_PERCENTILE / 100.0)) - 1)


@kernel
def _icp(
    m: Points,
    cells: Cells,
    gaps: npt.NDArray[np.uint8],
    heads: npt.NDArray[np.int32],
    rows: npt.NDArray[np.int32],
    scene: Points,
    rot: npt.NDArray[np.float64],
    t: npt.NDArray[np.float64],
    max_distance: float,
    iterations: int,
    scales: npt.NDArray[np.float64],
    floor: npt.NDArray[np.float64],
) -> tuple[float, float, float]:
    """ICP from rot, t (updated in place) and the scale ``scales[0]``, scaled when
    ``scales[1]`` (the most the scale may differ from 1) > 0: (scale, fitness, rmse in scene
    units). ``floor`` (nx, ny, nz, d; all 0: none) is a plane the posed model may not sink
    under (its 2nd percentile point is lifted to ``SINK`` under it)."""
    n = scene.shape[0]
    j = np.empty(n, dtype=np.int64)
    d2 = np.empty(n)
    s = scales[0]
    max_scale = scales[1]
    up = floor[:3]
    below = np.empty(m.shape[0])
    for _ in range(iterations):
        _nearest(m, cells, gaps, heads, rows, scene, rot, t, s, max_distance / s, j, d2)
        if (j >= 0).sum() < 4:
            break
        prev_t, prev_s = t.copy(), s
        s = _umeyama(m, scene, j, max_scale, rot, t)
        if up[0] != 0.0 or up[1] != 0.0 or up[2] != 0.0:
            axis = np.empty(3)  # the floor's normal, in scaled model coordinates
            for a in range(3):
                axis[a] = s * (rot[0, a] * up[0] + rot[1, a] * up[1] + rot[2, a] * up[2])
            ut = up[0] * t[0] + up[1] * t[1] + up[2] * t[2]
            # the percentile is at least the value of its lower rank: when no more points
            # than that rank lie under the level where it would lift the model, it does not
            # (a hair of 1e-12 m above rounding), and the selection is not needed
            level = -(ut + floor[3] + SINK) + 1e-12
            under = 0
            for k in range(m.shape[0]):
                below[k] = m[k, 0] * axis[0] + m[k, 1] * axis[1] + m[k, 2] * axis[2]
                if below[k] < level:
                    under += 1
            if under > _floor_rank(m.shape[0]):
                low = percentile_in_place(below, FLOOR_PERCENTILE) + ut + floor[3] + SINK
                if low < 0.0:
                    t -= low * up
        step = math.sqrt(((t - prev_t) ** 2).sum())
        if step < 1e-5 and abs(s - prev_s) < 1e-4:
            break  # converged
    _nearest(m, cells, gaps, heads, rows, scene, rot, t, s, max_distance / s, j, d2)
    ok = j >= 0
    k = ok.sum()
    if k == 0:
        return s, 0.0, math.inf
    return s, k / n, math.sqrt(d2[ok].mean()) * s


def scaled_icp(
    model_cloud: npt.ArrayLike,
    scene_cloud: npt.ArrayLike,
    init: Pose,
    max_distance: float = 0.01,
    iterations: int = 8,
    grid: Grid | None = None,
    max_scale: float = 0.2,
    floor: Plane | None = None,
    scale: float = 1.0,
) -> tuple[Pose, float, float, float]:
    """ICP that also fits the model's scale about its origin (instances differ in size), each
    scene point matched to the nearest model point within ``max_distance``: returns the pose,
    the scale (clamped to 1 +- ``max_scale``), the fraction of scene points within
    ``max_distance`` of the posed model (fitness) and their RMS distance. ``grid`` is the
    model's :func:`model_grid` (callers reuse it). ``floor``: the table, which the posed
    model may not sink into (the camera sees nothing of an object under the band above the
    table: without it a smaller model sunk into the table fits the part in view as well).
    ``scale``: the scale it starts from (clamped to 1 +- ``max_scale``; the instance's
    measured size over the model's, when known: from 1 few steps may stop short of it)."""
    m = as_points(model_cloud, "model cloud")
    s_pts = as_points(scene_cloud, "scene cloud")
    if len(m) < 3 or len(s_pts) < 3:
        raise PerceptionError("icp needs at least 3 points on each side")
    g = grid if grid is not None else model_grid(m)
    rot = np.array(init.R, dtype=np.float64, copy=True)
    t = np.array(init.t, dtype=np.float64, copy=True)
    scale, fitness, rmse = _icp(
        g.ordered,
        g.cells,
        g.gaps,
        *g.listed,
        s_pts,
        rot,
        t,
        float(max_distance),
        int(iterations),
        np.array([min(max(scale, 1.0 - max_scale), 1.0 + max_scale), max_scale], dtype=np.float64),
        np.zeros(4) if floor is None else np.array([*floor.normal, floor.d], dtype=np.float64),
    )
    return Pose(rot, t), float(scale), float(fitness), float(rmse)


def icp(
    model_cloud: npt.ArrayLike,
    scene_cloud: npt.ArrayLike,
    init: Pose,
    max_distance: float = 0.01,
    iterations: int = 15,
    grid: Grid | None = None,
) -> tuple[Pose, float, float]:
    """Point-to-point rigid ICP from ``init``: the pose, fitness and RMS distance."""
    pose, _, fitness, rmse = scaled_icp(
        model_cloud, scene_cloud, init, max_distance, iterations, grid, max_scale=0.0
    )
    return pose, fitness, rmse


def covered(
    grid: Grid, scene_cloud: Points, pose: Pose, max_distance: float, scale: float = 1.0
) -> npt.NDArray[np.bool_]:
    """Mask of the scene points within ``max_distance`` of a posed model (its
    :func:`model_grid`, scaled by ``scale`` about its origin)."""
    return _match(grid, scene_cloud, pose, max_distance, scale)[0] >= 0


def _match(
    grid: Grid, scene_cloud: Points, pose: Pose, max_distance: float, scale: float
) -> tuple[Index, npt.NDArray[np.float64]]:
    s = as_points(scene_cloud, "scene cloud")
    n = len(s)
    j = np.empty(n, dtype=np.int64)
    d2 = np.empty(n)
    rot = np.asarray(pose.R, dtype=np.float64)
    t = np.asarray(pose.t, dtype=np.float64)
    _nearest(
        grid.ordered,
        grid.cells,
        grid.gaps,
        *grid.listed,
        s,
        rot,
        t,
        float(scale),
        float(max_distance) / scale,
        j,
        d2,
    )
    return j, d2


def residual(
    grid: Grid, scene_cloud: Points, pose: Pose, max_distance: float, scale: float = 1.0
) -> tuple[float, float]:
    """(fitness, rmse) of a posed model (its :func:`model_grid`, scaled by ``scale`` about its
    origin) against scene points, without refining the pose."""
    j, d2 = _match(grid, scene_cloud, pose, max_distance, scale)
    ok = j >= 0
    if not ok.any():
        return 0.0, float("inf")
    return float(ok.mean()), float(np.sqrt(d2[ok].mean())) * scale
