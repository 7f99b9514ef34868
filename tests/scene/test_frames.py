"""Eq. 12: Kinect -> robot frame."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sortbot.scene import SceneError, kinect_to_robot, robot_from_kinect


def test_rotation_is_proper_for_any_tilt() -> None:
    for theta in np.linspace(-1.5, 1.5, 13):
        r = robot_from_kinect(float(theta), 0, 0, 0)[:3, :3]
        assert np.allclose(r @ r.T, np.eye(3))
        assert np.linalg.det(r) == pytest.approx(1.0)


def test_matches_equation_12_elementwise() -> None:
    theta, d, l, h = 0.6, 1.1, -0.05, 1.4
    xk, yk, zk = 0.1, -0.2, 1.3
    s, c = math.sin(theta), math.cos(theta)
    expected = [s * yk - c * zk + d, xk + l, -c * yk - s * zk + h]
    assert np.allclose(kinect_to_robot([xk, yk, zk], theta, d, l, h), expected)


def test_straight_down_camera_sees_the_table_below() -> None:
    # theta = 90 deg: the optical axis points straight down.
    p = kinect_to_robot([0.0, 0.0, 0.8], math.pi / 2, 0.4, 0.0, 1.4)
    assert np.allclose(p, [0.4, 0.0, 0.6])


def test_many_points_and_bad_shapes() -> None:
    pts = np.random.default_rng(0).normal(size=(50, 3))
    out = kinect_to_robot(pts, 0.3, 1, 2, 3)
    assert out.shape == (50, 3)
    with pytest.raises(SceneError, match="expected shape"):
        kinect_to_robot(np.zeros((4, 2)), 0, 0, 0, 0)
    with pytest.raises(SceneError, match="theta must be finite"):
        robot_from_kinect(float("nan"), 0, 0, 0)
