"""A Kinect-like RGB-D camera in the simulated world, mounted as eq. 12 describes.

The pose comes from a :class:`~sortbot.sensor.Mount` through ``robot_from_kinect`` (eq. 12):
the optical frame is x right, y down, z forward; PyBullet's view matrix is the inverse of that
pose turned into OpenGL's camera axes (x right, y up, z backward). The projection reproduces the
Kinect v1 intrinsics exactly, so ``RGBDFrame.points()`` and eq. 12 recover robot coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from sortbot.sensor import KINECT_V1, Mount, RGBDFrame
from sortbot.sensor.pinhole import intrinsic_matrix
from sortbot.sensor.pinhole import project as pinhole
from sortbot.sim.noise import KinectNoise, corrupt
from sortbot.workcell import WORKCELL

if TYPE_CHECKING:
    from sortbot.sim.world import World

FloatArray = npt.NDArray[np.float64]

#: The default mount: at the far side of the table, facing the robot, tilted down 56°; the
#: whole table top and both baskets are in view.
DEFAULT_MOUNT = WORKCELL.camera  # the workcell's Kinect mount (eq. 12)

_OPTICAL_TO_GL = np.diag([1.0, -1.0, -1.0, 1.0])


@dataclass(frozen=True)
class CameraConfig:
    """Image size, intrinsics (fx, fy, cx, cy) and clipping planes (m)."""

    width: int = 640
    height: int = 480
    intrinsics: tuple[float, float, float, float] = KINECT_V1
    near: float = 0.2
    far: float = 8.0

    def K(self) -> FloatArray:
        return intrinsic_matrix(self.intrinsics)


def view_matrix(mount: Mount) -> FloatArray:
    """4x4 OpenGL view matrix (robot frame -> GL camera frame) of a camera on ``mount``.

    >>> T = view_matrix(Mount(0.0, 1.0, 0.0, 0.5)) @ [1.0, 0.0, 0.5, 1.0]  # the camera origin
    >>> [round(float(v), 6) + 0.0 for v in T]
    [0.0, 0.0, 0.0, 1.0]
    """
    robot_from_gl = mount.robot_from_camera() @ _OPTICAL_TO_GL
    return np.asarray(np.linalg.inv(robot_from_gl))


def projection_matrix(config: CameraConfig) -> FloatArray:
    """4x4 OpenGL projection whose pixel centres follow the pinhole model of ``intrinsics``.

    Pixel (u, v), row v from the top, sees the ray ((u - cx)/fx, (v - cy)/fy, 1) in the
    optical frame.
    """
    fx, fy, cx, cy = config.intrinsics
    w, h, n, f = config.width, config.height, config.near, config.far
    return np.array(
        [
            [2.0 * fx / w, 0.0, 1.0 - 2.0 * (cx + 0.5) / w, 0.0],
            [0.0, 2.0 * fy / h, 2.0 * (cy + 0.5) / h - 1.0, 0.0],
            [0.0, 0.0, -(f + n) / (f - n), -2.0 * f * n / (f - n)],
            [0.0, 0.0, -1.0, 0.0],
        ]
    )


def gl_list(matrix: FloatArray) -> list[float]:
    """A 4x4 matrix in the column-major order PyBullet takes."""
    return [float(v) for v in np.asarray(matrix).T.reshape(-1)]


def metric_depth(buffer: npt.ArrayLike, near: float, far: float) -> npt.NDArray[np.float32]:
    """OpenGL depth-buffer values (0..1) to z in metres; the far plane (nothing seen) to 0.

    >>> [round(float(z), 6) for z in metric_depth([0.0, 1.0], 0.2, 8.0)]
    [0.2, 0.0]
    """
    d = np.asarray(buffer, dtype=np.float64)
    z = far * near / (far - (far - near) * d)
    return np.where(d >= 1.0, 0.0, z).astype(np.float32)


def project(points_robot: npt.ArrayLike, mount: Mount, config: CameraConfig) -> FloatArray:
    """Pixel coordinates (u, v) and depth z of robot-frame points, shape (N, 3); u and v are
    NaN for points behind the camera."""
    pts = np.atleast_2d(np.asarray(points_robot, dtype=np.float64))
    camera_from_robot = np.linalg.inv(mount.robot_from_camera())
    cam = pts @ camera_from_robot[:3, :3].T + camera_from_robot[:3, 3]
    u, v = pinhole(cam, config.K())
    return np.stack((u, v, cam[:, 2]), axis=-1)


@dataclass(frozen=True, eq=False)
class Render:
    """One camera frame and its ground truth: ``mask`` holds the scene-object id seen at each
    pixel (0 for the table, the floor and empty space); ``clean_depth`` is before noise."""

    frame: RGBDFrame
    mask: npt.NDArray[np.int32]
    clean_depth: npt.NDArray[np.float32]


@dataclass(frozen=True)
class KinectCamera:
    """A Kinect v1 on ``mount``; ``noise=None`` renders exact depth."""

    mount: Mount = DEFAULT_MOUNT
    noise: KinectNoise | None = field(default_factory=KinectNoise)
    config: CameraConfig = field(default_factory=CameraConfig)

    def render(self, world: World, seed: int = 0) -> Render:
        """Render the world from this camera; ``seed`` drives the depth noise only."""
        cfg = self.config
        rgba, buffer, seg = world.camera_image(
            cfg.width, cfg.height, gl_list(view_matrix(self.mount)), gl_list(projection_matrix(cfg))
        )
        clean = metric_depth(buffer, cfg.near, cfg.far)
        K = cfg.K()
        if self.noise is None:
            depth = clean
        else:
            depth = corrupt(clean, K, np.random.default_rng(seed), self.noise)
        bodies = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
        lookup = world.object_of_body()
        mask = np.zeros(seg.shape, dtype=np.int32)
        for body, obj_id in lookup.items():
            mask[bodies == body] = obj_id
        frame = RGBDFrame(
            rgb=np.ascontiguousarray(rgba[..., :3]), depth=depth, K=K, mount=self.mount
        )
        return Render(frame=frame, mask=mask, clean_depth=clean)
