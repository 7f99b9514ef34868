"""The simulated joint module by itself: raw CANopen frames in, drive behaviour out."""

from __future__ import annotations

import uuid
from collections.abc import Iterator

import pytest

from sortbot.control.can import SimJointParams, SimJoints
from sortbot.control.can import protocol as p
from sortbot.control.can.cia402 import (
    CMD_ENABLE_OPERATION,
    CMD_SHUTDOWN,
    CMD_SWITCH_ON,
    DriveState402,
)

from .conftest import require_can_extra, wait_until

require_can_extra()
import can  # noqa: E402


class Master:
    """A bare-frames master: expedited SDO writes, NMT, RPDO, SYNC."""

    def __init__(self, channel: str) -> None:
        self.bus = can.Bus(interface="virtual", channel=channel)

    def send(self, cob_id: int, data: bytes) -> None:
        self.bus.send(can.Message(arbitration_id=cob_id, data=data, is_extended_id=False))

    def sdo_write(self, node_id: int, entry: p.OdEntry, value: int) -> None:
        payload = entry.encode(value)
        command = 0x23 | ((4 - len(payload)) << 2)
        head = bytes((command, entry.index & 0xFF, entry.index >> 8, entry.subindex))
        self.send(p.SDO_RX_BASE + node_id, head + payload.ljust(4, b"\0"))
        reply = self.expect(p.SDO_TX_BASE + node_id)
        assert reply[0] == 0x60, f"SDO write of {entry.name} aborted: {reply.hex()}"

    def expect(self, cob_id: int, timeout: float = 5.0) -> bytes:
        while (msg := self.bus.recv(timeout)) is not None:
            if msg.arbitration_id == cob_id:
                return bytes(msg.data)
        raise AssertionError(f"no frame 0x{cob_id:03X}")

    def cycle(self, node_id: int, controlword: int, target: int) -> p.Tpdo1:
        self.send(p.rpdo1_cob_id(node_id), p.encode_rpdo1(p.Rpdo1(controlword, target)))
        self.send(p.SYNC_COB_ID, b"")
        return p.decode_tpdo1(self.expect(p.tpdo1_cob_id(node_id)))


@pytest.fixture
def rig() -> Iterator[tuple[SimJoints, Master]]:
    channel = f"sim-{uuid.uuid4().hex}"
    master = Master(channel)
    with SimJoints([SimJointParams(5, initial_position=100)], channel=channel) as sim:
        master.expect(p.heartbeat_cob_id(5))  # the boot-up message
        master.sdo_write(5, p.MODES_OF_OPERATION, p.MODE_CYCLIC_SYNC_POSITION)
        master.sdo_write(5, p.MIN_POSITION_LIMIT, -10_000)
        master.sdo_write(5, p.MAX_POSITION_LIMIT, 10_000)
        master.sdo_write(5, p.FOLLOWING_ERROR_WINDOW, 2_000)
        master.send(p.NMT_COB_ID, bytes((p.NMT_START, 5)))
        for cw in (CMD_SHUTDOWN, CMD_SWITCH_ON, CMD_ENABLE_OPERATION):
            master.cycle(5, cw, 100)
        assert sim.snapshot(5).state is DriveState402.OPERATION_ENABLED
        yield sim, master
    master.bus.shutdown()


def test_the_drive_follows_a_target_and_reports_its_encoder(rig: tuple[SimJoints, Master]) -> None:
    _, master = rig
    feedback = [master.cycle(5, CMD_ENABLE_OPERATION, 1_500) for _ in range(40)]
    assert feedback[0].position < feedback[5].position < feedback[-1].position == 1_500
    assert feedback[-1].statusword & (1 << 10)  # target reached


def test_a_target_beyond_the_software_limits_faults_the_drive(
    rig: tuple[SimJoints, Master],
) -> None:
    sim, master = rig
    master.send(p.rpdo1_cob_id(5), p.encode_rpdo1(p.Rpdo1(CMD_ENABLE_OPERATION, 20_000)))
    master.send(p.SYNC_COB_ID, b"")
    emcy = master.expect(p.emcy_cob_id(5))  # sent as the fault happens, before the TPDOs
    assert int.from_bytes(emcy[:2], "little") == p.ERROR_REFERENCE_LIMIT
    assert p.decode_tpdo2(master.expect(p.tpdo2_cob_id(5))).error_code == p.ERROR_REFERENCE_LIMIT
    assert wait_until(
        lambda: bool(master.cycle(5, 0, 0)) and sim.snapshot(5).state is DriveState402.FAULT
    )


def test_a_following_error_faults_the_drive(rig: tuple[SimJoints, Master]) -> None:
    sim, master = rig
    master.sdo_write(5, p.MAX_PROFILE_VELOCITY, 10_000)  # 100 counts per 10 ms cycle
    for _ in range(20):
        master.cycle(5, CMD_ENABLE_OPERATION, 9_000)
    assert sim.snapshot(5).error_code == p.ERROR_FOLLOWING


def test_a_killed_module_goes_silent(rig: tuple[SimJoints, Master]) -> None:
    sim, master = rig
    sim.kill(5)
    master.send(p.SYNC_COB_ID, b"")
    assert master.bus.recv(0.3) is None or all(
        m.arbitration_id & 0x7F != 5 for m in iter(lambda: master.bus.recv(0.1), None)
    )
