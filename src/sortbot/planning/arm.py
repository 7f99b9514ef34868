"""The arm's kinematic model: the xarm6 of ``pybullet_data``, scaled and on a column.

Reach: with its base at the robot-frame origin on the floor and the table top 0.625 m above
it, the stock xarm6 (~0.7 m reach, shoulder 0.27 m up) cannot get over the baskets at
y = ±0.4 m. Scaling it alone (a 1.6x arm reaches them) is not enough: its shoulder stays below
the table top and the upper arm's housing hits the table's near edge (x = 0.10 m). So the arm
is, like the paper's modular WUSTER arm, a larger arm on a column: the xarm6 loaded with a
uniform ``globalScaling`` of :data:`ARM_SCALE` on a :data:`ARM_MOUNT` m column whose foot is the
arm's base (the robot-frame origin, contracts §1; every scene file stays valid). Lengths and
the gripper's opening (11.5 cm, for the 9.5 cm apples) scale; joint limits stay as in the URDF;
velocity limits are divided by the scale so the tool keeps the stock arm's Cartesian speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import defusedxml.ElementTree as SafeET
import numpy as np
import numpy.typing as npt

from sortbot.errors import require
from sortbot.planning import gripper
from sortbot.planning.errors import PlanningError
from sortbot.workcell import WORKCELL

FloatArray = npt.NDArray[np.float64]

ARM_URDF = "xarm/xarm6_robot.urdf"  # relative to pybullet_data; the gripper is ours
ARM_SCALE = 1.4
ARM_MOUNT = WORKCELL.arm.column  # m: the column from the floor to the xarm6's own base
ARM_JOINTS = ("joint1", "joint2", "joint3", "joint4", "joint5", "joint6")
GRIPPER_JOINTS = gripper.FINGER_JOINTS


def _rpy_matrix(roll: float, pitch: float, yaw: float) -> FloatArray:
    cr, sr, cp, sp, cy, sy = (
        math.cos(roll),
        math.sin(roll),
        math.cos(pitch),
        math.sin(pitch),
        math.cos(yaw),
        math.sin(yaw),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


@dataclass(frozen=True, eq=False)
class ArmModel:
    """Joint frames (parent → joint, at q = 0), axes, limits and the tool of a serial arm."""

    joint_names: tuple[str, ...]
    origins: FloatArray  # (n, 4, 4)
    axes: FloatArray  # (n, 3), in the joint frame
    lower: FloatArray  # rad
    upper: FloatArray
    max_velocity: FloatArray  # rad/s
    max_acceleration: FloatArray  # rad/s^2
    max_jerk: FloatArray  # rad/s^3
    tcp_offset: float  # m along the last link's z axis
    scale: float = 1.0
    urdf: str = ARM_URDF
    mount: float = 0.0  # m of column under the URDF's base (already in ``origins[0]``)
    home: FloatArray = field(default_factory=lambda: np.zeros(6))
    z_axes: tuple[bool, ...] = field(init=False)  # joints turning about their frame's +z

    def __post_init__(self) -> None:
        z = tuple(bool(np.allclose(a, (0.0, 0.0, 1.0))) for a in self.axes)
        object.__setattr__(self, "z_axes", z)

    @property
    def dof(self) -> int:
        return len(self.joint_names)

    @property
    def shoulder(self) -> FloatArray:
        """Position of the second joint's axis at q = 0 (reach is measured from here)."""
        return np.asarray(self.origins[0][:3, 3] + self.origins[0][:3, :3] @ self.origins[1][:3, 3])

    @property
    def reach(self) -> float:
        """An upper bound of the distance from the shoulder to the tool centre point."""
        lengths = [float(np.linalg.norm(o[:3, 3])) for o in self.origins[2:]]
        return sum(lengths) + self.tcp_offset

    # Gripper geometry (real metres).
    @property
    def gap_open(self) -> float:
        return gripper.MAX_GAP

    @property
    def tip_below_tcp(self) -> float:
        return gripper.tip_below_tcp()

    @property
    def finger_width(self) -> float:
        return gripper.FINGER[0]

    @property
    def finger_thickness(self) -> float:
        return gripper.FINGER[1]

    def finger_position(self, gap: float | None) -> float:
        """Each finger joint's position (m, half the gap) for ``gap`` between the pads."""
        g = gripper.MAX_GAP if gap is None else gap
        return min(max(g, gripper.MIN_GAP), gripper.MAX_GAP) / 2.0


