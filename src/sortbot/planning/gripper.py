"""A parallel-jaw gripper for the arm: thin prismatic fingers, written as URDF next to the arm.

The xarm gripper in ``pybullet_data`` couples its six joints by ``<mimic>``, which PyBullet
ignores, and its finger collision hulls are ~5 cm thick at the arm's scale: too bulky to reach
between touching fruit. This gripper (the paper's arm has its own end-effector module too) has
a palm and two 12 mm pads on prismatic joints, opening to 13 cm. Sizes here are real metres
(after the arm's scaling); the URDF is written divided by the scale, since PyBullet scales the
whole file.
"""

from __future__ import annotations

import re
from pathlib import Path

PALM = (0.06, 0.17, 0.04)  # x, y, z (m), from the flange out
FINGER = (0.03, 0.012, 0.13)  # x (width), y (thickness), z (length below the palm)
MAX_GAP = 0.13  # m between the pads, fully open
MIN_GAP = 0.004
TCP = 0.15  # m from the flange: 2 cm above the fingertips
FINGER_JOINTS = ("left_finger_joint", "right_finger_joint")


def tip_below_tcp() -> float:
    return PALM[2] + FINGER[2] - TCP


def gripper_urdf(scale: float) -> str:
    """The URDF fragment (links and joints) of the gripper on ``link6``, in unscaled units."""

    def f(v: float) -> str:
        return f"{v / scale:.6f}"

    def box_link(name: str, xyz: str, size: tuple[float, float, float], mass: str, i: str) -> str:
        """A gray box ``size`` centred at ``xyz``, seen and colliding as it is, of ``mass`` and
        inertia ``i`` about each of its axes."""
        origin = f'<origin xyz="{xyz}"/>'
        box = f'<geometry><box size="{f(size[0])} {f(size[1])} {f(size[2])}"/></geometry>'
        return f"""
  <link name="{name}">
    <visual>{origin}{box}
      <material name="GripperGray"><color rgba="0.35 0.35 0.38 1"/></material></visual>
    <collision>{origin}{box}</collision>
    <inertial>{origin}<mass value="{mass}"/><inertia ixx="{i}" ixy="0" ixz="0" iyy="{i}" iyz="0" izz="{i}"/></inertial>
  </link>"""

    finger_z = PALM[2] + FINGER[2] / 2
    parts = [
        box_link("gripper_palm", f"0 0 {f(PALM[2] / 2)}", PALM, "0.3", "0.0005")
        + """
  <joint name="gripper_fix" type="fixed">
    <parent link="link6"/><child link="gripper_palm"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>"""
    ]
    for name, side in (("left", 1.0), ("right", -1.0)):
        y = side * FINGER[1] / 2
        parts.append(
            box_link(f"{name}_finger", f"0 {f(y)} {f(finger_z)}", FINGER, "0.05", "0.00005")
            + f"""
  <joint name="{name}_finger_joint" type="prismatic">
    <parent link="gripper_palm"/><child link="{name}_finger"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 {side:.0f} 0"/>
    <limit lower="{f(MIN_GAP / 2)}" upper="{f(MAX_GAP / 2)}" effort="100" velocity="0.2"/>
  </joint>"""
        )
    return "".join(parts) + "\n"


def arm_with_gripper(arm_urdf: Path, scale: float) -> str:
    """The arm's URDF text with absolute mesh paths and the gripper attached to ``link6``."""
    text = arm_urdf.read_text(encoding="utf-8")
    root = arm_urdf.parent
    text = re.sub(
        r'filename="package://([^"]+)"',
        lambda m: f'filename="{(root / m.group(1)).as_posix()}"',
        text,
    )
    end = text.rindex("</robot>")
    return text[:end] + gripper_urdf(scale) + text[end:]


def write_arm_urdf(folder: Path, arm_urdf: Path, scale: float) -> Path:
    """Write the arm-with-gripper URDF into ``folder`` (a temporary folder) and return its path."""
    path = folder / f"sortbot_arm_{scale:.3f}.urdf"
    path.write_text(arm_with_gripper(arm_urdf, scale), encoding="utf-8")
    return path
