"""The CiA 402 state machine and the units, against values written down from the standard."""

from __future__ import annotations

import math

import pytest

from sortbot.control.can.cia402 import (
    CMD_DISABLE_VOLTAGE,
    CMD_ENABLE_OPERATION,
    CMD_FAULT_RESET,
    CMD_QUICK_STOP,
    CMD_SHUTDOWN,
    CMD_SWITCH_ON,
    DriveState402,
    Goal,
    device_transition,
    next_controlword,
    state_from_statusword,
    statusword_for,
)
from sortbot.control.can.protocol import JointUnits

S = DriveState402


@pytest.mark.parametrize(
    ("statusword", "state"),
    [
        (0x0000, S.NOT_READY_TO_SWITCH_ON),
        (0x0250, S.SWITCH_ON_DISABLED),
        (0x0231, S.READY_TO_SWITCH_ON),
        (0x0233, S.SWITCHED_ON),
        (0x0237, S.OPERATION_ENABLED),
        (0x0217, S.QUICK_STOP_ACTIVE),
        (0x021F, S.FAULT_REACTION_ACTIVE),
        (0x0218, S.FAULT),
    ],
)
def test_statusword_coding(statusword: int, state: DriveState402) -> None:
    assert state_from_statusword(statusword) is state
    assert state_from_statusword(statusword_for(state)) is state


def test_enable_path_master_and_device_agree() -> None:
    state, last, sent = S.SWITCH_ON_DISABLED, 0, []
    for _ in range(5):
        cw = next_controlword(state, Goal.ENABLED, last)
        sent.append(cw)
        state, last = device_transition(state, cw, last), cw
    assert sent[:3] == [CMD_SHUTDOWN, CMD_SWITCH_ON, CMD_ENABLE_OPERATION]
    assert state is S.OPERATION_ENABLED


def test_quick_stop_holds_until_reset() -> None:
    state = device_transition(S.OPERATION_ENABLED, CMD_QUICK_STOP, CMD_ENABLE_OPERATION)
    assert state is S.QUICK_STOP_ACTIVE
    assert next_controlword(state, Goal.ENABLED, CMD_QUICK_STOP) == CMD_QUICK_STOP  # latched
    assert next_controlword(state, Goal.RESET_AND_ENABLE, CMD_QUICK_STOP) == CMD_DISABLE_VOLTAGE
    assert device_transition(state, CMD_DISABLE_VOLTAGE, CMD_QUICK_STOP) is S.SWITCH_ON_DISABLED


def test_fault_reset_needs_a_rising_edge_of_bit_7() -> None:
    assert device_transition(S.FAULT, CMD_FAULT_RESET, CMD_FAULT_RESET) is S.FAULT
    assert device_transition(S.FAULT, CMD_FAULT_RESET, 0) is S.SWITCH_ON_DISABLED
    assert next_controlword(S.FAULT, Goal.ENABLED, 0) == CMD_DISABLE_VOLTAGE  # no silent reset
    assert next_controlword(S.FAULT, Goal.RESET_AND_ENABLE, 0) == CMD_FAULT_RESET
    assert next_controlword(S.FAULT, Goal.RESET_AND_ENABLE, CMD_FAULT_RESET) == 0


def test_units_round_trip_through_the_reducer() -> None:
    units = JointUnits(gear_ratio=101.0, counts_per_rev=131072, zero_counts=1000, direction=-1)
    for rad in (-2.5, 0.0, 0.001, math.pi):
        assert units.to_rad(units.to_counts(rad)) == pytest.approx(rad, abs=1e-6)
    assert units.to_counts(0.0) == 1000
    assert units.to_counts(0.1) < 1000  # direction -1
    with pytest.raises(ValueError, match="32-bit"):
        units.to_counts(1e6)
