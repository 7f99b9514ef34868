"""Simulated joint modules: CiA 402 drives on python-can's virtual bus, for tests and demos.

Each module is a canopen ``LocalNode`` (SDO server, NMT slave, heartbeat producer, EMCY) with
a drive model stepped at each SYNC: the CiA 402 state machine, cyclic synchronous position
mode with a first-order, velocity-limited response, encoder feedback in counts, and the
faults a real drive raises (target beyond the software limits, following error, injected).
All modules share one bus connection and one receive thread, as on a daisy-chained arm.

    with SimJoints([SimJointParams(1), SimJointParams(2)], channel="arm") as sim:
        ...  # a CanArm on Bus(interface="virtual", channel="arm") talks to nodes 1 and 2
"""

from __future__ import annotations

import math
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from sortbot.control.can import protocol as p
from sortbot.control.can.cia402 import (
    SW_FOLLOWING_ERROR,
    SW_TARGET_REACHED,
    DriveState402,
    device_transition,
    statusword_for,
)
from sortbot.control.can.config import CanArmConfig
from sortbot.control.can.deps import require_can
from sortbot.lifecycle import Lifecycle

if TYPE_CHECKING:
    import can
    import canopen

S = DriveState402


@dataclass(frozen=True)
class SimJointParams:
    """One simulated module: node id, where its encoder starts (counts), its response."""

    node_id: int
    initial_position: int = 0
    time_constant: float = 0.015  # s, first-order position response
    max_velocity: int = 1_000_000  # counts/s the motor can reach, whatever 0x607F says
    target_window: int = 50  # counts, statusword 'target reached'


@dataclass(frozen=True)
class DriveSnapshot:
    """What a simulated drive is doing, for tests."""

    node_id: int
    state: DriveState402
    position: float  # counts, not rounded
    velocity: float  # counts/s
    target: int
    error_code: int
    nmt_state: str
    syncs: int


_OD_TYPES = {"B": 0x05, "H": 0x06, "I": 0x07, "b": 0x02, "h": 0x03, "i": 0x04}


def _object_dictionary(co: Any) -> canopen.ObjectDictionary:
    od: canopen.ObjectDictionary = co.ObjectDictionary()
    defaults = {
        p.DEVICE_TYPE: 0x0002_0000 | p.DEVICE_PROFILE_402,
        p.SUPPORTED_DRIVE_MODES: p.CSP_SUPPORTED_BIT | 0x01,
        p.HEARTBEAT_TIME: 0,
        p.CYCLE_PERIOD: 0,
    }
    limits = co.objectdictionary.ODArray("Software position limit", 0x607D)
    count = co.objectdictionary.ODVariable("Highest sub-index supported", 0x607D, 0)
    count.data_type, count.access_type, count.default = 0x05, "ro", 2
    limits.add_member(count)
    for entry in p.OD_ENTRIES:
        var = co.objectdictionary.ODVariable(entry.name, entry.index, entry.subindex)
        var.data_type = _OD_TYPES[entry.fmt]
        var.access_type = entry.access
        var.default = defaults.get(entry, 0)
        if entry.index == 0x607D:
            limits.add_member(var)
        else:
            od.add_object(var)
    od.add_object(limits)
    return od


