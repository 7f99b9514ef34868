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

#: Points the page gets for one frame. Software WebGL (headless Chromium, SwiftShader) pays per
#: point: on a loaded 2-core machine 8,000 drew 18-24 fps, 15,000 17-20, 30,000 9-16 (docs/web.md).
MAX_CLOUD_POINTS = 12_000
#: Share of those kept for what stands above the table (objects, containers): the table top is
#: drawn as a box anyway, its points only need to show where the camera saw it.
ABOVE_SHARE = 0.7


def cloud_message(
    frame: RGBDFrame,
    max_points: int = MAX_CLOUD_POINTS,
    workspace: tuple[tuple[float, float], tuple[float, float]] | None = None,
    table_top: float | None = None,
) -> Message:
    """The frame's valid points in the robot frame (eq. 12), as int16 mm and uint8 RGB, base64.

    ``workspace`` (robot-frame x and y ranges) drops the floor and walls around the cell;
    ``table_top`` (m) gives the points above it :data:`ABOVE_SHARE` of ``max_points``.
    Without a camera mount the points stay in the camera frame (``frame`` says which).
    """
    pts: npt.NDArray[np.float64] = frame.points().reshape(-1, 3).astype(np.float64)
    rgb = frame.rgb.reshape(-1, 3)
    valid = np.isfinite(pts).all(axis=1) & (pts[:, 2] > 0)
    pts, rgb = pts[valid], rgb[valid]
    where = "camera"
    if frame.mount is not None:
        m = frame.mount
        pts = kinect_to_robot(pts, m.theta, m.d, m.l, m.h)
        where = "robot"
        if workspace is not None:
            (x0, x1), (y0, y1) = workspace
            inside = (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
            pts, rgb = pts[inside], rgb[inside]
    if where == "robot" and table_top is not None:
        above = pts[:, 2] > table_top + 0.01
        n_above = min(int(above.sum()), int(max_points * ABOVE_SHARE))
        keep = np.concatenate(
            [
                _spread(np.flatnonzero(above), n_above),
                _spread(np.flatnonzero(~above), max_points - n_above),
            ]
        )
    else:
        keep = _spread(np.arange(len(pts)), max_points)
    pts, rgb = pts[keep], rgb[keep]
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


def _spread(index: npt.NDArray[np.int64], n: int) -> npt.NDArray[np.int64]:
    """At most ``n`` of ``index``, evenly spread (an organised image keeps its coverage).

    >>> _spread(np.arange(10), 3).tolist()
    [0, 4, 9]
    """
    if len(index) <= n:
        return index
    picked: npt.NDArray[np.int64] = index[np.linspace(0, len(index) - 1, n).astype(np.int64)]
    return picked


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
