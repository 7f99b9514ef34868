"""Configuration of the CAN arm: the bus, each joint module and the gripper module."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from sortbot.control.can.protocol import JointUnits

REAL_INTERFACES: tuple[str, ...] = ("socketcan", "pcan", "slcan", "kvaser", "gs_usb", "canalystii")


@dataclass(frozen=True)
class BusConfig:
    """How to open the bus: python-can's ``interface``, ``channel`` and ``bitrate``.

    ``interface="virtual"`` is python-can's in-process bus (tests, the simulated joints); a
    USB-CAN adapter is ``socketcan`` (``can0``, brought up with ``ip link``), ``pcan``
    (``PCAN_USBBUS1``) or ``slcan`` (a serial port such as ``/dev/ttyACM0``).
    """

    interface: str = "socketcan"
    channel: str = "can0"
    bitrate: int = 1_000_000


@dataclass(frozen=True)
class JointConfig:
    """One modular joint: its CANopen node id, reducer and encoder, limits (rad, rad/s)."""

    name: str
    node_id: int
    lower: float
    upper: float
    max_velocity: float = 2.0
    gear_ratio: float = 100.0
    counts_per_rev: int = 4096
    zero_counts: int = 0
    direction: int = 1

    def __post_init__(self) -> None:
        if not 1 <= self.node_id <= 127:
            raise ValueError(f"joint {self.name!r}: node id must be 1..127, got {self.node_id}")
        if not self.lower < self.upper:
            raise ValueError(f"joint {self.name!r}: lower limit must be below upper")
        if self.max_velocity <= 0.0:
            raise ValueError(f"joint {self.name!r}: max_velocity must be > 0")
        _ = self.units  # validates gear ratio, counts and direction

    @property
    def units(self) -> JointUnits:
        return JointUnits(self.gear_ratio, self.counts_per_rev, self.zero_counts, self.direction)


@dataclass(frozen=True)
class GripperConfig:
    """The gripper module: a position drive whose open and closed positions are in rad."""

    joint: JointConfig
    open_position: float
    closed_position: float
    speed: float = 1.5  # rad/s of the finger drive


def _default_joints() -> tuple[JointConfig, ...]:
    # Node ids 1..6 along the chain; limits of a typical 6-DOF modular arm (xarm6-like).
    turn = 2 * math.pi
    limits = (
        (-turn, turn),
        (-2.06, 2.09),
        (-3.93, 0.19),
        (-turn, turn),
        (-1.69, math.pi),
        (-turn, turn),
    )
    return tuple(
        JointConfig(f"joint{i}", i, lo, hi, max_velocity=math.pi)
        for i, (lo, hi) in enumerate(limits, start=1)
    )


def _default_gripper() -> GripperConfig:
    finger = JointConfig("gripper", 7, -0.05, 0.9, max_velocity=2.0, gear_ratio=50.0)
    return GripperConfig(finger, open_position=0.85, closed_position=0.0)


@dataclass(frozen=True)
class CanArmConfig:
    """Everything ``CanArm`` needs; defaults suit the simulated joints on a virtual bus."""

    bus: BusConfig = field(default_factory=BusConfig)
    joints: tuple[JointConfig, ...] = field(default_factory=_default_joints)
    gripper: GripperConfig = field(default_factory=_default_gripper)
    cycle_period: float = 0.01  # s between SYNCs: the streaming rate
    heartbeat_period: float = 0.05  # s, each drive's producer heartbeat (0x1017)
    heartbeat_timeout: float = 0.5  # s without heartbeat or feedback → the node is lost
    sdo_timeout: float = 1.0  # s per SDO request during setup
    enable_timeout: float = 2.0  # s for all drives to reach Operation Enabled
    following_error: float = 0.1  # rad between command and feedback → tracking failure
    start_tolerance: float = 0.05  # rad between a segment's first sample and the measured pose
    settle_tolerance: float = 0.01  # rad from the goal for a segment to count as reached
    settle_timeout: float = 1.0  # s after the last sample to reach the goal
    quick_stop_deceleration: float = 20.0  # rad/s² of the drives' quick stop ramp

    def __post_init__(self) -> None:
        ids = [j.node_id for j in self.joints] + [self.gripper.joint.node_id]
        if len(set(ids)) != len(ids):
            raise ValueError(f"CAN arm: node ids must be distinct, got {ids}")
        names = [j.name for j in self.joints] + [self.gripper.joint.name]
        if len(set(names)) != len(names):
            raise ValueError(f"CAN arm: joint names must be distinct, got {names}")
        if self.cycle_period <= 0.0 or self.heartbeat_period <= 0.0:
            raise ValueError("CAN arm: cycle_period and heartbeat_period must be > 0")
        if self.heartbeat_timeout <= self.heartbeat_period:
            raise ValueError("CAN arm: heartbeat_timeout must exceed heartbeat_period")

    @property
    def modules(self) -> tuple[JointConfig, ...]:
        """The joints and then the gripper: every drive on the bus."""
        return (*self.joints, self.gripper.joint)


def config_for_arm(
    joint_names: tuple[str, ...],
    lower: tuple[float, ...],
    upper: tuple[float, ...],
    max_velocity: tuple[float, ...],
    bus: BusConfig,
) -> CanArmConfig:
    """A CAN arm whose modules 1..n are the planner's joints (names, limits, speeds) and
    whose gripper is module n + 1, on ``bus`` (other fields: ``dataclasses.replace``).

    >>> c = config_for_arm(("j1",), (-1.0,), (1.0,), (2.0,), BusConfig("virtual", "x"))
    >>> [(j.name, j.node_id, j.lower, j.max_velocity) for j in c.modules]
    [('j1', 1, -1.0, 2.0), ('gripper', 2, -0.05, 2.0)]
    """
    if not len(joint_names) == len(lower) == len(upper) == len(max_velocity):
        raise ValueError("CAN arm: names, limits and velocities differ in length")
    joints = tuple(
        JointConfig(name, i, lo, hi, max_velocity=v)
        for i, (name, lo, hi, v) in enumerate(
            zip(joint_names, lower, upper, max_velocity, strict=True), start=1
        )
    )
    grip = _default_gripper()
    grip = replace(grip, joint=replace(grip.joint, node_id=len(joints) + 1))
    return CanArmConfig(bus=bus, joints=joints, gripper=grip)
