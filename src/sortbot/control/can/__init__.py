"""The CAN backend: the paper's modular joints as CANopen CiA 402 drives (docs/can-protocol.md).

python-can and canopen are the optional extra ``can`` (``pip install 'sortbot[can]'``); they
are imported only when a bus is opened, so this package imports without them.
"""

from sortbot.control.can.arm import CanArm
from sortbot.control.can.config import BusConfig, CanArmConfig, GripperConfig, JointConfig
from sortbot.control.can.protocol import JointUnits
from sortbot.control.can.sim_joint import DriveSnapshot, SimJointParams, SimJoints, sim_joints_for

__all__ = [
    "BusConfig",
    "CanArm",
    "CanArmConfig",
    "DriveSnapshot",
    "GripperConfig",
    "JointConfig",
    "JointUnits",
    "SimJointParams",
    "SimJoints",
    "sim_joints_for",
]
