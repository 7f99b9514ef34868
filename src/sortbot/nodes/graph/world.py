"""The simulated world node: PyBullet physics, the Kinect camera and the arm's joint drives.

It publishes what a real cell's drivers would: camera frames (colour, depth, calibration,
mount) when asked and every ``look_period`` s, the arm's joint states, and, because it is a
simulation, where every object really is (``world/objects``, for planning and for checking
the outcome). It runs the control sequences the manipulator control node sends, step by
step, and holds the arm where it is the moment the control node's liveliness is lost or a
stop arrives: a stalled command stream never leaves the arm moving on its own.
"""

from __future__ import annotations

import json
import logging
import time
from pathlib import Path
from typing import Any

from sortbot.control.sim import SimRobot
from sortbot.nodes import topics as T
from sortbot.nodes.convert import (
    CAMERA_FRAME,
    frame_to_msgs,
    map_to_msg,
    mount_to_msg,
    msg_to_steps,
)
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Liveliness, Node
from sortbot.planning.segment import GripperEvent, JointSegment
from sortbot.scene.xml_io import write_text_atomic

log = logging.getLogger("sortbot.nodes")

CONTROL = "manipulator_control"
LEASE = 1.0  # s without a heartbeat of the control node before the arm holds
JOINT_RATE = 30.0  # joint states a second while the arm moves (a driver's usual rate)


class HeldSimRobot(SimRobot):
    """The simulated arm, which also holds when told to from outside (``halt``), and which
    runs no faster than ``realtime`` times the wall clock (0: as fast as it can)."""

    halt: str | None = None
    realtime: float = 0.0
    _t0: float | None = None
    on_moved: Any = None  # called with no argument at most JOINT_RATE times a wall second
    _last_moved = 0.0

    def _watch(self, segment: JointSegment, command: Any, names: dict[int, int]) -> Any:
        if self.halt is not None:
            return ("estop", self.halt)
        return super()._watch(segment, command, names)

    def _step(self) -> None:
        super()._step()
        if self.on_moved is not None and time.monotonic() - self._last_moved >= 1.0 / JOINT_RATE:
            self._last_moved = time.monotonic()
            self.on_moved()
        if self.realtime > 0.0:
            if self._t0 is None:
                self._t0 = time.monotonic() - self.sim_time / self.realtime
            ahead = self._t0 + self.sim_time / self.realtime - time.monotonic()
            if ahead > 0.002:
                time.sleep(ahead)


