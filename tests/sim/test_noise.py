"""The Kinect v1 noise model (Nguyen et al. 2012): spread, quantisation, dropouts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sortbot.sensor import KINECT_V1
from sortbot.sim.noise import KinectNoise, axial_sigma, corrupt, incidence_angles, quantize

fx, fy, cx, cy = KINECT_V1
K = np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])


def plane(z: float) -> np.ndarray:
    return np.full((240, 320), z)


@pytest.mark.parametrize("z", [0.6, 1.0, 1.5, 2.5, 3.5])
def test_axial_spread_follows_nguyen(z: float) -> None:
    out = corrupt(plane(z), K, np.random.default_rng(1), theta=np.zeros((240, 320)))
    valid = out[out > 0]
    assert valid.size == out.size
    assert valid.std() == pytest.approx(float(axial_sigma(z)), rel=0.08)
    assert abs(valid.mean() - z) < 0.1 * float(axial_sigma(z))


def test_sigma_formula_and_grazing_term() -> None:
    assert float(axial_sigma(1.0)) == pytest.approx(0.0012 + 0.0019 * 0.36)
    assert float(axial_sigma(1.0, math.radians(70))) > 1.5 * float(axial_sigma(1.0))


def test_disparity_quantised_in_eighth_pixels() -> None:
    noise = KinectNoise()
    out = corrupt(plane(1.0), K, np.random.default_rng(2), noise)
    levels = np.unique(out[out > 0]).astype(np.float64)
    steps = np.diff(levels)
    near_1m = steps[np.abs(levels[:-1] - 1.0) < 0.004]
    assert near_1m.size >= 2
    assert np.allclose(near_1m, 0.00287, atol=0.0001)  # ~3 mm at 1 m
    disparity_eighths = noise.focal_px * noise.baseline_m * 8 / levels
    assert np.allclose(disparity_eighths, np.round(disparity_eighths), atol=1e-3)
    assert quantize(np.array([0.0]))[0] == 0.0


def test_dropouts_out_of_range_and_at_grazing_angles() -> None:
    rng = np.random.default_rng(3)
    assert np.all(corrupt(plane(0.35), K, rng) == 0)  # too close
    assert np.all(corrupt(plane(4.6), K, rng) == 0)  # too far
    grazing = np.full((240, 320), math.radians(86))
    assert np.all(corrupt(plane(1.0), K, rng, theta=grazing) == 0)
    half = np.full((240, 320), math.radians(77))  # halfway up the dropout ramp
    lost = np.mean(corrupt(plane(1.0), K, rng, theta=half) == 0)
    assert 0.3 < lost < 0.7


def test_incidence_angle_of_a_tilted_plane() -> None:
    # A plane whose normal is 60 degrees off the optical axis, seen near the image centre.
    h, w = 240, 320
    k = np.array([[fx, 0.0, w / 2 - 0.5], [0.0, fy, h / 2 - 0.5], [0.0, 0.0, 1.0]])
    u = (np.arange(w) - k[0, 2]) / fx
    t = math.tan(math.radians(60))
    z = np.broadcast_to(1.0 / (1.0 - t * u), (h, w))  # z = 1 + tan60 * x
    theta = incidence_angles(z, k)
    assert math.degrees(theta[h // 2, w // 2]) == pytest.approx(60.0, abs=0.5)


def test_same_seed_same_noise_other_seed_other_noise() -> None:
    a = corrupt(plane(1.2), K, np.random.default_rng(5))
    b = corrupt(plane(1.2), K, np.random.default_rng(5))
    c = corrupt(plane(1.2), K, np.random.default_rng(6))
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