class _Drive:
    """One drive's model; every method runs with the ``SimJoints`` lock held."""

    def __init__(self, params: SimJointParams, node: canopen.LocalNode) -> None:
        self.params = params
        self.node = node
        self.state = S.SWITCH_ON_DISABLED  # transition 1 done at power-on
        self.position = float(params.initial_position)
        self.velocity = 0.0
        self.setpoint = self.position
        self.target = params.initial_position
        self.controlword = 0
        self.last_controlword = 0
        self.error_code = 0
        self.pending_fault = 0
        self.following_since: float | None = None
        self.alive = True
        self.syncs = 0
        self.mode = 0
        self.cycle_us = 0
        self.min_limit = p.I32_MIN
        self.max_limit = p.I32_MAX
        self.following_window = 0xFFFF_FFFF
        self.following_timeout_ms = 0
        self.quick_stop_option = 2
        self.max_velocity = params.max_velocity
        self.quick_stop_decel = 10 * params.max_velocity

    @property
    def dt(self) -> float:
        return self.cycle_us / 1e6 if self.cycle_us else 0.01

    def write(self, entry: p.OdEntry, data: bytes) -> None:
        value = entry.decode(data)
        fields = {
            p.MODES_OF_OPERATION: "mode",
            p.CYCLE_PERIOD: "cycle_us",
            p.MIN_POSITION_LIMIT: "min_limit",
            p.MAX_POSITION_LIMIT: "max_limit",
            p.FOLLOWING_ERROR_WINDOW: "following_window",
            p.FOLLOWING_ERROR_TIMEOUT: "following_timeout_ms",
            p.QUICK_STOP_OPTION: "quick_stop_option",
            p.MAX_PROFILE_VELOCITY: "max_velocity",
            p.QUICK_STOP_DECELERATION: "quick_stop_decel",
        }
        if entry in fields:
            setattr(self, fields[entry], value)

    def read(self, entry: p.OdEntry) -> int | None:
        live = {
            p.STATUSWORD: self.statusword(),
            p.POSITION_ACTUAL: round(self.position),
            p.VELOCITY_ACTUAL: round(self.velocity),
            p.ERROR_CODE: self.error_code,
            p.MODES_DISPLAY: self.mode,
            p.CONTROLWORD: self.controlword,
            p.TARGET_POSITION: self.target,
        }
        return live.get(entry)

    def statusword(self) -> int:
        extra = 0
        if abs(self.target - self.position) <= self.params.target_window:
            extra |= SW_TARGET_REACHED
        if self.following_since is not None:
            extra |= SW_FOLLOWING_ERROR
        return statusword_for(self.state, extra)

    def fault(self, code: int) -> None:
        if self.state in (S.FAULT, S.FAULT_REACTION_ACTIVE):
            return
        self.state = S.FAULT_REACTION_ACTIVE
        self.error_code = code
        self.node.emcy.send(code, register=0x01)

    def brake(self, decel: float) -> None:
        dv = decel * self.dt
        self.velocity = (
            0.0 if abs(self.velocity) <= dv else self.velocity - math.copysign(dv, self.velocity)
        )
        self.position += self.velocity * self.dt

    def step(self, now: float) -> None:
        """One SYNC: act on the latched RPDO, move, check for faults."""
        self.syncs += 1
        if self.pending_fault:
            self.fault(self.pending_fault)
            self.pending_fault = 0
        was = self.state
        if self.state is S.FAULT_REACTION_ACTIVE:
            self.brake(self.quick_stop_decel)
            if self.velocity == 0.0:
                self.state = S.FAULT
        else:
            holds = 5 <= self.quick_stop_option <= 8
            self.state = device_transition(
                self.state, self.controlword, self.last_controlword, holds
            )
        self.last_controlword = self.controlword
        if self.state is S.SWITCH_ON_DISABLED and was is S.FAULT:
            self.error_code = 0
        if self.state is S.OPERATION_ENABLED and was is not S.OPERATION_ENABLED:
            self.setpoint = self.position  # bumpless enable: hold where the joint is
            return
        if self.state is S.OPERATION_ENABLED:
            self.follow(now)
        elif self.state is S.QUICK_STOP_ACTIVE:
            self.brake(self.quick_stop_decel)
        elif self.state is not S.FAULT_REACTION_ACTIVE:
            self.velocity = 0.0  # brake engaged
        self.position = min(max(self.position, p.I32_MIN), p.I32_MAX)

    def follow(self, now: float) -> None:
        if self.mode != p.MODE_CYCLIC_SYNC_POSITION:
            return
        if not self.min_limit <= self.target <= self.max_limit:
            self.fault(p.ERROR_REFERENCE_LIMIT)
            return
        self.setpoint = float(self.target)
        alpha = 1.0 - math.exp(-self.dt / self.params.time_constant)
        v = alpha * (self.setpoint - self.position) / self.dt
        vmax = float(min(self.max_velocity, self.params.max_velocity))  # 0x607F, the motor
        self.velocity = min(max(v, -vmax), vmax)
        self.position += self.velocity * self.dt
        if abs(self.setpoint - self.position) > self.following_window:
            if self.following_since is None:
                self.following_since = now
            elif now - self.following_since >= self.following_timeout_ms / 1000.0:
                self.fault(p.ERROR_FOLLOWING)
        else:
            self.following_since = None


