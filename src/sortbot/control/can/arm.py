"""``CanArm``: the ``Manipulator`` protocol over CANopen CiA 402 drives (docs/can-protocol.md).

One cycle thread owns the bus timing: every ``cycle_period`` it sends each drive's RPDO
(controlword, target position), then a SYNC, then waits for the drives' TPDOs (statusword,
position, velocity, error code). Motions are queues of per-cycle targets the cycle consumes;
the cycle also watches heartbeats, drive faults and following error, and on any failure
quick-stops every drive and latches the failure until ``reset()``.

    with CanArm(CanArmConfig(bus=BusConfig("virtual", "arm"))) as arm:
        arm.execute(segment)
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from sortbot.control.base import (
    DriveState,
    ExecutionResult,
    JointState,
    ManipulatorStatus,
    PlanResult,
    run_steps,
)
from sortbot.control.can import protocol as p
from sortbot.control.can.bus import configure_drive, open_bus, start_heartbeat
from sortbot.control.can.cia402 import DriveState402, Goal, next_controlword, state_from_statusword
from sortbot.control.can.config import CanArmConfig, JointConfig
from sortbot.control.can.deps import require_can
from sortbot.control.can.motion import check_limits, check_velocities, ramp, resample
from sortbot.control.errors import ControlError, ControlFailureKind
from sortbot.lifecycle import Lifecycle
from sortbot.planning.segment import GripperCommand, JointSegment, Plan

if TYPE_CHECKING:
    import can
    import canopen

S = DriveState402
_FAULTED = (S.FAULT, S.FAULT_REACTION_ACTIVE)
STANDSTILL = 0.01  # rad/s below which a stopped joint counts as at rest
STALLED_CYCLE_S = 5.0  # s without one cycle counted: the cycle thread is dead


@dataclass
class _Node:
    """What the master knows about one drive (mutable, guarded by the arm's lock)."""

    joint: JointConfig
    goal: Goal = Goal.DISABLED
    controlword: int = 0
    target: int = 0
    sent: deque[tuple[int, int]] = field(default_factory=lambda: deque(maxlen=64))  # sync, target
    statusword: int | None = None
    position: int = 0
    velocity: int = 0
    error_code: int = 0
    emcy_code: int | None = None
    feedback: int = 0  # TPDO2 frames received (one per SYNC)
    last_heard: float = 0.0  # monotonic time of the last heartbeat or TPDO
    heard_at_sync: int = 0  # the master's SYNC count at that time
    armed: bool = False  # reached Operation Enabled since its goal was last set

    def aim(self, goal: Goal) -> None:
        self.goal, self.armed = goal, False

    def heard(self, sync: int) -> None:
        """A frame came from the drive now, while the master had sent ``sync`` SYNCs."""
        self.last_heard, self.heard_at_sync = time.monotonic(), sync

    @property
    def state(self) -> DriveState402 | None:
        return None if self.statusword is None else state_from_statusword(self.statusword)


@dataclass
class _Motion:
    """Per-cycle targets (node id → counts) and when the motion counts as done."""

    label: str
    setpoints: deque[dict[int, int]]
    goal: dict[int, int]
    tolerance: dict[int, int]
    settle_cycles: int
    cycles: int = 0
    settling: int = 0
    done: threading.Event = field(default_factory=threading.Event)
    kind: ControlFailureKind | None = None
    message: str = ""


class CanArm(Lifecycle):
    """Six CiA 402 joint modules and a gripper module on one CAN bus."""

    def __init__(self, config: CanArmConfig | None = None, bus: can.BusABC | None = None) -> None:
        self.config = config or CanArmConfig()
        self._given_bus = bus
        self._lock = threading.Lock()
        self._tick = threading.Condition(self._lock)
        self._nodes = {j.node_id: _Node(j) for j in self.config.modules}
        self._network: canopen.Network | None = None
        self._thread: threading.Thread | None = None
        self._quit = threading.Event()
        self._ready = False
        self._state: DriveState = "disabled"
        self._message = ""
        self._failure_kind: ControlFailureKind | None = None
        self._motion: _Motion | None = None
        self._syncs = 0

    # -- lifecycle -------------------------------------------------------------------------

    def setup(self) -> None:
        """Open the bus, configure every drive over SDO, start the cycle, enable the drives."""
        if self._ready:
            return
        can_mod, canopen_mod = require_can()
        bus = self._given_bus or open_bus(can_mod, self.config.bus)
        network: canopen.Network = canopen_mod.Network(bus)
        network.NOTIFIER_CYCLE = 0.05  # so shutdown does not wait a second for the rx thread
        self._network = network
        try:
            self._connect(canopen_mod, network)
            self._quit.clear()
            self._thread = threading.Thread(target=self._run, name="can-arm-cycle", daemon=True)
            self._thread.start()
            self._ready = True
            self._enable_all(Goal.ENABLED)
        except BaseException:
            self.shutdown()
            raise

    def _connect(self, co: Any, network: canopen.Network) -> None:
        network.connect()
        remotes: dict[int, canopen.RemoteNode] = {}
        for node_id, node in self._nodes.items():
            remote = co.RemoteNode(node_id, co.ObjectDictionary())
            remote.sdo.RESPONSE_TIMEOUT = self.config.sdo_timeout
            network.add_node(remote)
            remotes[node_id] = remote
            network.subscribe(p.tpdo1_cob_id(node_id), self._on_tpdo1(node))
            network.subscribe(p.tpdo2_cob_id(node_id), self._on_tpdo2(node))
            network.subscribe(p.heartbeat_cob_id(node_id), self._on_heartbeat(node))
            network.subscribe(p.emcy_cob_id(node_id), self._on_emcy(node))
        for node_id, node in self._nodes.items():
            remote = remotes[node_id]
            position = configure_drive(remote, node.joint, self.config)
            start_heartbeat(remote, node.joint, self.config)
            with self._lock:
                node.position = node.target = position
                node.heard(self._syncs)
        for node_id in self._nodes:
            network.send_message(p.NMT_COB_ID, bytes((p.NMT_START, node_id)))

    def shutdown(self) -> None:
        """Disable the drives, stop the cycle, release the bus. Idempotent."""
        if self._thread is not None and self._ready:
            with self._lock:
                for node in self._nodes.values():
                    node.aim(Goal.DISABLED)
                self._finish_motion("not_ready", "the arm was shut down")
            self._wait(lambda: all(n.state is not S.OPERATION_ENABLED for n in self._live()), 0.5)
        self._ready = False
        self._quit.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
            self._thread = None
        network, self._network = self._network, None
        if network is not None:
            if network.bus is not None and network.notifier is not None:
                for node_id in self._nodes:  # drives back to pre-operational: no PDOs
                    try:
                        network.send_message(p.NMT_COB_ID, bytes((p.NMT_PRE_OPERATIONAL, node_id)))
                    except Exception:  # the bus is going away anyway
                        break
            if self._given_bus is None:
                network.disconnect()
            elif network.notifier is not None:
                network.notifier.stop(1.0)
        with self._lock:
            self._state = "disabled" if self._failure_kind is None else self._state

    # -- the Manipulator protocol ----------------------------------------------------------

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(j.name for j in self.config.joints)

    @property
    def status(self) -> ManipulatorStatus:
        with self._lock:
            state = self._state
            message = self._message
        if state == "enabled" and not self._ready:
            state = "disabled"
        return ManipulatorStatus(state, message)

    def read_joints(self) -> JointState:
        self._require_ready()
        with self._lock:
            return self._joint_state()

    def execute(self, segment: JointSegment) -> ExecutionResult:
        """Stream a sampled joint segment at the bus rate; see ``control.base`` for results."""
        self._require_ready()
        if segment.joint_names != self.joint_names:
            raise ControlError(
                "invalid",
                f"segment {segment.label!r} has joints {segment.joint_names}, "
                f"this arm {self.joint_names}",
            )
        joints = self.config.joints
        check_limits(segment.positions, joints, segment.label)
        check_velocities(segment, joints)
        samples = resample(segment, self.config.cycle_period)
        try:
            check_limits(samples, joints, segment.label)
        except ControlError:  # the cubic overshoots a limit between samples: go linear
            samples = resample(segment, self.config.cycle_period, cubic=False)
        if (refused := self._refusal(segment.label, segment.object_id)) is not None:
            return refused
        measured = self.read_joints()
        for joint, start, now in zip(joints, segment.start, measured.positions, strict=True):
            if abs(start - now) > self.config.start_tolerance:
                raise ControlError(
                    "invalid",
                    f"segment {segment.label!r} starts {joint.name} at {start:.3f} rad, "
                    f"but it is at {now:.3f} rad",
                )
        setpoints = deque(
            {j.node_id: j.units.to_counts(q) for j, q in zip(joints, sample, strict=True)}
            for sample in samples
        )
        return self._run_motion(segment.label, setpoints, segment.object_id)

    def execute_plan(self, plan: Plan) -> PlanResult:
        return run_steps(self, plan.steps)

    def gripper(self, command: GripperCommand, object_id: int | None = None) -> ExecutionResult:
        """Open or close the gripper module at its speed, and wait until it is there."""
        self._require_ready()
        label = f"gripper {command}"
        if (refused := self._refusal(label, object_id)) is not None:
            return refused
        grip = self.config.gripper
        goal = grip.open_position if command == "open" else grip.closed_position
        units = grip.joint.units
        with self._lock:
            start = units.to_rad(self._nodes[grip.joint.node_id].target)
        path = ramp(start, goal, grip.speed, self.config.cycle_period)
        check_limits([(q,) for q in path], [grip.joint], label)
        setpoints = deque({grip.joint.node_id: units.to_counts(q)} for q in path)
        return self._run_motion(label, setpoints, object_id)

    def stop(self) -> None:
        """Emergency stop: quick stop on every drive (ramp down and hold), latched until reset."""
        with self._lock:
            if self._network is None:
                return
            self._halt("estop", "emergency stop: every drive is in quick stop, holding")

    def reset(self) -> None:
        """Clear an emergency stop or a fault: fault reset, re-enable every drive."""
        self._require_ready()
        with self._lock:
            lost = [n for n in self._nodes.values() if self._is_lost(n, time.monotonic())]
        if lost:
            names = ", ".join(f"{n.joint.name} (node {n.joint.node_id})" for n in lost)
            raise ControlError("timeout", f"cannot reset: {names} still not answering")
        # A reset right after a stop must not re-enable drives that have not yet seen the stop:
        # their last statusword would still say Operation Enabled, the enable would pass at
        # once, and the drives would then brake in Quick Stop Active while the master thinks
        # them enabled. So: two cycles of feedback after the stop, and every drive at rest.
        with self._lock:
            sync = self._syncs
        self._wait(
            lambda: all(
                n.feedback >= sync + 2
                and n.state is not S.OPERATION_ENABLED
                and abs(n.velocity) <= n.joint.units.velocity_to_counts(STANDSTILL)
                for n in self._live()
            ),
            self.config.enable_timeout,
        )
        with self._lock:
            self._failure_kind = None
            self._state, self._message = "disabled", ""
        self._enable_all(Goal.RESET_AND_ENABLE)

    # -- motions ---------------------------------------------------------------------------

    def _refusal(self, label: str, object_id: int | None) -> ExecutionResult | None:
        with self._lock:
            kind, message = self._failure_kind, self._message
            final = self._joint_state()
        if kind is None:
            return None
        return ExecutionResult(label, False, final, 0.0, kind, f"refused: {message}", object_id)

    def _run_motion(
        self, label: str, setpoints: deque[dict[int, int]], object_id: int | None
    ) -> ExecutionResult:
        cfg = self.config
        goal = dict(setpoints[-1])
        tolerance = {
            nid: max(1, round(cfg.settle_tolerance * self._nodes[nid].joint.units.counts_per_rad))
            for nid in goal
        }
        settle_cycles = max(1, round(cfg.settle_timeout / cfg.cycle_period))
        motion = _Motion(label, setpoints, goal, tolerance, settle_cycles)
        with self._lock:
            if self._motion is not None:
                raise ControlError("not_ready", f"{label}: another motion is running")
            self._motion = motion
        # The cycle thread is dead when it stops counting cycles, not when the motion runs
        # long: on a loaded machine every cycle can take many periods.
        cycles, since = -1, time.monotonic()
        while not motion.done.wait(0.25):
            now = time.monotonic()
            if motion.cycles != cycles:
                cycles, since = motion.cycles, now
            elif now - since > STALLED_CYCLE_S:
                with self._lock:
                    self._halt("timeout", f"{label}: the cycle thread stopped advancing")
                break
        with self._lock:
            final = self._joint_state()
        elapsed = motion.cycles * cfg.cycle_period
        if motion.kind is None:
            return ExecutionResult(label, True, final, elapsed, object_id=object_id)
        return ExecutionResult(label, False, final, elapsed, motion.kind, motion.message, object_id)

    def _finish_motion(self, kind: ControlFailureKind | None, message: str = "") -> None:
        motion, self._motion = self._motion, None
        if motion is not None:
            motion.kind, motion.message = kind, message
            motion.done.set()

    def _halt(self, kind: ControlFailureKind, message: str) -> None:
        """Quick-stop every drive and latch the failure (lock held)."""
        for node in self._nodes.values():
            node.aim(Goal.QUICK_STOP)
        if self._failure_kind is None or kind == "estop":
            self._failure_kind = kind
            self._state = "estop" if kind == "estop" else "fault"
            self._message = message
        self._finish_motion(kind, message)

    def _enable_all(self, goal: Goal) -> None:
        with self._lock:
            for node in self._nodes.values():
                node.aim(goal)
        enabled = self._wait(
            lambda: (
                all(n.state is S.OPERATION_ENABLED for n in self._nodes.values())
                or self._failure_kind is not None
            ),
            self.config.enable_timeout,
        )
        with self._lock:
            if enabled and self._failure_kind is None:
                for node in self._nodes.values():
                    node.aim(Goal.ENABLED)
                self._state, self._message = "enabled", ""
                return
            stuck = [n for n in self._nodes.values() if n.state is not S.OPERATION_ENABLED]
            why = self._message or ", ".join(
                f"{n.joint.name} (node {n.joint.node_id}) is "
                f"{n.state.value if n.state else 'silent'}"
                + (f", error 0x{n.error_code:04X}" if n.error_code else "")
                for n in stuck
            )
            kind: ControlFailureKind = (
                "fault" if any(n.state in _FAULTED for n in stuck) else "timeout"
            )
            self._halt(self._failure_kind or kind, f"drives not enabled: {why}")
        raise ControlError(kind, f"drives not enabled: {why}")

    # -- the cycle -------------------------------------------------------------------------

    def _run(self) -> None:
        period = self.config.cycle_period
        deadline = time.monotonic()
        while not self._quit.is_set():
            try:
                self._cycle(period)
            except Exception as err:  # a dead bus: fail the motion, keep the thread alive
                with self._lock:
                    self._halt("communication", f"CAN bus error: {err}")
                self._quit.wait(period)
            deadline += period
            now = time.monotonic()
            if deadline > now:
                self._quit.wait(deadline - now)
            elif now - deadline > 5 * period:
                deadline = now  # fell behind (a loaded machine): do not burst to catch up

    def _cycle(self, period: float) -> None:
        network = self._network
        if network is None:
            return
        with self._lock:
            frames = self._next_frames()
            self._syncs += 1
            sync = self._syncs
            for node in self._nodes.values():
                node.sent.append((sync, node.target))
        for cob_id, payload in frames:
            network.send_message(cob_id, payload)
        network.sync.transmit()
        with self._lock:
            self._tick.wait_for(
                lambda: all(n.feedback >= sync for n in self._live()) or self._quit.is_set(),
                timeout=period,
            )
            self._supervise(time.monotonic())
            self._tick.notify_all()

    def _next_frames(self) -> list[tuple[int, bytes]]:
        motion = self._motion
        if motion is not None and motion.setpoints:
            for node_id, target in motion.setpoints.popleft().items():
                self._nodes[node_id].target = target
        frames = []
        for node_id, node in self._nodes.items():
            state = node.state
            if state is not S.OPERATION_ENABLED:
                node.target = node.position  # bumpless: enable where the joint stands
            node.controlword = next_controlword(state, node.goal, node.controlword)
            frames.append(
                (p.rpdo1_cob_id(node_id), p.encode_rpdo1(p.Rpdo1(node.controlword, node.target)))
            )
        if motion is not None:
            motion.cycles += 1
        return frames

    def _supervise(self, now: float) -> None:
        """After a cycle's feedback: lost nodes, drive faults, following error, motion end."""
        for node in self._nodes.values():
            name = f"{node.joint.name} (node {node.joint.node_id})"
            if self._is_lost(node, now):
                if self._failure_kind != "timeout":
                    silent = now - node.last_heard
                    self._halt(
                        "timeout", f"{name} stopped answering: nothing heard for {silent:.2f} s"
                    )
                continue
            if node.goal is Goal.ENABLED and node.state in _FAULTED:
                code = node.error_code or node.emcy_code or 0
                self._halt("fault", f"{name} drive fault, error code 0x{code:04X}")
            elif node.goal is Goal.ENABLED and node.state is S.OPERATION_ENABLED:
                node.armed = True
            elif node.armed and node.goal is Goal.ENABLED:
                self._halt(
                    "fault",
                    f"{name} left Operation Enabled ({node.state.value if node.state else '?'})",
                )
        motion = self._motion
        if motion is None:
            return
        for node_id in motion.goal:
            node = self._nodes[node_id]
            units = node.joint.units
            error = self._following_error(node)
            error_rad = error / units.counts_per_rad
            if error_rad > self.config.following_error and motion.setpoints:
                self._halt(
                    "tracking",
                    f"{motion.label}: {node.joint.name} is {error_rad:.3f} rad from its command "
                    f"(limit {self.config.following_error} rad)",
                )
                return
        if motion.setpoints:
            return
        if all(
            abs(self._nodes[i].position - g) <= motion.tolerance[i] for i, g in motion.goal.items()
        ):
            self._finish_motion(None)
            return
        motion.settling += 1
        if motion.settling > motion.settle_cycles:
            far = max(motion.goal, key=lambda i: abs(self._nodes[i].position - motion.goal[i]))
            node = self._nodes[far]
            off = abs(
                node.joint.units.to_rad(node.position) - node.joint.units.to_rad(motion.goal[far])
            )
            self._halt(
                "tracking",
                f"{motion.label}: {node.joint.name} stopped {off:.3f} rad short of its goal",
            )

    @staticmethod
    def _following_error(node: _Node) -> int:
        """Counts between the feedback and the target of the SYNC it answers.

        TPDO2 number k answers SYNC number k; TPDO1 of the next SYNC may already be in, so
        the target of that SYNC counts too.
        """
        targets = [t for sync, t in node.sent if node.feedback <= sync <= node.feedback + 1]
        return min(
            (abs(node.position - t) for t in targets), default=abs(node.position - node.target)
        )

    # -- receive callbacks (the canopen notifier thread) -----------------------------------

    def _on_tpdo1(self, node: _Node) -> Callable[[int, bytearray, float], None]:
        def handle(can_id: int, data: bytearray, timestamp: float) -> None:
            pdo = p.decode_tpdo1(bytes(data))
            with self._lock:
                node.statusword, node.position = pdo.statusword, pdo.position
                node.heard(self._syncs)

        return handle

    def _on_tpdo2(self, node: _Node) -> Callable[[int, bytearray, float], None]:
        def handle(can_id: int, data: bytearray, timestamp: float) -> None:
            pdo = p.decode_tpdo2(bytes(data))
            with self._lock:
                node.velocity, node.error_code = pdo.velocity, pdo.error_code
                node.feedback += 1
                node.heard(self._syncs)
                self._tick.notify_all()

        return handle

    def _on_heartbeat(self, node: _Node) -> Callable[[int, bytearray, float], None]:
        def handle(can_id: int, data: bytearray, timestamp: float) -> None:
            with self._lock:
                node.heard(self._syncs)

        return handle

    def _on_emcy(self, node: _Node) -> Callable[[int, bytearray, float], None]:
        def handle(can_id: int, data: bytearray, timestamp: float) -> None:
            if len(data) >= 2:
                with self._lock:
                    node.emcy_code = int.from_bytes(data[:2], "little") or None

        return handle

    # -- helpers ---------------------------------------------------------------------------

    def _live(self) -> Iterable[_Node]:
        now = time.monotonic()
        return [n for n in self._nodes.values() if not self._is_lost(n, now)]

    def _is_lost(self, node: _Node, now: float) -> bool:
        """Nothing heard from ``node`` for the heartbeat timeout, while the master kept sending.

        The SYNC count since is the master's own clock: a process starved of the processor
        (a loaded machine) sends no SYNC and receives nothing for a while, and when it runs
        again the cycle thread can look before the receiving thread has read the frames that
        waited meanwhile. Half the timeout's SYNCs must have gone unanswered too; a node that is
        gone is still found after the timeout, since they take half of it to send.
        """
        cfg = self.config
        if node.last_heard <= 0.0 or now - node.last_heard <= cfg.heartbeat_timeout:
            return False
        return self._syncs - node.heard_at_sync >= cfg.heartbeat_timeout / cfg.cycle_period / 2

    def _wait(self, predicate: Callable[[], bool], timeout: float) -> bool:
        with self._lock:
            return self._tick.wait_for(predicate, timeout)

    def _require_ready(self) -> None:
        if not self._ready:
            raise ControlError("not_ready", "the CAN arm is not set up: call setup() or use `with`")

    def _joint_state(self) -> JointState:
        joints = self.config.joints
        return JointState(
            self.joint_names,
            tuple(j.units.to_rad(self._nodes[j.node_id].position) for j in joints),
            tuple(j.units.velocity_to_rad(self._nodes[j.node_id].velocity) for j in joints),
            time.monotonic(),
        )
