"""The camera's view and projection matrices against eq. 12 and the pinhole model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sortbot.scene import kinect_to_robot
from sortbot.sensor import Mount
from sortbot.sim.camera import (
    DEFAULT_MOUNT,
    CameraConfig,
    metric_depth,
    project,
    projection_matrix,
    view_matrix,
)


def test_view_matrix_is_the_inverse_of_eq_12() -> None:
    mount = Mount(math.radians(50), 1.0, 0.1, 1.4)
    flip = np.diag([1.0, -1.0, -1.0, 1.0])
    assert np.allclose(view_matrix(mount) @ mount.robot_from_camera() @ flip, np.eye(4))


def test_gl_projection_lands_on_the_pinhole_pixel() -> None:
    cfg = CameraConfig()
    mount = DEFAULT_MOUNT
    rng = np.random.default_rng(0)
    cam = np.column_stack(
        (rng.uniform(-0.5, 0.5, 20), rng.uniform(-0.4, 0.4, 20), rng.uniform(0.6, 2.0, 20))
    )
    robot = kinect_to_robot(cam, mount.theta, mount.d, mount.l, mount.h)
    clip = (projection_matrix(cfg) @ view_matrix(mount) @ np.column_stack((robot, np.ones(20))).T).T
    ndc = clip[:, :3] / clip[:, 3:]
    u = (ndc[:, 0] + 1) / 2 * cfg.width - 0.5
    v = (1 - ndc[:, 1]) / 2 * cfg.height - 0.5
    pix = project(robot, mount, cfg)
    assert np.allclose(np.column_stack((u, v)), pix[:, :2], atol=1e-6)
    fx, _fy, cx, _cy = cfg.intrinsics
    assert np.allclose(pix[:, 0], fx * cam[:, 0] / cam[:, 2] + cx)
    # And the depth buffer of those points reads back as their optical z.
    buffer = (ndc[:, 2] + 1) / 2
    assert np.allclose(metric_depth(buffer, cfg.near, cfg.far), cam[:, 2], rtol=1e-5)


def test_default_mount_sees_the_work_area_and_both_baskets() -> None:
    cfg = CameraConfig()
    corners = [[x, y, z] for x in (0.26, 0.58) for y in (0.56, -0.56) for z in (0.625, 0.725)]
    pix = project([*corners, [0.2, 0.3, 0.625], [0.85, -0.3, 0.625]], DEFAULT_MOUNT, cfg)
    assert np.all((pix[:, 0] > 0) & (pix[:, 0] < cfg.width - 1))
    assert np.all((pix[:, 1] > 0) & (pix[:, 1] < cfg.height - 1))
    assert np.all((pix[:, 2] > 0.5) & (pix[:, 2] < 1.5))  # inside the Kinect's good range
    centre = project([[0.45, 0.0, 0.65]], DEFAULT_MOUNT, cfg)[0]
    assert centre[1] == pytest.approx(cfg.height / 2, abs=30)
    # Camera right is the robot's left (eq. 12: x_k maps to +y).
    left, right = project([[0.45, 0.3, 0.65], [0.45, -0.3, 0.65]], DEFAULT_MOUNT, cfg)
    assert left[0] > right[0]
