"""Coordinate frames: the Kinect -> robot transform of the paper's eq. 12 (Fig. 10)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from sortbot.scene.errors import SceneError


def robot_from_kinect(theta: float, d: float, l: float, h: float) -> npt.NDArray[np.float64]:
    """4x4 homogeneous transform from Kinect coordinates to robot coordinates (eq. 12).

    ``theta`` is the Kinect's tilt relative to the horizon (radians); ``d``, ``l``, ``h`` the
    offsets from the robot origin to the Kinect origin along the robot's x, y and z axes.

    >>> T = robot_from_kinect(0.0, 1.0, 0.0, 0.5)
    >>> (T @ [0.0, 0.0, 1.0, 1.0]).round(6).tolist()  # 1 m along a level Kinect's axis
    [0.0, 0.0, 0.5, 1.0]
    """
    for name, value in (("theta", theta), ("d", d), ("l", l), ("h", h)):
        if not math.isfinite(value):
            raise SceneError(f"robot_from_kinect: {name} must be finite, got {value}")
    s, c = math.sin(theta), math.cos(theta)
    transform = np.eye(4)
    transform[:3, :3] = [[0.0, s, -c], [1.0, 0.0, 0.0], [0.0, -c, -s]]  # eq. 12 rotation
    transform[:3, 3] = [d, l, h]  # eq. 12 offset
    return transform


def kinect_to_robot(
    points_kinect: npt.ArrayLike,
    theta: float,
    d: float,
    l: float,
    h: float,
) -> npt.NDArray[np.float64]:
    """Apply eq. 12 to one point (shape (3,)) or many (shape (N, 3))."""
    pts = np.asarray(points_kinect, dtype=np.float64)
    if pts.shape == (3,):
        single: npt.NDArray[np.float64] = kinect_to_robot(pts[None, :], theta, d, l, h)[0]
        return single
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise SceneError(f"kinect_to_robot: expected shape (3,) or (N, 3), got {pts.shape}")
    transform = robot_from_kinect(theta, d, l, h)
    out: npt.NDArray[np.float64] = pts @ transform[:3, :3].T + transform[:3, 3]
    return out
