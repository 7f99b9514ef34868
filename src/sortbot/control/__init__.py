"""The manipulator control node: the ``Manipulator`` protocol and its backends (sim, CAN)."""

from sortbot.control.base import (
    ExecutionResult,
    JointState,
    Manipulator,
    ManipulatorStatus,
    PlanResult,
    run_steps,
)
from sortbot.control.errors import CONTROL_FAILURE_KINDS, ControlError, ControlFailureKind

__all__ = [
    "CONTROL_FAILURE_KINDS",
    "ControlError",
    "ControlFailureKind",
    "ExecutionResult",
    "JointState",
    "Manipulator",
    "ManipulatorStatus",
    "PlanResult",
    "run_steps",
]
