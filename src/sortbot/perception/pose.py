"""Pose by least-squares fitting of two point sets (eqs. 9-11; Arun, Huang and Blostein 1987),
with RANSAC over descriptor correspondences and an ICP refinement.

A pose maps model coordinates to scene (Kinect) coordinates: ``q = R p + t`` (eq. 9). The
model's origin is the object's reference point, so ``t`` is where the object is; composing
with the Kinect's own pose is eq. 11.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.spatial import cKDTree

from sortbot.perception.arrays import Points, as_points
from sortbot.perception.errors import PerceptionError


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


def _batch_fit(
    p: npt.NDArray[np.float64], q: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Arun's fit (eq. 10) for a batch of point triples: (B, 3, 3) each -> R (B,3,3), t (B,3)."""
    cp, cq = p.mean(1), q.mean(1)
    h = np.einsum("bki,bkj->bij", p - cp[:, None], q - cq[:, None])
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(np.einsum("bji,bkj->bik", vt, u)))
    d[d == 0] = 1.0
    vt = vt.copy()
    vt[:, 2, :] *= d[:, None]
    r = np.einsum("bji,bkj->bik", vt, u)  # V diag(1,1,d) U^T
    t = cq - np.einsum("bij,bj->bi", r, cp)
    return r, t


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
    pick = (
        np.argsort(rng.random((iterations, n)), axis=1)[:, :3]
        if n <= 64
        else (rng.integers(0, n, size=(iterations, 3)))
    )
    a, b = p[pick], q[pick]
    # rigid correspondences preserve distances; degenerate (collinear) triples are useless
    pairs = ([0, 0, 1], [1, 2, 2])
    dp = np.linalg.norm(a[:, pairs[0]] - a[:, pairs[1]], axis=2)
    dq = np.linalg.norm(b[:, pairs[0]] - b[:, pairs[1]], axis=2)
    area = np.linalg.norm(np.cross(a[:, 1] - a[:, 0], a[:, 2] - a[:, 0]), axis=1)
    ok = (np.abs(dp - dq).max(axis=1) <= 2 * threshold) & (area > 1e-6) & (dp.min(axis=1) > 0)
    if not ok.any():
        raise PerceptionError("no consistent pose among the correspondences")
    r, t = _batch_fit(a[ok], b[ok])
    moved = np.einsum("bij,nj->bni", r, p) + t[:, None, :]
    inl = np.linalg.norm(moved - q[None], axis=2) < threshold
    best = int(np.argmax(inl.sum(axis=1)))
    best_in = inl[best]
    if best_in.sum() < 3:
        raise PerceptionError("no consistent pose among the correspondences")
    pose = rigid_fit(p[best_in], q[best_in])
    inliers = np.linalg.norm(pose.apply(p) - q, axis=1) < threshold
    if inliers.sum() >= 3:
        pose = rigid_fit(p[inliers], q[inliers])
    return pose, inliers


def icp(
    model_cloud: npt.ArrayLike,
    scene_cloud: npt.ArrayLike,
    init: Pose,
    max_distance: float = 0.01,
    iterations: int = 15,
    tree: cKDTree | None = None,
) -> tuple[Pose, float, float]:
    """Point-to-point ICP from ``init``, matching each scene point to the nearest model point.

    Returns the pose, the fraction of scene points within ``max_distance`` of the posed model
    (fitness) and their RMS distance.
    """
    m = as_points(model_cloud, "model cloud")
    s = as_points(scene_cloud, "scene cloud")
    if len(m) < 3 or len(s) < 3:
        raise PerceptionError("icp needs at least 3 points on each side")
    pose = init
    tree = tree if tree is not None else cKDTree(m)  # callers may reuse the model's tree
    for _ in range(iterations):
        local = (s - pose.t) @ pose.R  # scene into model coordinates
        d, j = tree.query(local, distance_upper_bound=max_distance)
        ok = np.isfinite(d)
        if ok.sum() < 3:
            break
        step = _fit(m[j[ok]], s[ok])
        if np.allclose(step.R, pose.R, atol=1e-7) and np.allclose(step.t, pose.t, atol=1e-7):
            pose = step
            break
        pose = step
    local = (s - pose.t) @ pose.R
    d, _ = tree.query(local, distance_upper_bound=max_distance)
    ok = np.isfinite(d)
    fitness = float(ok.mean())
    rmse = float(np.sqrt((d[ok] ** 2).mean())) if ok.any() else float("inf")
    return pose, fitness, rmse


def residual(
    model_tree: cKDTree, scene_cloud: Points, pose: Pose, max_distance: float
) -> tuple[float, float]:
    """(fitness, rmse) of a posed model against scene points, without refining the pose."""
    local = (scene_cloud - pose.t) @ pose.R
    d, _ = model_tree.query(local, distance_upper_bound=max_distance)
    ok = np.isfinite(d)
    rmse = float(np.sqrt((d[ok] ** 2).mean())) if ok.any() else float("inf")
    return float(ok.mean()), rmse


def _similarity(p: Points, q: Points) -> tuple[Pose, float]:
    """Umeyama's least-squares similarity (s, R, t) with q ≈ s R p + t (eq. 10 with a scale)."""
    cp, cq = p.mean(0), q.mean(0)
    pc, qc = p - cp, q - cq
    u, d, vt = np.linalg.svd(qc.T @ pc / len(p))
    sign = np.ones(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        sign[2] = -1.0
    r = u @ np.diag(sign) @ vt
    var = (pc**2).sum() / len(p)
    s = float((d * sign).sum() / var) if var > 0 else 1.0
    return Pose(r, cq - s * r @ cp), s


def scaled_icp(
    model_cloud: npt.ArrayLike,
    scene_cloud: npt.ArrayLike,
    init: Pose,
    max_distance: float = 0.01,
    iterations: int = 8,
    tree: cKDTree | None = None,
    max_scale: float = 0.2,
) -> tuple[Pose, float, float, float]:
    """ICP that also fits the model's scale about its origin (instances differ in size):
    returns the pose, the scale (clamped to 1 +- ``max_scale``), fitness and RMS distance."""
    m = as_points(model_cloud, "model cloud")
    s_pts = as_points(scene_cloud, "scene cloud")
    tree = tree if tree is not None else cKDTree(m)
    pose, scale = init, 1.0
    for _ in range(iterations):
        local = (s_pts - pose.t) @ pose.R / scale
        d, j = tree.query(local, distance_upper_bound=max_distance / scale)
        ok = np.isfinite(d)
        if ok.sum() < 4:
            break
        prev_t, prev_s = pose.t, scale
        pose, scale = _similarity(m[j[ok]], s_pts[ok])
        scale = min(max(scale, 1.0 - max_scale), 1.0 + max_scale)
        if np.linalg.norm(pose.t - prev_t) < 1e-5 and abs(scale - prev_s) < 1e-4:
            break  # converged
    local = (s_pts - pose.t) @ pose.R / scale
    d, _ = tree.query(local, distance_upper_bound=max_distance / scale)
    ok = np.isfinite(d)
    fitness = float(ok.mean())
    rmse = float(np.sqrt((d[ok] ** 2).mean())) * scale if ok.any() else float("inf")
    return pose, scale, fitness, rmse
