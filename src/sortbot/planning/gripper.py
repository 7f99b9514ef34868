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

    palm_z = PALM[2] / 2
    finger_z = PALM[2] + FINGER[2] / 2
    parts = [
        f"""
  <link name="gripper_palm">
    <visual><origin xyz="0 0 {f(palm_z)}"/><geometry><box size="{f(PALM[0])} {f(PALM[1])} {f(PALM[2])}"/></geometry>
      <material name="GripperGray"><color rgba="0.35 0.35 0.38 1"/></material></visual>
    <collision><origin xyz="0 0 {f(palm_z)}"/><geometry><box size="{f(PALM[0])} {f(PALM[1])} {f(PALM[2])}"/></geometry></collision>
    <inertial><origin xyz="0 0 {f(palm_z)}"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="gripper_fix" type="fixed">
    <parent link="link6"/><child link="gripper_palm"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>"""
    ]
    for name, side in (("left", 1.0), ("right", -1.0)):
        y = side * FINGER[1] / 2
        parts.append(
            f"""
  <link name="{name}_finger">
    <visual><origin xyz="0 {f(y)} {f(finger_z)}"/><geometry><box size="{f(FINGER[0])} {f(FINGER[1])} {f(FINGER[2])}"/></geometry>
      <material name="GripperGray"><color rgba="0.35 0.35 0.38 1"/></material></visual>
    <collision><origin xyz="0 {f(y)} {f(finger_z)}"/><geometry><box size="{f(FINGER[0])} {f(FINGER[1])} {f(FINGER[2])}"/></geometry></collision>
    <inertial><origin xyz="0 {f(y)} {f(finger_z)}"/><mass value="0.05"/><inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/></inertial>
  </link>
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
