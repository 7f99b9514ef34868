"""The robot's self-filter: the points of a frame that lie on the arm itself, at its current
joint positions, are removed before perception (as ROS's ``robot_self_filter`` and MoveIt's
occupancy map updater do), so the arm never shows up in the semantic map and nothing else is
cut away: objects anywhere on the table and containers over its edges stay whole.

Each link is the box that bounds its collision mesh in the link's own frame (the xarm6's
meshes, at the arm's scale), the gripper its palm and fingers opened fully, the column its
cylinder's box; every box is dilated by ``margin``. A point is on the arm when it lies inside
one of them, each box placed by forward kinematics at the joint positions.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import defusedxml.ElementTree as SafeET
import numpy as np
import numpy.typing as npt

from sortbot.planning import gripper
from sortbot.planning.arm import ArmModel, pybullet_data_path
from sortbot.planning.kinematics import joint_frames
from sortbot.robot.errors import RobotError
from sortbot.scene.frames import kinect_to_robot
from sortbot.sensor.frame import RGBDFrame

FloatArray = npt.NDArray[np.float64]

SELF_MARGIN = 0.03  # m the arm's boxes grow by (depth noise, the meshes' convex pieces)
COLUMN_RADIUS = 0.09  # m, the column the simulator stands the arm on


@dataclass(frozen=True)
class LinkBox:
    """An axis-aligned box ``lo``..``hi`` in the frame of link ``link`` (-1: the arm's base,
    i: the child link of joint i)."""

    link: int
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]


@functools.cache
def arm_boxes(model: ArmModel) -> tuple[LinkBox, ...]:
    """The boxes of the arm's links, gripper and column (undilated), from its URDF's meshes."""
    urdf = pybullet_data_path() / model.urdf
    try:
        root = SafeET.fromstring(urdf.read_text(encoding="utf-8"))
    except (OSError, SafeET.ParseError) as err:
        raise RobotError(f"{urdf}: cannot read the arm's geometry ({err})") from None
    joints = {j.get("name"): j for j in root.findall("joint")}
    links = {link.get("name"): link for link in root.findall("link")}
    first = joints[model.joint_names[0]].find("parent") if model.joint_names[0] in joints else None
    chain: list[str | None] = [first.get("link") if first is not None else None]
    for joint in model.joint_names:
        child = joints[joint].find("child") if joint in joints else None
        chain.append(child.get("link") if child is not None else None)
    boxes = []
    for index, link_name in enumerate(chain, start=-1):
        link = links.get(link_name)
        if link is None:
            raise RobotError(f"{urdf}: no link for joint {index + 1} of the arm")
        vertices = np.concatenate(
            [_mesh_vertices(urdf.parent, m.get("filename", "")) for m in link.iter("mesh")]
            or [np.zeros((1, 3))]
        )
        v = vertices * model.scale
        boxes.append(LinkBox(index, _t3(v.min(axis=0)), _t3(v.max(axis=0))))
    # The gripper on the last link (real metres): the palm, then the fingers opened fully.
    reach = gripper.MAX_GAP / 2 + gripper.FINGER[1]
    half_x = max(gripper.PALM[0], gripper.FINGER[0]) / 2
    half_y = max(gripper.PALM[1] / 2, reach)
    top = gripper.PALM[2] + gripper.FINGER[2]
    boxes.append(LinkBox(model.dof - 1, (-half_x, -half_y, 0.0), (half_x, half_y, top)))
    if model.mount > 0.0:  # the column under the base, in the base frame (its top at 0)
        r = COLUMN_RADIUS
        boxes.append(LinkBox(-1, (-r, -r, -model.mount), (r, r, 0.0)))
    return tuple(boxes)


def link_frames(model: ArmModel, q: Sequence[float] | FloatArray) -> FloatArray:
    """World frames (dof + 1, 4, 4): the base link's, then each joint's child link's."""
    base = np.eye(4)
    base[2, 3] = model.mount
    return np.concatenate([base[None], joint_frames(model, q)])


def on_arm(
    points: npt.ArrayLike,
    model: ArmModel,
    q: Sequence[float] | FloatArray,
    margin: float = SELF_MARGIN,
) -> npt.NDArray[np.bool_]:
    """Mask of the robot-frame ``points`` (N, 3) inside the arm's boxes dilated by ``margin``."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    frames = link_frames(model, q)
    placed = []  # each box: its frame, dilated bounds, and its bounds in the robot frame
    for box in arm_boxes(model):
        frame = frames[box.link + 1]
        lo, hi = np.asarray(box.lo) - margin, np.asarray(box.hi) + margin
        corners = np.stack(np.meshgrid(*zip(lo, hi, strict=True), indexing="ij"), -1)
        world = corners.reshape(-1, 3) @ frame[:3, :3].T + frame[:3, 3]
        placed.append((frame, lo, hi, world.min(0), world.max(0)))
    # Only points within the bounds of all boxes can be on the arm: one pass, axis by axis.
    low = np.min([p[3] for p in placed], axis=0)
    high = np.max([p[4] for p in placed], axis=0)
    near = np.arange(len(pts))
    for axis in range(3):
        c = pts[near, axis]
        near = near[(c >= low[axis]) & (c <= high[axis])]
    hit = np.zeros(len(pts), dtype=bool)
    candidates = pts[near]
    for frame, lo, hi, wlo, whi in placed:
        inside = np.all((candidates >= wlo) & (candidates <= whi), axis=1)
        local = (candidates[inside] - frame[:3, 3]) @ frame[:3, :3]  # into the link frame
        hit[near[inside][np.all((local >= lo) & (local <= hi), axis=1)]] = True
    return hit


def remove_arm(
    frame: RGBDFrame, model: ArmModel, q: Sequence[float] | FloatArray, margin: float = SELF_MARGIN
) -> RGBDFrame:
    """The frame with the depth of every pixel on the arm invalidated (0), the rest kept."""
    if frame.mount is None:
        return frame
    m = frame.mount
    pts = np.nan_to_num(frame.points().reshape(-1, 3))
    robot = kinect_to_robot(pts, m.theta, m.d, m.l, m.h)
    arm = on_arm(robot, model, q, margin).reshape(frame.depth.shape)
    depth = np.where(arm, 0.0, frame.depth).astype(np.float32)
    return replace(frame, depth=depth)


def _mesh_vertices(folder: Path, filename: str) -> FloatArray:
    # package://xarm_description/... is relative to pybullet_data's xarm folder.
    path = folder / filename.removeprefix("package://")
    if path.suffix.lower() != ".obj":
        return np.zeros((0, 3))  # visual STL meshes: the collision meshes are the .obj ones
    try:
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError as err:
        raise RobotError(f"{path}: cannot read the arm's mesh ({err})") from None
    rows = [line.split()[1:4] for line in lines if line.startswith("v ")]
    return np.asarray(rows, dtype=np.float64).reshape(-1, 3)


def _t3(v: FloatArray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))
