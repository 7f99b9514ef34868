"""What the page's 3-D view draws, computed on the server as plain numbers: the point cloud
(robot frame, millimetres), the arm's joint positions from its kinematic model, the table.
Pure functions over numpy arrays."""

from __future__ import annotations

import base64
import io
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel
from sortbot.planning.kinematics import joint_frames, tcp_pose
from sortbot.scene.frames import kinect_to_robot
from sortbot.sensor.frame import RGBDFrame
from sortbot.web.protocol import Message

#: Points the page gets for one frame: enough to see every object, small enough for 20 fps.
MAX_CLOUD_POINTS = 30_000


def cloud_message(frame: RGBDFrame, max_points: int = MAX_CLOUD_POINTS) -> Message:
    """The frame's valid points in the robot frame (eq. 12), as int16 mm and uint8 RGB, base64.

    Without a camera mount the points stay in the camera frame (``frame`` says which).
    """
    pts: npt.NDArray[np.float64] = frame.points().reshape(-1, 3).astype(np.float64)
    rgb = frame.rgb.reshape(-1, 3)
    valid = np.isfinite(pts).all(axis=1) & (pts[:, 2] > 0)
    pts, rgb = pts[valid], rgb[valid]
    if len(pts) > max_points:  # an even stride keeps the organised image's spread
        keep = np.linspace(0, len(pts) - 1, max_points).astype(np.int64)
        pts, rgb = pts[keep], rgb[keep]
    where = "camera"
    if frame.mount is not None:
        m = frame.mount
        pts = kinect_to_robot(pts, m.theta, m.d, m.l, m.h)
        where = "robot"
    mm = np.clip(np.round(pts * 1000.0), -32768, 32767).astype("<i2")
    return {
        "type": "cloud",
        "frame": where,
        "count": len(mm),
        "xyz": base64.b64encode(mm.tobytes()).decode("ascii"),
        "rgb": base64.b64encode(np.ascontiguousarray(rgb, dtype=np.uint8).tobytes()).decode(
            "ascii"
        ),
    }


def camera_message(rgb: npt.NDArray[np.uint8], quality: int = 80) -> Message:
    """The camera image as a JPEG data URL."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb[..., :3])).save(buf, format="JPEG", quality=quality)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return {"type": "camera", "src": f"data:image/jpeg;base64,{data}"}


def arm_message(model: ArmModel, q: Sequence[float] | npt.NDArray[np.float64]) -> Message:
    """The arm's pose: the column foot, each joint's origin and the tool point, robot frame."""
    q = np.asarray(q, dtype=np.float64)
    frames = joint_frames(model, q)
    points = [[0.0, 0.0, 0.0], [0.0, 0.0, model.mount]]
    points += [[round(float(v), 4) for v in f[:3, 3]] for f in frames]
    tcp = tcp_pose(model, q)
    points.append([round(float(v), 4) for v in tcp[:3, 3]])
    return {"type": "arm", "q": [round(float(v), 4) for v in q], "points": points}


def table_message(
    centre_x: float, size: tuple[float, float], top: float, arm_mount: float
) -> Message:
    """The still parts of the cell: the table top (a box) and the arm's column."""
    return {
        "type": "world",
        "table": {"x": centre_x, "y": 0.0, "depth": size[0], "width": size[1], "top": top},
        "column": {"height": arm_mount, "radius": 0.09},
    }
