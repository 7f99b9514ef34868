"""The simulator backend of the manipulator: the arm in a :class:`sortbot.sim.World`.

Joint position control stepping the world's physics: each segment's samples are interpolated to
the physics rate and sent as position targets with their velocities. The grasp is a fixed
constraint between the flange and the object, made on "close" only when the object really is
between the fingers (PyBullet ignores the xarm gripper's mimic joints, and friction grasps drop
fruit in transit); a close on nothing, or an object that stops following, is a
``slipped_grasp``. Contacts of the arm with the table, containers or other objects stop the
motion as a ``collision``.
"""

from __future__ import annotations

import contextlib
import math
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from sortbot.control.base import (
    DriveState,
    ExecutionResult,
    JointState,
    ManipulatorStatus,
    PlanResult,
    run_plan,
)
from sortbot.control.errors import ControlError, ControlFailureKind
from sortbot.lifecycle import Lifecycle
from sortbot.planning.arm import GRIPPER_JOINTS, ArmModel, write_urdf, xarm6
from sortbot.planning.kinematics import tcp_pose
from sortbot.planning.segment import GripperCommand, JointSegment, Plan
from sortbot.sim.world import World

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class SimRobotConfig:
    """Gains and thresholds of the simulated arm (SI units)."""

    joint_force: tuple[float, ...] = (600.0, 600.0, 400.0, 150.0, 150.0, 80.0)  # N·m
    position_gain: float = 0.3
    velocity_gain: float = 1.0
    finger_force: float = 60.0  # N
    gripper_seconds: float = 0.25  # a gripper open or close
    start_tolerance: float = 0.05  # rad: a segment must start where the arm is
    tracking_limit: float = 0.12  # rad of following error that counts as blocked
    settle_tolerance: float = 0.01  # rad at the end of a segment
    settle_seconds: float = 0.6
    contact_force: float = 1.0  # N of contact that counts as a collision
    slip_distance: float = 0.02  # m a held object may drift from the gripper
    grasp_reach: float = 0.015  # m from the pads to the object for a grasp to hold
    watch_every: int = 4  # physics steps between checks for contacts, slip and tracking


