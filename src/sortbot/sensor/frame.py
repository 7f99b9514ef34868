"""An RGB-D frame as the Kinect (or the simulated Kinect) delivers it: the point cloud
collection node of the paper's Fig. 2.

The camera frame is the optical one of eq. 12 / Fig. 10: x right, y down, z forward (depth).
``mount`` holds eq. 12's parameters (tilt theta in radians, offsets d, l, h in metres) so a
point in camera coordinates converts to the robot frame with
:func:`sortbot.scene.frames.kinect_to_robot`.
"""

from __future__ import annotations

import os
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from sortbot.datafile import atomic_path
from sortbot.scene.frames import robot_from_kinect
from sortbot.sensor.errors import SensorError

WIDTH, HEIGHT = 640, 480
#: Kinect v1 colour-registered intrinsics (fx, fy, cx, cy), the usual calibration values.
KINECT_V1 = (525.0, 525.0, 319.5, 239.5)
#: Largest unpacked frame file read (a 640x480 frame is about 2.2 MB; 4K RGB-D is ~60 MB).
MAX_FRAME_BYTES = 256 * 1024 * 1024


@dataclass(frozen=True)
class Mount:
    """Where the Kinect is, as eq. 12 parameterises it."""

    theta: float
    d: float
    l: float
    h: float

    def robot_from_camera(self) -> npt.NDArray[np.float64]:
        return robot_from_kinect(self.theta, self.d, self.l, self.h)


@dataclass(frozen=True, eq=False)
class RGBDFrame:
    """``rgb`` (H, W, 3) uint8; ``depth`` (H, W) float32 metres along z, 0 where invalid."""

    rgb: npt.NDArray[np.uint8]
    depth: npt.NDArray[np.float32]
    K: npt.NDArray[np.float64]  # 3x3 intrinsics
    mount: Mount | None = None

    def __post_init__(self) -> None:
        if self.rgb.ndim != 3 or self.rgb.shape[2] != 3 or self.rgb.dtype != np.uint8:
            raise SensorError(f"rgb must be (H, W, 3) uint8, got {self.rgb.shape} {self.rgb.dtype}")
        if self.depth.shape != self.rgb.shape[:2]:
            raise SensorError(f"depth shape {self.depth.shape} != rgb shape {self.rgb.shape[:2]}")
        if self.K.shape != (3, 3):
            raise SensorError(f"K must be 3x3, got {self.K.shape}")
        fx, fy, cx, cy = self.K[0, 0], self.K[1, 1], self.K[0, 2], self.K[1, 2]
        if not np.all(np.isfinite(self.K)) or not (fx > 0 and fy > 0):
            raise SensorError(
                f"camera matrix K needs finite values and focal lengths fx, fy > 0, "
                f"got fx={fx:g} fy={fy:g}"
            )
        if not np.array_equal(self.K[2], [0.0, 0.0, 1.0]) or self.K[1, 0] != 0:
            raise SensorError(f"camera matrix K is not a pinhole matrix: last row {self.K[2]}")
        if not (
            -fx <= cx <= 2 * self.rgb.shape[1] + fx and -fy <= cy <= 2 * self.rgb.shape[0] + fy
        ):
            raise SensorError(
                f"camera matrix K puts the image centre far outside the image ({cx:g}, {cy:g})"
            )

    def points(self) -> npt.NDArray[np.float32]:
        """Organised cloud (H, W, 3) in camera coordinates; NaN where depth is invalid."""
        h, w = self.depth.shape
        fx, fy, cx, cy = self.K[0, 0], self.K[1, 1], self.K[0, 2], self.K[1, 2]
        u, v = np.meshgrid(np.arange(w, dtype=np.float32), np.arange(h, dtype=np.float32))
        z = np.where(np.isfinite(self.depth) & (self.depth > 0), self.depth, np.nan)
        xyz = np.stack(((u - cx) * z / fx, (v - cy) * z / fy, z), axis=-1)
        return xyz.astype(np.float32)


def save_npz(frame: RGBDFrame, path: str | os.PathLike[str]) -> None:
    """Save a frame (rgb, depth, K, mount) as a compressed npz, atomically."""
    mount = (
        np.array([frame.mount.theta, frame.mount.d, frame.mount.l, frame.mount.h])
        if frame.mount
        else np.full(4, np.nan)
    )
    with atomic_path(Path(path)) as tmp, tmp.open("wb") as handle:
        np.savez_compressed(handle, rgb=frame.rgb, depth=frame.depth, K=frame.K, mount=mount)


def load_npz(path: str | os.PathLike[str]) -> RGBDFrame:
    """Load a frame saved by :func:`save_npz`; a bad file is a :class:`SensorError`."""
    p = Path(path)
    try:
        if p.exists() and not p.is_file():  # a FIFO would block, a device never ends
            what = "a directory" if p.is_dir() else "not a regular file"
            raise SensorError(f"{p}: is {what}, not a frame file")
        with zipfile.ZipFile(p) as archive:  # a zip bomb must not fill the memory
            unpacked = sum(i.file_size for i in archive.infolist())
        if unpacked > MAX_FRAME_BYTES:
            raise SensorError(f"{p}: frame file unpacks to {unpacked} bytes (more than a frame)")
        with np.load(p, allow_pickle=False) as data:
            missing = {"rgb", "depth", "K"} - set(data.files)
            if missing:
                raise SensorError(f"{p}: frame file lacks {sorted(missing)}")
            rgb = np.asarray(data["rgb"])
            depth = np.asarray(data["depth"], dtype=np.float32)
            K = np.asarray(data["K"], dtype=np.float64)
            raw_mount = np.asarray(data["mount"], dtype=np.float64) if "mount" in data else None
    except SensorError:
        raise
    except FileNotFoundError:
        raise SensorError(f"{p}: no such file") from None
    except IsADirectoryError:
        raise SensorError(f"{p}: is a directory, not a frame file") from None
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as err:
        raise SensorError(f"{p}: not a readable frame file ({err})") from None
    if rgb.dtype != np.uint8:
        raise SensorError(f"{p}: rgb must be uint8, got {rgb.dtype}")
    mount = None
    if raw_mount is not None and raw_mount.shape == (4,) and np.all(np.isfinite(raw_mount)):
        mount = Mount(*map(float, raw_mount))
    try:
        return RGBDFrame(rgb=rgb, depth=depth, K=K, mount=mount)
    except SensorError as err:
        raise SensorError(f"{p}: {err}") from None
