"""The manipulator control node's interface (Section II-B): one protocol, several backends.

A backend (``control.sim`` for PyBullet, ``control.can`` for the modular joints on a CAN bus)
turns the planner's sampled joint segments into joint position commands streamed at a fixed
rate, and reports what happened as frozen values.

Contract every backend keeps:

- Lifecycle: ``__init__`` stores configuration only; ``setup()`` connects and enables the
  drives; ``shutdown()`` disables them and releases the bus/simulator. The backend is a
  context manager (``with Backend(...) as arm:``) that calls both. ``shutdown()`` is idempotent.
- Units: radians, rad/s, seconds. Joint order is ``joint_names``, which a segment must match
  exactly.
- ``execute(segment)`` blocks until the segment is done or has failed. It streams
  ``segment.positions[k]`` at ``k * segment.period`` (the backend may interpolate between
  samples to its own bus/physics rate). It does not raise for failures of the motion itself
  (fault, estop, tracking, collision, slipped grasp): it returns an ``ExecutionResult`` with
  ``ok=False`` and the ``kind``. It raises ``ControlError`` only for misuse: ``not_ready``
  (not set up) or ``invalid`` (joint names differ, the first sample is far from the measured
  position, or a sample is outside the joint limits).
- ``gripper(command)`` opens or closes and blocks until done; same result convention.
- ``execute_plan(plan)`` runs the plan's steps in order and stops at the first failure
  (``run_steps`` below is the shared implementation).
- ``stop()`` is the emergency stop: it may be called from another thread at any time, halts
  motion at once (holding position or braking), makes any running ``execute`` return with
  kind ``estop``, and latches: ``status.state`` stays ``"estop"`` until ``reset()``.
- ``status`` never blocks and never raises.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from types import TracebackType
from typing import Literal, Protocol, Self, runtime_checkable

from sortbot.control.errors import ControlFailureKind
from sortbot.planning.segment import GripperCommand, GripperEvent, JointSegment, Plan, Step

DriveState = Literal["disabled", "enabled", "fault", "estop"]


@dataclass(frozen=True)
class JointState:
    """Measured joint positions (rad) and velocities (rad/s) at ``stamp`` seconds."""

    names: tuple[str, ...]
    positions: tuple[float, ...]
    velocities: tuple[float, ...]
    stamp: float

    def __post_init__(self) -> None:
        if not len(self.names) == len(self.positions) == len(self.velocities):
            raise ValueError("joint state: names, positions and velocities differ in length")


@dataclass(frozen=True)
class ManipulatorStatus:
    """The drives' state; ``message`` says why when it is ``fault`` or ``estop``."""

    state: DriveState
    message: str = ""
    holding: int | None = None  # the object id held by the gripper, when the backend knows it


@dataclass(frozen=True)
class ExecutionResult:
    """What one segment or gripper command did: ``ok``, or the failure ``kind`` and why."""

    label: str
    ok: bool
    final: JointState
    elapsed_s: float  # seconds of (simulated or real) motion time
    kind: ControlFailureKind | None = None
    message: str = ""
    object_id: int | None = None

    def __post_init__(self) -> None:
        if self.ok != (self.kind is None):
            raise ValueError("execution result: a failure needs a kind, a success has none")


@dataclass(frozen=True)
class PlanResult:
    """The results of a plan's steps up to and including the first failure."""

    results: tuple[ExecutionResult, ...]

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.results)

    @property
    def failure(self) -> ExecutionResult | None:
        return next((r for r in self.results if not r.ok), None)

    @property
    def elapsed_s(self) -> float:
        return sum(r.elapsed_s for r in self.results)


@runtime_checkable
class Manipulator(Protocol):
    """A 6-DOF arm with a gripper that streams joint positions (see the module docstring)."""

    @property
    def joint_names(self) -> tuple[str, ...]: ...

    @property
    def status(self) -> ManipulatorStatus: ...

    def setup(self) -> None: ...

    def shutdown(self) -> None: ...

    def __enter__(self) -> Self: ...

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None: ...

    def read_joints(self) -> JointState: ...

    def execute(self, segment: JointSegment) -> ExecutionResult: ...

    def execute_plan(self, plan: Plan) -> PlanResult: ...

    def gripper(self, command: GripperCommand, object_id: int | None = None) -> ExecutionResult: ...

    def stop(self) -> None: ...

    def reset(self) -> None: ...


def _run(
    steps: Sequence[Step],
    execute: Callable[[JointSegment], ExecutionResult],
    grip: Callable[[GripperEvent], ExecutionResult],
) -> PlanResult:
    """Segments through ``execute`` and gripper events through ``grip``, in order, stopping
    after the first failure."""
    results: list[ExecutionResult] = []
    for step in steps:
        result = grip(step) if isinstance(step, GripperEvent) else execute(step)
        results.append(result)
        if not result.ok:
            break
    return PlanResult(tuple(results))


def run_steps(arm: Manipulator, steps: Sequence[Step]) -> PlanResult:
    """Run segments and gripper events in order, stopping after the first failure."""
    return _run(
        steps,
        arm.execute,
        lambda e: replace(arm.gripper(e.command, e.object_id), label=e.label),
    )


class WidthGripper(Protocol):
    """An arm whose gripper closes to a planned width (the simulator, the CAN twin)."""

    def execute(self, segment: JointSegment) -> ExecutionResult: ...

    def operate_gripper(
        self, command: GripperCommand, object_id: int | None, width: float | None, label: str
    ) -> ExecutionResult: ...


def run_plan(arm: WidthGripper, plan: Plan) -> PlanResult:
    """Run a plan's steps in order, the gripper to each event's width, stopping at the first
    failure."""
    return _run(
        plan.steps,
        arm.execute,
        lambda e: arm.operate_gripper(e.command, e.object_id, e.width, e.label),
    )
