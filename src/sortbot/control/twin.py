"""A simulated twin that follows another arm's encoders: the CAN arm moves, the world follows.

The CAN backend (:class:`~sortbot.control.can.CanArm`) drives joint modules, real or simulated,
but no simulated fruit. :class:`TwinRobot` streams each segment to such an arm and, while it
runs, steps the simulated world with the arm's *reported* joint positions as targets, in step
with the wall clock. So the fruit in the world moves as the encoders say the arm moved, and the
outcome (is the fruit in the basket, did anything else move?) is checked in the world as with
the simulator backend. Each physics step aims at where the encoders were at that step's time
(between two looks at them, on the line between the two readings), so a twin that looks seldom
(a loaded machine) replays the same path a little later instead of chasing jumps.

What each side decides:

- The arm: timing, limits, faults, the emergency stop. A fault or an e-stop on the bus stops
  the motion and stays latched (``status``) until ``reset()``; the twin reports it as is.
- The world: contacts and grasps. A collision or a slipped grasp seen in the world quick-stops
  the arm, re-enables it and brings it back to where the world held it (the quick stop runs on
  a little), as the simulator backend holds where it stopped; it is reported with its kind. A gripper command runs on the gripper module first; when the module
  has done it, the twin's fingers open or close in the world and the grasp is checked there.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field, replace

import numpy as np

from sortbot.control.base import (
    ExecutionResult,
    JointState,
    Manipulator,
    ManipulatorStatus,
    PlanResult,
    run_plan,
)
from sortbot.control.errors import ControlError, ControlFailureKind
from sortbot.control.sim import FloatArray, SimRobot
from sortbot.lifecycle import Lifecycle
from sortbot.planning.arm import ArmModel
from sortbot.planning.segment import GripperCommand, JointSegment, Plan
from sortbot.planning.trajectory import joint_move
from sortbot.sim.world import World

MAX_CATCH_UP = 48  # physics steps per look at the encoders (a loaded machine falls behind)
POLL = 0.002  # s between looks at the encoders
HOLD_SETTLE = 0.05  # s the twin holds still after the world stopped it
STARTED = 1e-4  # rad the encoders move from a segment's start before the world is watched
AGREE = 0.001  # rad between the encoders and the twin when the arm is brought back to it


@dataclass
class EncoderTrack:
    """The encoder readings of one segment at the twin's times (s since it began, ascending),
    and where the encoders were at any time between them."""

    times: list[float] = field(default_factory=list)
    positions: list[FloatArray] = field(default_factory=list)
    velocities: list[FloatArray] = field(default_factory=list)
    _at: int = 0  # the reading at or before the last time asked (times are asked in order)

    def add(self, t: float, q: FloatArray, v: FloatArray) -> None:
        self.times.append(t)
        self.positions.append(q)
        self.velocities.append(v)

    def at(self, t: float) -> tuple[FloatArray, FloatArray]:
        """Positions and velocities at ``t``, linearly between the readings around it (the
        first before the first reading, the last after the last)."""
        times = self.times
        while self._at + 1 < len(times) and times[self._at + 1] <= t:
            self._at += 1
        k = self._at
        if k + 1 >= len(times) or t <= times[k]:
            return self.positions[k], self.velocities[k]
        f = (t - times[k]) / (times[k + 1] - times[k])
        q0, q1 = self.positions[k], self.positions[k + 1]
        v0, v1 = self.velocities[k], self.velocities[k + 1]
        return q0 + f * (q1 - q0), v0 + f * (v1 - v0)


class TwinRobot(Lifecycle):
    """``arm`` moves; a :class:`SimRobot` in ``world`` follows its encoders (setup/shutdown).

    >>> # with World(scene) as w, TwinRobot(w, CanArm(config), model) as robot: ...
    """

    def __init__(self, world: World, arm: Manipulator, model: ArmModel | None = None) -> None:
        self.arm = arm
        self.sim = SimRobot(world, model)
        self.world = world
        self.model = self.sim.model

    # -- lifecycle -------------------------------------------------------------------------
    def setup(self) -> None:
        """The twin in the world, the arm on its bus; the twin starts where the encoders are."""
        self.sim.setup()
        try:
            self.arm.setup()
            if self.arm.joint_names != self.model.joint_names:
                raise ControlError(
                    "invalid",
                    f"the arm's joints {self.arm.joint_names} are not the model's "
                    f"{self.model.joint_names}",
                )
            self.sim.place(np.asarray(self.arm.read_joints().positions))
        except BaseException:
            self.shutdown()
            raise

    def shutdown(self) -> None:
        self.arm.shutdown()
        self.sim.shutdown()

    # -- what the loop uses ----------------------------------------------------------------
    @property
    def joint_names(self) -> tuple[str, ...]:
        return self.model.joint_names

    @property
    def status(self) -> ManipulatorStatus:
        arm = self.arm.status
        return ManipulatorStatus(arm.state, arm.message, self.sim.holding)

    @property
    def holding(self) -> int | None:
        return self.sim.holding

    def read_joints(self) -> JointState:
        """The arm's encoders (what the planner starts from)."""
        return self.arm.read_joints()

    def stop(self) -> None:
        """Emergency stop of the arm (latched until :meth:`reset`); the twin holds too."""
        self.arm.stop()
        self.sim.stop()

    def reset(self) -> None:
        self.arm.reset()
        self.sim.reset()

    def execute_plan(self, plan: Plan) -> PlanResult:
        """Run the plan's steps in order, stopping at the first failure."""
        return run_plan(self, plan)

    def gripper(self, command: GripperCommand, object_id: int | None = None) -> ExecutionResult:
        return self.operate_gripper(command, object_id, None, f"gripper {command}")

    def operate_gripper(
        self, command: GripperCommand, object_id: int | None, width: float | None, label: str
    ) -> ExecutionResult:
        """The gripper module first; once it has moved, the twin's fingers and the grasp."""
        done = self.arm.gripper(command, object_id)
        if not done.ok:
            return replace(done, label=label)
        in_world = self.sim.operate_gripper(command, object_id, width, label)
        return replace(in_world, final=self.arm.read_joints(), elapsed_s=done.elapsed_s)

    def execute(self, segment: JointSegment) -> ExecutionResult:
        """Stream ``segment`` to the arm; the twin follows its encoders until it is done."""
        if segment.joint_names != self.model.joint_names:
            raise ControlError(
                "invalid",
                f"{segment.label}: joints {segment.joint_names} are not this arm's "
                f"{self.model.joint_names}",
            )
        outcome: list[ExecutionResult] = []
        raised: list[BaseException] = []

        def run() -> None:
            try:
                outcome.append(self.arm.execute(segment))
            except BaseException as err:  # handed to the caller's thread below
                raised.append(err)

        self.sim.start_segment()
        thread = threading.Thread(target=run, name="twin-arm-motion", daemon=True)
        thread.start()
        try:
            failure = self._follow(segment, thread)
        except BaseException:  # Ctrl-C: the arm must not go on alone
            self.arm.stop()
            thread.join()
            raise
        if failure is not None:
            self.arm.stop()  # quick stop; the twin holds where the world stopped it
            self.sim.hold()
        thread.join()
        if raised:
            raise raised[0]
        result = outcome[0]
        if failure is not None:
            kind, message = failure
            if kind != "estop":  # the world stopped the arm: its quick stop is ours to undo
                self.arm.reset()
                self._back_to_the_twin()
            # an emergency stop (stop() from any thread) stays latched on both until reset(),
            # whichever of the two saw it first
            return ExecutionResult(
                segment.label,
                False,
                self.arm.read_joints(),
                result.elapsed_s,
                kind,
                message,
                segment.object_id,
            )
        if result.ok:
            failure = self._settle(segment)
            if failure is not None:
                kind, message = failure
                return replace(result, ok=False, kind=kind, message=message)
        return result

    def _back_to_the_twin(self) -> None:
        """After the world stopped the arm: the arm's quick stop ran on past where the world
        blocked it, so bring it back to where its twin is (the twin holds meanwhile)."""
        self.world.step(round(HOLD_SETTLE / self.world.config.time_step))  # contacts relax
        here = np.asarray(self.arm.read_joints().positions)
        there = np.asarray(self.sim.read_joints().positions)
        if float(np.max(np.abs(here - there))) > AGREE:
            self.arm.execute(joint_move(self.model, here, there, "back to where the world held"))
        # The drives settle on within their tolerance: wait until the encoders agree closely,
        # or the twin's next motion would start by pressing into what stopped it.
        deadline = time.monotonic() + HOLD_SETTLE * 4
        while time.monotonic() < deadline:
            here = np.asarray(self.arm.read_joints().positions)
            if float(np.max(np.abs(here - there))) <= AGREE:
                break
            time.sleep(POLL)

    # -- following -------------------------------------------------------------------------
    def _follow(
        self, segment: JointSegment, thread: threading.Thread
    ) -> tuple[ControlFailureKind, str] | None:
        """Step the world in step with the clock, each step aimed at where the encoders were
        at its time; once the arm is done, the rest of their path."""
        dt = self.world.config.time_step
        every = self.sim.config.watch_every
        started = time.monotonic()
        stepped = 0
        names = self.world.object_of_body()
        start = np.asarray(segment.start)
        track = EncoderTrack()
        moving = False  # until the encoders move, the world has nothing new to tell
        while True:
            running = thread.is_alive()
            measured = self.arm.read_joints()
            now = time.monotonic() - started
            track.add(now, np.asarray(measured.positions), np.asarray(measured.velocities))
            due = int(now / dt)
            if running:  # look at the encoders again soon, however far behind
                due = min(due, stepped + MAX_CATCH_UP)
            while stepped < due:
                stepped += 1
                q, v = track.at(stepped * dt)
                moving = moving or float(np.max(np.abs(q - start))) > STARTED
                watch = moving and stepped % every == 0
                failure = self.sim.follow(q, v, segment, names, watch=watch)
                if failure is not None:
                    return failure
            if not running:
                return None
            time.sleep(POLL)

    def _settle(self, segment: JointSegment) -> tuple[ControlFailureKind, str] | None:
        """After the arm is done: the twin onto the final encoder positions."""
        goal = np.asarray(self.arm.read_joints().positions)
        dt = self.world.config.time_step
        names = self.world.object_of_body()
        for _ in range(max(1, round(self.sim.config.settle_seconds / dt))):
            err = float(np.max(np.abs(np.asarray(self.sim.read_joints().positions) - goal)))
            if err < self.sim.config.settle_tolerance:
                return None
            failure = self.sim.follow(goal, np.zeros_like(goal), segment, names, watch=True)
            if failure is not None:
                return failure
        return (
            "tracking",
            f"the simulated twin did not follow the arm to the end of {segment.label}",
        )
