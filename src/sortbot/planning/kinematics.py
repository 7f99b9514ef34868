"""Forward kinematics and the geometric Jacobian of a serial arm: pure numpy functions."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel

FloatArray = npt.NDArray[np.float64]


def _axis_rotation(axis: FloatArray, angle: float) -> FloatArray:
    # Rodrigues' formula for a unit axis.
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    return np.array(
        [
            [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
        ]
    )


def joint_frames(model: ArmModel, q: Sequence[float] | FloatArray) -> FloatArray:
    """World frames (n, 4, 4) of each joint's child link at joint positions ``q``."""
    if all(model.z_axes):
        # Each joint: its origin turned about z by q, then chained (one matmul per joint).
        qa = np.asarray(q, dtype=np.float64)
        cq, sq = np.cos(qa)[:, None], np.sin(qa)[:, None]
        o = model.origins
        local = o.copy()
        local[:, :3, 0] = cq * o[:, :3, 0] + sq * o[:, :3, 1]
        local[:, :3, 1] = cq * o[:, :3, 1] - sq * o[:, :3, 0]
        chain = np.empty((model.dof, 4, 4))
        chain[0] = local[0]
        for i in range(1, model.dof):
            np.matmul(chain[i - 1], local[i], out=chain[i])
        return chain
    frames = np.empty((model.dof, 4, 4))
    current = np.eye(4)
    for i in range(model.dof):
        current = current @ model.origins[i]
        angle = float(q[i])
        if model.z_axes[i]:  # the usual case: turn the x and y columns about z
            c, s = math.cos(angle), math.sin(angle)
            x, y = current[:3, 0].copy(), current[:3, 1].copy()
            current[:3, 0] = c * x + s * y
            current[:3, 1] = c * y - s * x
        else:
            current[:3, :3] = current[:3, :3] @ _axis_rotation(model.axes[i], angle)
        frames[i] = current
    return frames


def tcp_pose(model: ArmModel, q: Sequence[float] | FloatArray) -> FloatArray:
    """The tool centre point's world frame (4, 4): the last link moved ``tcp_offset`` along z."""
    last: FloatArray = joint_frames(model, q)[-1]
    out: FloatArray = last.copy()
    out[:3, 3] = last[:3, 3] + last[:3, 2] * model.tcp_offset
    return out


def jacobian(model: ArmModel, q: Sequence[float] | FloatArray) -> tuple[FloatArray, FloatArray]:
    """The tool pose (4, 4) and the geometric Jacobian (6, n): rows vx vy vz wx wy wz."""
    frames = joint_frames(model, q)
    tool = frames[-1][:3, 3] + frames[-1][:3, 2] * model.tcp_offset
    if all(model.z_axes):  # each joint turns about its frame's z column
        axes = frames[:, :3, 2].T  # (3, n)
    else:
        axes = np.einsum("nij,nj->ni", frames[:, :3, :3], model.axes).T
    lever = tool[:, None] - frames[:, :3, 3].T  # (3, n)
    jac = np.empty((6, model.dof))
    # The cross product axis x lever, written out (np.cross costs more than the rest here).
    jac[0] = axes[1] * lever[2] - axes[2] * lever[1]
    jac[1] = axes[2] * lever[0] - axes[0] * lever[2]
    jac[2] = axes[0] * lever[1] - axes[1] * lever[0]
    jac[3:] = axes
    pose = frames[-1].copy()
    pose[:3, 3] = tool
    return pose, jac


def top_down(x: float, y: float, z: float, yaw: float) -> FloatArray:
    """A tool frame at (x, y, z) pointing straight down, its closing (y) axis at ``yaw``.

    >>> r = top_down(0.3, 0.0, 0.7, 0.0)[:3, :3]
    >>> r[:, 2].tolist(), float(np.linalg.det(r))
    ([0.0, 0.0, -1.0], 1.0)
    """
    c, s = math.cos(yaw), math.sin(yaw)
    pose = np.eye(4)
    # y along the yaw, z down, x = y × z (a right-handed frame).
    pose[:3, 0] = (-s, c, 0.0)
    pose[:3, 1] = (c, s, 0.0)
    pose[:3, 2] = (0.0, 0.0, -1.0)
    pose[:3, 3] = (x, y, z)
    return pose


def pose_error(current: FloatArray, target: FloatArray) -> FloatArray:
    """The 6-vector (position error, rotation error as axis·angle) from ``current`` to ``target``."""
    dp = target[:3, 3] - current[:3, 3]
    r = target[:3, :3] @ current[:3, :3].T
    angle = math.acos(max(-1.0, min(1.0, (float(np.trace(r)) - 1.0) / 2.0)))
    if angle < 1e-9:
        dw = np.zeros(3)
    else:
        v = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
        if angle > math.pi - 1e-6:
            # Near a half turn: the axis from the symmetric part.
            w, vecs = np.linalg.eigh((r + r.T) / 2.0)
            dw = vecs[:, int(np.argmax(w))] * angle
        else:
            dw = v * (angle / (2.0 * math.sin(angle)))
    return np.concatenate([dp, dw])


def joint_frames_batch(model: ArmModel, qs: FloatArray) -> FloatArray:
    """World frames (m, n, 4, 4) of each joint's child link at each row of ``qs`` (m, n).

    The same frames as :func:`joint_frames`, for a whole trajectory at once.
    """
    qs = np.asarray(qs, dtype=np.float64)
    m = len(qs)
    frames = np.empty((m, model.dof, 4, 4))
    current = np.broadcast_to(np.eye(4), (m, 4, 4)).copy()
    for i in range(model.dof):
        current = current @ model.origins[i]
        if model.z_axes[i]:
            c, s = np.cos(qs[:, i])[:, None], np.sin(qs[:, i])[:, None]
            x, y = current[:, :3, 0].copy(), current[:, :3, 1].copy()
            current[:, :3, 0] = c * x + s * y
            current[:, :3, 1] = c * y - s * x
        else:
            rot = np.stack([_axis_rotation(model.axes[i], float(a)) for a in qs[:, i]])
            current[:, :3, :3] = current[:, :3, :3] @ rot
        frames[:, i] = current
    return frames