class WorldNode(Node):
    name = "world"

    def start(self) -> None:
        from sortbot.sim import World, random_scene
        from sortbot.sim.camera import KinectCamera

        scene = self.param("scene", None)
        if self.param("random", None) is not None:
            truth = random_scene(int(self.param("random", 0)))
        else:
            from sortbot.scene import read_map

            truth = read_map(Path(scene)) if scene else read_map(_default_scene())
        self.world = World(truth)
        self.world.setup()
        self.arm = HeldSimRobot(self.world)
        self.arm.realtime = float(self.param("realtime", 0.0))
        self.arm.setup()
        self.arm.on_moved = self._joints_moved
        self.world.settle()
        self.camera = KinectCamera()
        self.looks = 0
        self.period = float(self.param("look_period", 0.0))
        self.last_look = 0.0
        self.seed = int(self.param("seed", 0))
        self.control = Liveliness(LEASE)
        self.running = False
        self.pub = {
            t.name: self.publisher(t)
            for t in (
                T.COLOR,
                T.DEPTH,
                T.CAMERA_INFO,
                T.MOUNT,
                T.JOINT_STATES,
                T.WORLD_OBJECTS,
                T.ARM_STATUS,
            )
        }
        self.watch(T.ALIVE, self._heard)
        self.watch(T.ARM_STOP, self._stop_arm)
        self.subscribe(T.LOOK_REQUEST, lambda _: self.look())
        self.subscribe(T.ARM_SEQUENCE, self.run_sequence)
        self.publish_state()
        self.look()

    # -- watchdogs (bus thread) ------------------------------------------------------------
    def _heard(self, msg: std.Header) -> None:
        self.control.heard(msg)
        if msg.frame_id == CONTROL:
            return
        if self.running and self.control.lost(CONTROL):
            self._hold("the control node went silent")

    def _stop_arm(self, msg: std.Header) -> None:
        if self.running:
            self._hold(f"stopped by {msg.frame_id or 'a stop request'}")

    def _hold(self, why: str) -> None:
        if self.arm.halt is None:
            log.warning("world: holding the arm: %s", why)
            self.arm.halt = why

    def tick(self) -> None:
        if self.period > 0.0 and time.monotonic() - self.last_look >= self.period:
            self.look()

    # -- the camera ------------------------------------------------------------------------
    def look(self) -> None:
        render = self.camera.render(self.world, seed=self.seed + self.looks)
        self.looks += 1
        self.last_look = time.monotonic()
        header = std.Header.now(CAMERA_FRAME)
        color, depth, info = frame_to_msgs(render.frame, header)
        if render.frame.mount is not None:
            self.pub[T.MOUNT.name].publish(mount_to_msg(render.frame.mount, header))
        self.pub[T.CAMERA_INFO.name].publish(info)
        self.pub[T.DEPTH.name].publish(depth)
        self.pub[T.COLOR.name].publish(color)

    # -- the state of the world ------------------------------------------------------------
    def _joints_moved(self) -> None:
        if getattr(self, "running", False):  # while a sequence runs: the joints as it moves
            joints = self.arm.read_joints()
            self.pub[T.JOINT_STATES.name].publish(
                std.JointState(
                    std.Header.now("robot"), joints.names, joints.positions, joints.velocities, ()
                )
            )

    def publish_state(self) -> std.Header:
        header = std.Header.now("robot")
        joints = self.arm.read_joints()
        self.pub[T.JOINT_STATES.name].publish(
            std.JointState(header, joints.names, joints.positions, joints.velocities, ())
        )
        truth = self.world.truth()
        self.pub[T.WORLD_OBJECTS.name].publish(
            map_to_msg(
                truth,
                header,
                self.looks,
                containers={o.id: self.world.container_of(o.id) for o in truth},
                orientations={o.id: self.world.pose(o.id)[1] for o in truth},
            )
        )
        return header

    def final_state(self) -> list[dict[str, Any]]:
        """Contracts §4: every object, where it is and the container it is in."""
        return [
            {
                "id": o.id,
                "name": o.name,
                "xyz": [round(v, 4) for v in o.xyz],
                "in": self.world.container_of(o.id),
            }
            for o in self.world.truth()
        ]

    # -- the arm ---------------------------------------------------------------------------
    def run_sequence(self, msg: rm.ControlSequence) -> None:
        steps = msg_to_steps(msg)
        status = self.pub[T.ARM_STATUS.name]
        self.arm.halt = None
        self.running = True
        state, kind, text = "done", "", ""
        try:
            if self.arm.status.state != "enabled":
                self.arm.reset()
            for i, step in enumerate(steps):
                if self.arm.halt is not None:
                    state, kind, text = "interrupted", "estop", self.arm.halt
                    break
                if isinstance(step, GripperEvent):
                    result = self.arm.operate_gripper(
                        step.command, step.object_id, step.width, step.label
                    )
                else:
                    result = self.arm.execute(step)
                if not result.ok:
                    interrupted = self.arm.halt is not None
                    state = "interrupted" if interrupted else "failed"
                    kind, text = result.kind or "fault", result.message or step.label
                    status.publish(
                        rm.ArmStatus(
                            std.Header.now("robot"),
                            msg.intention_id,
                            msg.part,
                            i,
                            state,
                            kind,
                            text,
                        )
                    )
                    break
                status.publish(
                    rm.ArmStatus(std.Header.now("robot"), msg.intention_id, msg.part, i, "running")
                )
        finally:
            self.running = False
            self.arm.halt = None
        if state == "done":
            self.world.settle(1.0)
        header = self.publish_state()
        status.publish(
            rm.ArmStatus(header, msg.intention_id, msg.part, len(steps), state, kind, text)
        )

    def stop(self) -> None:
        out = self.param("json", None)
        if out:
            doc = {"objects": self.final_state()}
            write_text_atomic(Path(out), json.dumps(doc, indent=1) + "\n")
        self.arm.shutdown()
        self.world.shutdown()


def _default_scene() -> Path:
    from sortbot import data_dir

    return data_dir() / "scenes" / "platform.xml"