class SimRobot(Lifecycle):
    """The arm and its gripper in a simulated world, behind the ``Manipulator`` protocol.

    >>> # with World(scene) as world, SimRobot(world) as robot: robot.execute_plan(plan)
    """

    def __init__(
        self, world: World, model: ArmModel | None = None, config: SimRobotConfig | None = None
    ) -> None:
        self.world = world
        self.model = model or xarm6()
        self.config = config or SimRobotConfig()
        self.body = -1
        self._joints: list[int] = []
        self._fingers: list[int] = []
        self._flange = -1
        self._state: DriveState = "disabled"
        self._message = ""
        self._held: int | None = None
        self._constraint = -1
        self._held_in_flange: FloatArray | None = None
        self._finger_target = self.model.finger_position(None)
        self._command: FloatArray = np.asarray(self.model.home, dtype=np.float64)
        self._resting: set[int] = set()  # bodies touching the arm when the segment began
        self.sim_time = 0.0  # seconds of physics this robot has stepped

    # -- lifecycle -------------------------------------------------------------------------
    def setup(self) -> None:
        """Load the arm on its column at the robot-frame origin, at home, gripper open."""
        if self.body >= 0:
            return
        p, cid = self._p, self.world.client
        with tempfile.TemporaryDirectory(prefix="sortbot-arm-") as tmp:
            urdf = write_urdf(self.model, Path(tmp))
            self.body = int(
                p.loadURDF(
                    str(urdf),
                    (0.0, 0.0, self.model.mount),
                    useFixedBase=True,
                    globalScaling=self.model.scale,
                    physicsClientId=cid,
                )
            )
        if self.model.mount > 0.0:  # the column, seen but not touched
            half = self.model.mount / 2
            visual = p.createVisualShape(
                p.GEOM_CYLINDER,
                radius=0.09,
                length=self.model.mount,
                rgbaColor=(0.3, 0.3, 0.32, 1.0),
                physicsClientId=cid,
            )
            p.createMultiBody(0, -1, visual, (0.0, 0.0, half), physicsClientId=cid)
        names = {
            p.getJointInfo(self.body, j, physicsClientId=cid)[1].decode(): j
            for j in range(p.getNumJoints(self.body, physicsClientId=cid))
        }
        self._joints = [names[n] for n in self.model.joint_names]
        self._fingers = [names[n] for n in GRIPPER_JOINTS]
        self._flange = self._joints[-1]
        for index, value in zip(self._joints, self.model.home, strict=True):
            p.resetJointState(self.body, index, float(value), physicsClientId=cid)
        for index in self._fingers:
            p.resetJointState(self.body, index, self._finger_target, physicsClientId=cid)
        self._command = np.asarray(self.model.home, dtype=np.float64)
        self._state, self._message = "enabled", ""
        self._send(self._command, np.zeros(self.model.dof))

    def shutdown(self) -> None:
        """Release any grasp and disable the drives (the world owns and removes the body)."""
        if self.body >= 0:
            with contextlib.suppress(Exception):
                self._release()
        self.body = -1
        self._state = "disabled"

    # -- the protocol ----------------------------------------------------------------------
    @property
    def joint_names(self) -> tuple[str, ...]:
        return self.model.joint_names

    @property
    def status(self) -> ManipulatorStatus:
        return ManipulatorStatus(self._state, self._message, self._held)

    @property
    def holding(self) -> int | None:
        return self._held

    def read_joints(self) -> JointState:
        self._require()
        states = self._p.getJointStates(self.body, self._joints, physicsClientId=self.world.client)
        return JointState(
            names=self.model.joint_names,
            positions=tuple(float(s[0]) for s in states),
            velocities=tuple(float(s[1]) for s in states),
            stamp=self.sim_time,
        )

    def stop(self) -> None:
        """Emergency stop: hold the measured position; latched until :meth:`reset`."""
        if self.body >= 0:
            q = np.asarray(self.read_joints().positions)
            self._command = q
            self._send(q, np.zeros(self.model.dof))
        self._state, self._message = "estop", "emergency stop"

    def reset(self) -> None:
        """Clear an emergency stop or a fault: the drives hold where the arm is."""
        self._require()
        self._command = np.asarray(self.read_joints().positions)
        self._state, self._message = "enabled", ""

    def execute(self, segment: JointSegment) -> ExecutionResult:
        """Stream ``segment`` at the physics rate; blocks (in simulated time) until it ends."""
        self._require()
        if segment.joint_names != self.model.joint_names:
            raise ControlError(
                "invalid",
                f"{segment.label}: joints {segment.joint_names} are not this arm's "
                f"{self.model.joint_names}",
            )
        if self._state != "enabled":
            return self._fail(segment.label, self._state_kind(), self._message, 0.0, segment)
        measured = np.asarray(self.read_joints().positions)
        gap = float(np.max(np.abs(measured - np.asarray(segment.start))))
        if gap > self.config.start_tolerance:
            raise ControlError(
                "invalid",
                f"{segment.label}: starts {gap:.3f} rad away from where the arm is",
            )
        positions = np.asarray(segment.positions)
        velocities = np.asarray(segment.velocities)
        lo, hi = self.model.lower - 1e-6, self.model.upper + 1e-6
        if np.any(positions < lo) or np.any(positions > hi):
            raise ControlError("invalid", f"{segment.label}: a sample is outside the joint limits")
        dt = self.world.config.time_step
        steps = max(1, math.ceil(segment.duration / dt))
        last = len(positions) - 1
        elapsed = 0.0
        names = self.world.object_of_body()
        self.start_segment()
        for k in range(1, steps + 1):
            u = min(k * dt, segment.duration) / segment.period
            i = min(int(u), last - 1)
            f = u - i
            q = positions[i] + f * (positions[i + 1] - positions[i])
            v = velocities[i] + f * (velocities[i + 1] - velocities[i])
            self._send(q, v)
            self._step()
            elapsed += dt
            if k % self.config.watch_every == 0 or k == steps:
                failure = self._watch(segment, q, names)
                if failure is not None:
                    return self._halt(segment, failure, elapsed)
        # Let the arm settle on the last sample.
        goal = positions[-1]
        for _ in range(max(1, round(self.config.settle_seconds / dt))):
            measured = np.asarray(self.read_joints().positions)
            if float(np.max(np.abs(measured - goal))) < self.config.settle_tolerance:
                break
            self._send(goal, np.zeros(self.model.dof))
            self._step()
            elapsed += dt
            failure = self._watch(segment, goal, names)
            if failure is not None:
                return self._halt(segment, failure, elapsed)
        else:
            err = float(np.max(np.abs(np.asarray(self.read_joints().positions) - goal)))
            return self._halt(
                segment, ("tracking", f"the arm stopped {err:.3f} rad short of the goal"), elapsed
            )
        return ExecutionResult(
            segment.label, True, self.read_joints(), elapsed, object_id=segment.object_id
        )

    def execute_plan(self, plan: Plan) -> PlanResult:
        """Run the plan's steps in order, stopping at the first failure."""
        return run_plan(self, plan)

    def gripper(self, command: GripperCommand, object_id: int | None = None) -> ExecutionResult:
        """Open fully, or close on ``object_id`` (or on whatever is between the fingers)."""
        return self.operate_gripper(command, object_id, None, f"gripper {command}")

    # -- following another arm (a twin, see control.twin) -------------------------------------
    def place(self, q: FloatArray) -> None:
        """Put the arm at ``q`` at once (no physics), holding there: where a twin starts."""
        self._require()
        p, cid = self._p, self.world.client
        for index, value in zip(self._joints, q, strict=True):
            p.resetJointState(self.body, index, float(value), physicsClientId=cid)
        self._command = np.asarray(q, dtype=np.float64)
        self._send(self._command, np.zeros(self.model.dof))

    def start_segment(self) -> None:
        """A segment begins: what the arm rests against now (what stopped the last one) is no
        collision while the arm moves away from it, only once they have come apart."""
        self._require()
        contacts = self._p.getContactPoints(bodyA=self.body, physicsClientId=self.world.client)
        self._resting = {point[2] for point in contacts}

    def hold(self) -> None:
        """Hold where the arm is now (its measured joints become the targets)."""
        self._require()
        self._send(np.asarray(self.read_joints().positions), np.zeros(self.model.dof))

    def follow(
        self,
        q: FloatArray,
        v: FloatArray,
        segment: JointSegment,
        names: dict[int, int],
        *,
        watch: bool,
    ) -> tuple[ControlFailureKind, str] | None:
        """One physics step with ``q``, ``v`` (another arm's measured joints) as the targets;
        with ``watch``, the contacts, the grasp and the tracking checks of :meth:`execute`."""
        self._require()
        self._send(q, v)
        self._step()
        return self._watch(segment, q, names) if watch else None

    # -- the gripper -----------------------------------------------------------------------
    def operate_gripper(
        self,
        command: GripperCommand,
        object_id: int | None,
        width: float | None,
        label: str,
    ) -> ExecutionResult:
        """Open to ``width`` (None: fully), or close to ``width`` and grasp ``object_id``."""
        self._require()
        if self._state != "enabled":
            return self._fail(label, self._state_kind(), self._message, 0.0, None)
        if command == "open":
            released = self._held
            self._release()
            elapsed = self._move_fingers(self.model.finger_position(width))
            return ExecutionResult(label, True, self.read_joints(), elapsed, object_id=released)
        target = object_id if object_id is not None else self._object_between_fingers()
        if width is None and target is not None:
            width = self._width_across(target)
        gap = None if width is None else width + 0.002
        elapsed = self._move_fingers(self.model.finger_position(gap if gap else 0.0))
        if target is None:
            return self._fail(
                label, "slipped_grasp", "closed on nothing: no object between the fingers", elapsed
            )
        reason = self._grasp_check(target)
        if reason is not None:
            return self._fail(label, "slipped_grasp", reason, elapsed, None, target)
        self._attach(target)
        return ExecutionResult(label, True, self.read_joints(), elapsed, object_id=target)

    def _move_fingers(self, position: float) -> float:
        self._finger_target = position
        dt = self.world.config.time_step
        steps = max(1, round(self.config.gripper_seconds / dt))
        for _ in range(steps):
            self._send(self._command, np.zeros(self.model.dof))
            self._step()
        return steps * dt

    def _width_across(self, obj_id: int) -> float:
        # The object's extent along the fingers' closing axis (the tool's y axis).
        from sortbot.workcell.objects import object_class

        o = self.world.scene.by_id(obj_id)
        extents = np.asarray(object_class(o.name).geometry(o.size).extents)
        _, quat = self.world.pose(obj_id)
        rot = np.asarray(self._p.getMatrixFromQuaternion(quat)).reshape(3, 3)
        closing = self._tool()[:3, 1]
        return float(np.sum(np.abs(rot.T @ closing) * extents))

    def _object_between_fingers(self) -> int | None:
        tool = self._tool()
        best, best_d = None, math.inf
        for obj_id in self.world.body_ids:
            pos, _ = self.world.pose(obj_id)
            local = tool[:3, :3].T @ (np.asarray(pos) - tool[:3, 3])
            d = math.hypot(local[0], local[1]) + abs(local[2])
            if d < best_d and abs(local[1]) < self.model.gap_open / 2 and abs(local[0]) < 0.03:
                best, best_d = obj_id, d
        return best if best_d < 0.08 else None

    def _grasp_check(self, obj_id: int) -> str | None:
        p, cid = self._p, self.world.client
        body = self.world.body_ids[obj_id]
        reach = self.config.grasp_reach
        far = []
        for index in self._fingers:
            pts = p.getClosestPoints(self.body, body, reach, linkIndexA=index, physicsClientId=cid)
            if not pts:
                far.append(index)
        if far:
            pos, _ = self.world.pose(obj_id)
            tool = self._tool()[:3, 3]
            off = float(np.linalg.norm(np.asarray(pos) - tool))
            return (
                f"object {obj_id} is not between the fingers (its centre is {off * 100:.0f} cm "
                "from the tool)"
            )
        return None

    def _attach(self, obj_id: int) -> None:
        p, cid = self._p, self.world.client
        body = self.world.body_ids[obj_id]
        link = p.getLinkState(
            self.body, self._flange, computeForwardKinematics=1, physicsClientId=cid
        )
        pos, quat = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        # The constraint's parent frame is relative to the link's centre of mass (link[0:2]),
        # not to its URDF frame (link[4:6]): with the URDF frame the object jumped by the
        # link's inertial offset (~1.3 cm) when the lift began, knocking over its neighbours.
        inv_pos, inv_quat = p.invertTransform(link[0], link[1])
        com_pos, com_quat = p.multiplyTransforms(inv_pos, inv_quat, pos, quat)
        self._constraint = p.createConstraint(
            self.body,
            self._flange,
            body,
            -1,
            p.JOINT_FIXED,
            (0.0, 0.0, 0.0),
            com_pos,
            (0.0, 0.0, 0.0),
            com_quat,
            (0.0, 0.0, 0.0, 1.0),
            physicsClientId=cid,
        )
        inv_pos, inv_quat = p.invertTransform(link[4], link[5])
        rel_pos, _ = p.multiplyTransforms(inv_pos, inv_quat, pos, quat)  # for the slip check
        p.changeConstraint(self._constraint, maxForce=300.0, physicsClientId=cid)
        for link_index in range(-1, p.getNumJoints(self.body, physicsClientId=cid)):
            p.setCollisionFilterPair(self.body, body, link_index, -1, 0, physicsClientId=cid)
        self._held = obj_id
        self._held_in_flange = np.asarray(rel_pos)

    def _release(self) -> None:
        p, cid = self._p, self.world.client
        if self._constraint >= 0:
            p.removeConstraint(self._constraint, physicsClientId=cid)
            self._constraint = -1
        if self._held is not None:
            body = self.world.body_ids[self._held]
            for link_index in range(-1, p.getNumJoints(self.body, physicsClientId=cid)):
                p.setCollisionFilterPair(self.body, body, link_index, -1, 1, physicsClientId=cid)
        self._held = None
        self._held_in_flange = None

    # -- stepping and watching -------------------------------------------------------------
    def _send(self, q: FloatArray, v: FloatArray) -> None:
        p, cid, c = self._p, self.world.client, self.config
        self._command = q
        p.setJointMotorControlArray(
            self.body,
            self._joints,
            p.POSITION_CONTROL,
            targetPositions=q.tolist(),
            targetVelocities=v.tolist(),
            forces=list(c.joint_force),
            positionGains=[c.position_gain] * self.model.dof,
            velocityGains=[c.velocity_gain] * self.model.dof,
            physicsClientId=cid,
        )
        p.setJointMotorControlArray(
            self.body,
            self._fingers,
            p.POSITION_CONTROL,
            targetPositions=[self._finger_target] * len(self._fingers),
            forces=[c.finger_force] * len(self._fingers),
            physicsClientId=cid,
        )

    def _step(self) -> None:
        self.world.step()
        self.sim_time += self.world.config.time_step

    def _watch(
        self, segment: JointSegment, command: FloatArray, names: dict[int, int]
    ) -> tuple[ControlFailureKind, str] | None:
        if self._state == "estop":
            return ("estop", "emergency stop")
        p, cid = self._p, self.world.client
        contacts = p.getContactPoints(bodyA=self.body, physicsClientId=cid)
        self._resting &= {point[2] for point in contacts}  # once apart, a touch counts again
        for point in contacts:
            other, force = point[2], point[9]
            if force < self.config.contact_force or other in self._resting:
                continue
            obj = names.get(other)
            if obj is not None and obj == self._held:
                continue
            if obj is not None and segment.cartesian and obj == segment.object_id:
                continue  # the fingers may brush the object they reach for
            what = (
                "the table"
                if other == self.world.table_id
                else (f"object {obj}" if obj is not None else f"body {other}")
            )
            return ("collision", f"the arm touched {what} ({force:.1f} N) during {segment.label}")
        if self._held is not None and self._held_in_flange is not None:
            link = p.getLinkState(self.body, self._flange, physicsClientId=cid)
            pos, _ = self.world.pose(self._held)
            inv_pos, inv_quat = p.invertTransform(link[4], link[5])
            rel, _ = p.multiplyTransforms(inv_pos, inv_quat, pos, (0.0, 0.0, 0.0, 1.0))
            drift = float(np.linalg.norm(np.asarray(rel) - self._held_in_flange))
            if drift > self.config.slip_distance:
                return (
                    "slipped_grasp",
                    f"object {self._held} slipped {drift * 100:.0f} cm in the gripper during "
                    f"{segment.label}",
                )
        measured = np.asarray(self.read_joints().positions)
        err = float(np.max(np.abs(measured - command)))
        if err > self.config.tracking_limit:
            return (
                "tracking",
                f"a joint lagged {err:.2f} rad behind its command during {segment.label}",
            )
        return None

    def _halt(
        self, segment: JointSegment, failure: tuple[ControlFailureKind, str], elapsed: float
    ) -> ExecutionResult:
        kind, message = failure
        if kind != "estop":
            q = np.asarray(self.read_joints().positions)
            self._send(q, np.zeros(self.model.dof))  # hold where it is
        return self._fail(segment.label, kind, message, elapsed, segment)

    def _fail(
        self,
        label: str,
        kind: ControlFailureKind,
        message: str,
        elapsed: float,
        segment: JointSegment | None = None,
        object_id: int | None = None,
    ) -> ExecutionResult:
        oid = object_id if object_id is not None else (segment.object_id if segment else None)
        return ExecutionResult(label, False, self.read_joints(), elapsed, kind, message, oid)

    def _state_kind(self) -> ControlFailureKind:
        return (
            "estop"
            if self._state == "estop"
            else ("fault" if self._state == "fault" else "not_ready")
        )

    def _tool(self) -> FloatArray:
        return tcp_pose(self.model, self.read_joints().positions)

    def _require(self) -> None:
        if self.body < 0:
            raise ControlError("not_ready", "the simulated arm is not set up (call setup())")

    @property
    def _p(self) -> Any:
        return self.world.pybullet