def arm_from_urdf(
    text: str,
    *,
    scale: float = 1.0,
    mount: float = 0.0,
    joints: tuple[str, ...] = ARM_JOINTS,
    acceleration: float = 4.0,
    jerk: float = 40.0,
    velocity_fraction: float = 0.6,
) -> ArmModel:
    """The kinematic model of ``joints`` (a serial chain) from URDF text, scaled uniformly.

    Velocity limits are the URDF's times ``velocity_fraction`` divided by ``scale`` (the tool's
    speed stays that of the unscaled arm); acceleration and jerk limits are per joint, rad/s^2
    and rad/s^3.
    """
    if scale <= 0.0:
        raise PlanningError("invalid", f"arm scale must be > 0, got {scale}")
    root = SafeET.fromstring(text)
    found = {j.get("name"): j for j in root.findall("joint")}  # not <transmission> joints
    origins, axes, lower, upper, vel = [], [], [], [], []
    for name in joints:
        elem = found.get(name)
        if elem is None:
            raise PlanningError("invalid", f"the URDF has no joint {name!r}")
        origin = elem.find("origin")
        xyz = [
            float(v)
            for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()
        ]
        rpy = [
            float(v)
            for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()
        ]
        frame = np.eye(4)
        frame[:3, :3] = _rpy_matrix(*rpy)
        frame[:3, 3] = np.asarray(xyz) * scale
        origins.append(frame)
        axis = elem.find("axis")
        axes.append(
            [float(v) for v in (axis.get("xyz", "1 0 0") if axis is not None else "1 0 0").split()]
        )
        limit = elem.find("limit")
        if limit is None:
            raise PlanningError("invalid", f"joint {name!r} has no limits")
        lower.append(float(limit.get("lower", "0")))
        upper.append(float(limit.get("upper", "0")))
        vel.append(float(limit.get("velocity", "1")) * velocity_fraction / scale)
    origins[0][2, 3] += mount
    n = len(joints)
    return ArmModel(
        joint_names=joints,
        origins=np.asarray(origins),
        axes=np.asarray(axes, dtype=np.float64),
        lower=np.asarray(lower),
        upper=np.asarray(upper),
        max_velocity=np.asarray(vel),
        max_acceleration=np.full(n, acceleration),
        max_jerk=np.full(n, jerk),
        tcp_offset=gripper.TCP,
        scale=scale,
        urdf=ARM_URDF,
        mount=mount,
    )


def pybullet_data_path() -> Path:
    """The folder of ``pybullet_data`` (the arm's URDF and meshes)."""
    return Path(require("pybullet_data", "sim", "the arm model").getDataPath())


def write_urdf(model: ArmModel, folder: Path) -> Path:
    """Write the arm with its gripper as URDF into ``folder``; load it with ``globalScaling``
    = ``model.scale`` at base position (0, 0, ``model.mount``)."""
    return gripper.write_arm_urdf(folder, pybullet_data_path() / model.urdf, model.scale)


#: A ready pose clear of the table: the tool at (0.30, 0, 1.05) pointing down.
HOME_JOINTS = (0.0, -0.815, -1.030, 0.0, 1.845, 0.0)


def xarm6(scale: float = ARM_SCALE, mount: float = ARM_MOUNT) -> ArmModel:
    """The scaled xarm6 of ``pybullet_data`` on its column, with its ready pose as home."""
    text = (pybullet_data_path() / ARM_URDF).read_text(encoding="utf-8")
    model = arm_from_urdf(text, scale=scale, mount=mount)
    return replace(model, home=np.asarray(HOME_JOINTS, dtype=np.float64))