class SimJoints(Lifecycle):
    """Simulated joint modules on a virtual CAN bus; ``setup()`` boots them, ``shutdown()``
    ends (:class:`~sortbot.lifecycle.Lifecycle`: ``with`` calls both)."""

    def __init__(
        self, modules: Sequence[SimJointParams], channel: str, interface: str = "virtual"
    ) -> None:
        ids = [m.node_id for m in modules]
        if len(set(ids)) != len(ids):
            raise ValueError(f"simulated joints: node ids must be distinct, got {ids}")
        self._params = tuple(modules)
        self._channel = channel
        self._interface = interface
        self._lock = threading.Lock()
        self._drives: dict[int, _Drive] = {}
        self._network: canopen.Network | None = None
        self._sim_time = 0.0

    @property
    def node_ids(self) -> tuple[int, ...]:
        return tuple(m.node_id for m in self._params)

    def setup(self) -> None:
        """Open the bus and boot every module (boot-up message, then pre-operational)."""
        if self._network is not None:
            return
        can_mod, canopen_mod = require_can()
        bus: can.BusABC = can_mod.Bus(interface=self._interface, channel=self._channel)
        network = canopen_mod.Network(bus)
        network.NOTIFIER_CYCLE = 0.05  # a quick stop(): the rx thread polls this often
        for params in self._params:
            node = canopen_mod.LocalNode(params.node_id, _object_dictionary(canopen_mod))
            network.add_node(node)
            drive = _Drive(params, node)
            self._drives[params.node_id] = drive
            node.add_read_callback(self._reader(drive))
            node.add_write_callback(self._writer(drive))
            network.subscribe(p.rpdo1_cob_id(params.node_id), self._rpdo_handler(drive))
        network.subscribe(p.SYNC_COB_ID, self._on_sync)
        network.connect()
        self._network = network
        for drive in self._drives.values():
            drive.node.nmt.send_command(p.NMT_RESET_NODE)  # boot-up message
            drive.node.nmt.send_command(p.NMT_PRE_OPERATIONAL)

    def shutdown(self) -> None:
        """Stop heartbeats and the receive thread, close the bus. Idempotent."""
        network, self._network = self._network, None
        if network is None:
            return
        for drive in self._drives.values():
            drive.node.nmt.stop_heartbeat()  # type: ignore[no-untyped-call]
        network.disconnect()
        self._drives.clear()

    def kill(self, node_id: int) -> None:
        """Unplug a module: it stops its heartbeat and answers nothing from now on."""
        with self._lock:
            drive = self._drive(node_id)
            drive.alive = False
            drive.node.nmt.stop_heartbeat()  # type: ignore[no-untyped-call]
            if self._network is not None:
                del self._network[node_id]

    def inject_fault(self, node_id: int, code: int = p.ERROR_GENERIC) -> None:
        """Make a module fault at its next SYNC with error ``code`` (e.g. over-current)."""
        with self._lock:
            self._drive(node_id).pending_fault = code

    def snapshot(self, node_id: int) -> DriveSnapshot:
        with self._lock:
            d = self._drive(node_id)
            return DriveSnapshot(
                node_id,
                d.state,
                d.position,
                d.velocity,
                d.target,
                d.error_code,
                d.node.nmt.state,
                d.syncs,
            )

    def _drive(self, node_id: int) -> _Drive:
        try:
            return self._drives[node_id]
        except KeyError:
            raise ValueError(
                f"simulated joints: no running module with node id {node_id}"
            ) from None

    def _reader(self, drive: _Drive) -> Any:
        by_key = {(e.index, e.subindex): e for e in p.OD_ENTRIES}

        def read(index: int, subindex: int, od: object) -> int | None:
            entry = by_key.get((index, subindex))
            with self._lock:
                return None if entry is None else drive.read(entry)

        return read

    def _writer(self, drive: _Drive) -> Any:
        by_key = {(e.index, e.subindex): e for e in p.OD_ENTRIES}

        def write(index: int, subindex: int, od: object, data: bytes) -> None:
            entry = by_key.get((index, subindex))
            if entry is not None:
                with self._lock:
                    drive.write(entry, bytes(data))

        return write

    def _rpdo_handler(self, drive: _Drive) -> Any:
        def on_rpdo1(can_id: int, data: bytearray, timestamp: float) -> None:
            pdo = p.decode_rpdo1(bytes(data))
            with self._lock:
                if drive.alive and drive.node.nmt.state == "OPERATIONAL":
                    drive.controlword, drive.target = pdo.controlword, pdo.target

        return on_rpdo1

    def _on_sync(self, can_id: int, data: bytearray, timestamp: float) -> None:
        network = self._network
        if network is None:
            return
        frames: list[tuple[int, bytes]] = []
        with self._lock:
            for drive in self._drives.values():
                if not drive.alive or drive.node.nmt.state != "OPERATIONAL":
                    continue
                # Simulated time, not the wall clock: the drives are deterministic per SYNC.
                drive.step(drive.syncs * drive.dt)
                node_id = drive.params.node_id
                tpdo1 = p.Tpdo1(drive.statusword(), round(drive.position))
                tpdo2 = p.Tpdo2(round(drive.velocity), drive.error_code)
                frames.append((p.tpdo1_cob_id(node_id), p.encode_tpdo1(tpdo1)))
                frames.append((p.tpdo2_cob_id(node_id), p.encode_tpdo2(tpdo2)))
        for cob_id, payload in frames:
            network.send_message(cob_id, payload)


def sim_joints_for(config: CanArmConfig, positions: dict[str, float] | None = None) -> SimJoints:
    """Simulated modules for every drive of ``config``, on its (virtual) bus channel.

    ``positions`` (rad, by joint name) is where each encoder starts; the rest start at 0 rad.
    """
    start = positions or {}
    return SimJoints(
        [
            SimJointParams(j.node_id, initial_position=j.units.to_counts(start.get(j.name, 0.0)))
            for j in config.modules
        ],
        channel=config.bus.channel,
        interface=config.bus.interface,
    )
