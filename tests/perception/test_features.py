"""Normals, ISS keypoints, SHOT frames and CSHOT descriptors: properties that must hold."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from sortbot.perception.iss import ISSParams, iss_keypoints, uniform_keypoints
from sortbot.perception.linalg import eigh3
from sortbot.perception.lrf import shot_frames
from sortbot.perception.normals import estimate_normals
from sortbot.perception.shot import (
    DESCRIPTOR_LEN,
    SHAPE_LEN,
    _volume,
    cshot,
    fast_acos,
    fast_atan2,
    rgb_to_lab,
)
from tests.perception.synth import Box, Sphere, object_cloud


@pytest.fixture(scope="module")
def scene() -> tuple[np.ndarray, np.ndarray]:
    return object_cloud(
        [
            Sphere((0.4, 0.05, 0.665), 0.04, (200, 30, 35)),
            Box((0.35, -0.12, 0.65), (0.05, 0.05, 0.05), (40, 80, 200)),
        ]
    )


def test_eigh3_matches_lapack() -> None:
    rng = np.random.default_rng(0)
    for _ in range(200):
        x = rng.normal(size=(10, 3)) * rng.uniform(1e-3, 1, 3)
        a = x.T @ x
        w, v = eigh3(a)
        w2, v2 = np.linalg.eigh(a)
        np.testing.assert_allclose(w, w2, atol=1e-12 * w2.max())
        np.testing.assert_allclose(np.abs((v * v2).sum(0)), 1, atol=1e-9)


def test_normals_face_the_camera(scene: tuple[np.ndarray, np.ndarray]) -> None:
    pts, _ = scene
    n = estimate_normals(pts, 0.01)
    ok = np.isfinite(n).all(1)
    assert ok.mean() > 0.99
    assert ((n[ok] * -pts[ok]).sum(1) >= 0).all()
    np.testing.assert_allclose(np.linalg.norm(n[ok], axis=1), 1, atol=1e-9)


def _rigid(seed: int) -> tuple[np.ndarray, np.ndarray]:
    return Rotation.random(random_state=seed).as_matrix(), np.array([0.1, -0.2, 0.3])


def test_iss_is_rigid_invariant(scene: tuple[np.ndarray, np.ndarray]) -> None:
    pts, _ = scene
    params = ISSParams.for_resolution(0.003)
    kp = iss_keypoints(pts, params)
    assert len(kp) > 3
    r, t = _rigid(1)
    kp2 = iss_keypoints(pts @ r.T + t, params)
    overlap = len(np.intersect1d(kp, kp2)) / len(kp)
    assert overlap > 0.9
    assert iss_keypoints(np.zeros((0, 3)), params).size == 0


def test_uniform_keypoints_cover_the_cloud(scene: tuple[np.ndarray, np.ndarray]) -> None:
    pts, _ = scene
    kp = uniform_keypoints(pts, 0.01)
    assert len(np.unique(kp)) == len(kp) and 20 < len(kp) < len(pts)
    d = np.linalg.norm(pts[:, None] - pts[kp][None], axis=2).min(1)
    assert d.max() < 0.02


@pytest.mark.parametrize("seed", range(6))
def test_uniform_keypoints_are_each_cubes_point_nearest_its_centroid(seed: int) -> None:
    """Per cube of the spacing, the point nearest the cube's centroid, the lowest index of
    equally near ones (points on a 1 mm lattice: many ties), by brute force."""
    rng = np.random.default_rng(seed)
    pts = np.round(rng.uniform(0.0, 0.05, (int(rng.integers(1, 400)), 3)), 3)
    spacing = 0.012
    cube = np.floor(pts / spacing).astype(np.int64)
    want = []
    for c in {tuple(x) for x in cube.tolist()}:
        members = np.flatnonzero((cube == c).all(axis=1))
        centroid = np.stack(
            [np.bincount(np.zeros(len(members), int), pts[members, k]) for k in range(3)], axis=1
        ) / len(members)
        d = np.linalg.norm(pts[members] - centroid, axis=1)
        want.append(int(members[np.flatnonzero(d == d.min())[0]]))
    assert uniform_keypoints(pts, spacing).tolist() == sorted(want)


def test_frames_are_right_handed_and_equivariant(scene: tuple[np.ndarray, np.ndarray]) -> None:
    pts, _ = scene
    kp = uniform_keypoints(pts, 0.02)
    f = shot_frames(pts, pts[kp], 0.03)
    ok = np.isfinite(f).all((1, 2))
    assert ok.mean() > 0.9
    for m in f[ok]:
        np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-9)
        assert np.linalg.det(m) > 0
    r, t = _rigid(2)
    f2 = shot_frames(pts @ r.T + t, (pts @ r.T + t)[kp], 0.03)
    agree = np.abs(np.einsum("kij,kij->ki", f2[ok], f[ok] @ r.T) - 1).max(1) < 1e-6
    assert agree.mean() > 0.9


def test_cshot_is_unit_length_and_rigid_invariant(scene: tuple[np.ndarray, np.ndarray]) -> None:
    pts, col = scene
    n = estimate_normals(pts, 0.01)
    kp = uniform_keypoints(pts, 0.015)
    d, f = cshot(pts, col, n, kp, 0.03)
    assert d.shape == (len(kp), DESCRIPTOR_LEN) and f.shape == (len(kp), 3, 3)
    ok = np.isfinite(d).all(1)
    assert ok.mean() > 0.9
    np.testing.assert_allclose(np.linalg.norm(d[ok], axis=1), 1, atol=1e-5)
    assert (d[ok] >= -1e-6).all()
    r, t = _rigid(3)
    d2, f2 = cshot(pts @ r.T + t, col, n @ r.T, kp, 0.03)
    same_frame = np.abs(np.einsum("kij,kij->ki", f2, f @ r.T) - 1).max(1) < 1e-6
    both = ok & same_frame
    cos = (d[both] * d2[both]).sum(1)
    assert both.mean() > 0.8 and np.median(cos) > 0.999


def test_cshot_finds_the_frames_it_would_be_given(scene: tuple[np.ndarray, np.ndarray]) -> None:
    """Without frames, CSHOT's own (from the neighbours each descriptor takes) are
    ``shot_frames``' to the bit, and so are the descriptors; a keypoint too sparse for a
    frame has none (NaN) and no descriptor."""
    pts, col = scene
    n = estimate_normals(pts, 0.01)
    lone = np.vstack([pts, [[0.6, 0.3, 0.7]]])  # a point with no neighbour: no frame
    kp = np.concatenate([uniform_keypoints(pts, 0.012), [len(pts)]])
    cols = np.vstack([col, [[10, 200, 10]]]).astype(np.uint8)
    nrm = np.vstack([n, [[0.0, 0.0, -1.0]]])
    given = shot_frames(lone, lone[kp], 0.03)
    d, f = cshot(lone, cols, nrm, kp, 0.03)
    d_given, f_given = cshot(lone, cols, nrm, kp, 0.03, frames=given)
    assert np.isnan(f[-1]).all() and np.isnan(d[-1]).all()
    assert np.array_equal(f, given, equal_nan=True) and f_given is given
    assert np.array_equal(d, d_given, equal_nan=True)


def test_cshot_colour_part_is_relative(scene: tuple[np.ndarray, np.ndarray]) -> None:
    """A uniformly coloured object: all colour votes in the first bins, whatever its colour."""
    pts, _ = scene
    n = estimate_normals(pts, 0.01)
    kp = uniform_keypoints(pts, 0.02)
    red = np.tile(np.array([[200, 30, 35]], np.uint8), (len(pts), 1))
    green = np.tile(np.array([[120, 190, 50]], np.uint8), (len(pts), 1))
    dr, _ = cshot(pts, red, n, kp, 0.03)
    dg, _ = cshot(pts, green, n, kp, 0.03)
    ok = np.isfinite(dr).all(1)
    np.testing.assert_allclose(dr[ok], dg[ok], atol=1e-6)
    colour = dr[ok, SHAPE_LEN:].reshape(-1, 32, 31)
    assert colour[:, :, 2:].max() < 1e-6


def test_cshot_few_neighbours_give_nan() -> None:
    pts = np.array([[0, 0, 1.0], [0.001, 0, 1.0], [0, 0.001, 1.0]])
    d, _ = cshot(
        pts, np.zeros((3, 3), np.uint8), np.tile([0, 0, -1.0], (3, 1)), np.array([0]), 0.03
    )
    assert np.isnan(d).all()


def test_lab_of_primaries() -> None:
    lab = rgb_to_lab(np.array([[255, 255, 255], [0, 0, 0], [255, 0, 0]], np.uint8))
    np.testing.assert_allclose(lab[0], [1.0, 0, 0], atol=0.01)
    np.testing.assert_allclose(lab[1], [0.0, 0, 0], atol=0.01)
    assert lab[2, 1] > 0.5  # red: large positive a


def test_fast_trig_is_the_librarys_within_1e12() -> None:
    """CSHOT's acos and atan2 (series, not the library's calls) over [-1, 1] and every
    quadrant, with the edges and axes the descriptor meets (x or y exactly 0)."""
    rng = np.random.default_rng(5)
    c = np.concatenate([rng.uniform(-1, 1, 20000), [-1.0, -0.5, 0.0, 0.5, 1.0, 0.5000001]])
    acos = np.array([fast_acos(float(v)) for v in c])
    assert np.abs(acos - np.arccos(c)).max() < 1e-12
    y = np.concatenate([rng.normal(size=20000), [0.0, 0.0, 1.0, -1.0, 2.0, -3.0]])
    x = np.concatenate([rng.normal(size=20000), [1.0, -1.0, 0.0, 0.0, 2.0, -3.0]])
    atan = np.array([fast_atan2(float(a), float(b)) for a, b in zip(y, x, strict=True)])
    assert np.abs(atan - np.arctan2(y, x)).max() < 1e-12


def test_cshot_votes_as_the_per_channel_reference(scene: tuple[np.ndarray, np.ndarray]) -> None:
    """The kernel's fused, branch-free votes give each keypoint the descriptor of a plain
    reference: PCL's interpolation written out per channel, with the library's acos and
    atan2, in the frames the kernel found."""
    pts, col = scene
    n = estimate_normals(pts, 0.01)
    kp = uniform_keypoints(pts, 0.02)[:12]
    d, f = cshot(pts, col, n, kp, 0.03)
    lab = rgb_to_lab(col).astype(np.float64)
    checked = 0
    for k, i in enumerate(kp):
        if not np.isfinite(d[k]).all():
            continue
        want = _reference_cshot(pts, n, lab, int(i), f[k], 0.03)
        np.testing.assert_allclose(d[k], want, atol=1e-6)
        checked += 1
    assert checked >= 8


def _reference_cshot(
    pts: np.ndarray, nrm: np.ndarray, lab: np.ndarray, i: int, fr: np.ndarray, radius: float
) -> np.ndarray:
    h = np.zeros(DESCRIPTOR_LEN)
    r12, r14, r34, hp = radius / 2, radius / 4, 3 * radius / 4, math.pi / 2

    def vote(offset: int, nbins: int, pos: float, v: int, d: float, incl: float, az: float) -> None:
        stride, step = nbins + 1, math.floor(pos + 0.5)
        frac, base = pos - step, offset + v * (nbins + 1)
        w = 1 - abs(frac)
        if frac > 0:
            h[base + (step + 1) % nbins] += frac
        else:
            h[base + (step - 1 + nbins) % nbins] -= frac
        if d > r12:
            rd = (d - r34) / r12
            w += 1 - rd if d > r34 else 1 + rd
            if d <= r34:
                h[offset + (v - 2) * stride + step] -= rd
        else:
            rd = (d - r14) / r12
            w += 1 + rd if d < r14 else 1 - rd
            if d >= r14:
                h[offset + (v + 2) * stride + step] += rd
        if incl > hp:
            e = (incl - 3 * math.pi / 4) / hp
            w += 1 - e if incl > 3 * math.pi / 4 else 1 + e
            if incl <= 3 * math.pi / 4:
                h[offset + (v + 1) * stride + step] -= e
        else:
            e = (incl - math.pi / 4) / hp
            w += 1 + e if incl < math.pi / 4 else 1 - e
            if incl >= math.pi / 4:
                h[offset + (v - 1) * stride + step] += e
        a = max(-0.5, min((az - (-7 * math.pi / 8 + (v >> 2) * math.pi / 4)) / (math.pi / 4), 0.5))
        w += 1 - a if a > 0 else 1 + a
        h[offset + ((v + 4 if a > 0 else v - 4) % 32) * stride + step] += abs(a)
        h[base + step] += w

    for p in np.flatnonzero(((pts - pts[i]) ** 2).sum(1) <= radius * radius):
        d = math.dist(pts[p], pts[i])
        if d < 1e-15 or not np.isfinite(nrm[p]).all():
            continue
        x, y, z = fr @ (pts[p] - pts[i])
        v = int(_volume(x, y, z, d, radius / 2))
        cos = min(max(float(nrm[p] @ fr[2]), -1.0), 1.0)
        cdist = (
            abs(lab[i, 0] - lab[p, 0])
            + (abs(lab[i, 1] - lab[p, 1]) + abs(lab[i, 2] - lab[p, 2])) / 2
        ) / 3
        incl, az = math.acos(min(max(z / d, -1.0), 1.0)), math.atan2(y, x)
        vote(0, 10, (1 + cos) * 5, v, d, incl, az)
        vote(SHAPE_LEN, 30, min(max(cdist, 0.0), 1.0) * 30, v, d, incl, az)
    return h / np.linalg.norm(h)
