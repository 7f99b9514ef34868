"""The CiA 402 drive state machine: statusword decoding, controlword commands, the device-side
transitions (used by the simulated joint) and the master-side next command toward a goal.

>>> state_from_statusword(0x0237)
<DriveState402.OPERATION_ENABLED: 'operation enabled'>
>>> hex(next_controlword(DriveState402.SWITCH_ON_DISABLED, Goal.ENABLED, last=0))
'0x6'
"""

from __future__ import annotations

from enum import Enum
from typing import Final


class DriveState402(Enum):
    """The states of CiA 402 §6.3 (Figure 'Drive state machine')."""

    NOT_READY_TO_SWITCH_ON = "not ready to switch on"
    SWITCH_ON_DISABLED = "switch on disabled"
    READY_TO_SWITCH_ON = "ready to switch on"
    SWITCHED_ON = "switched on"
    OPERATION_ENABLED = "operation enabled"
    QUICK_STOP_ACTIVE = "quick stop active"
    FAULT_REACTION_ACTIVE = "fault reaction active"
    FAULT = "fault"


S = DriveState402

# Statusword bits.
SW_READY_TO_SWITCH_ON: Final = 1 << 0
SW_SWITCHED_ON: Final = 1 << 1
SW_OPERATION_ENABLED: Final = 1 << 2
SW_FAULT: Final = 1 << 3
SW_VOLTAGE_ENABLED: Final = 1 << 4
SW_QUICK_STOP: Final = 1 << 5  # active low: 0 = quick stop in progress
SW_SWITCH_ON_DISABLED: Final = 1 << 6
SW_WARNING: Final = 1 << 7
SW_REMOTE: Final = 1 << 9
SW_TARGET_REACHED: Final = 1 << 10
SW_INTERNAL_LIMIT: Final = 1 << 11
SW_CSP_FOLLOWING: Final = 1 << 12  # CSP: drive follows the command value
SW_FOLLOWING_ERROR: Final = 1 << 13

# Controlword bits and commands.
CW_SWITCH_ON: Final = 1 << 0
CW_ENABLE_VOLTAGE: Final = 1 << 1
CW_QUICK_STOP: Final = 1 << 2  # active low: 0 = quick stop
CW_ENABLE_OPERATION: Final = 1 << 3
CW_FAULT_RESET: Final = 1 << 7

CMD_SHUTDOWN: Final = 0x06
CMD_SWITCH_ON: Final = 0x07
CMD_DISABLE_OPERATION: Final = 0x07
CMD_ENABLE_OPERATION: Final = 0x0F
CMD_DISABLE_VOLTAGE: Final = 0x00
CMD_QUICK_STOP: Final = 0x02
CMD_FAULT_RESET: Final = 0x80

# (mask, value) → state, checked in order (CiA 402 Table 'State coding').
_CODING: Final[tuple[tuple[int, int, DriveState402], ...]] = (
    (0x4F, 0x00, S.NOT_READY_TO_SWITCH_ON),
    (0x4F, 0x40, S.SWITCH_ON_DISABLED),
    (0x6F, 0x21, S.READY_TO_SWITCH_ON),
    (0x6F, 0x23, S.SWITCHED_ON),
    (0x6F, 0x27, S.OPERATION_ENABLED),
    (0x6F, 0x07, S.QUICK_STOP_ACTIVE),
    (0x4F, 0x0F, S.FAULT_REACTION_ACTIVE),
    (0x4F, 0x08, S.FAULT),
)

_STATE_BITS: Final[dict[DriveState402, int]] = {
    S.NOT_READY_TO_SWITCH_ON: 0x00,
    S.SWITCH_ON_DISABLED: 0x40,
    S.READY_TO_SWITCH_ON: 0x21,
    S.SWITCHED_ON: 0x23,
    S.OPERATION_ENABLED: 0x27,
    S.QUICK_STOP_ACTIVE: 0x07,
    S.FAULT_REACTION_ACTIVE: 0x0F,
    S.FAULT: 0x08,
}


def state_from_statusword(statusword: int) -> DriveState402 | None:
    """The drive state a statusword codes, or None for a coding the standard does not define."""
    for mask, value, state in _CODING:
        if statusword & mask == value:
            return state
    return None


def statusword_for(state: DriveState402, extra: int = 0) -> int:
    """The statusword a drive in ``state`` reports (voltage enabled, remote), plus ``extra``.

    >>> state_from_statusword(statusword_for(DriveState402.QUICK_STOP_ACTIVE))
    <DriveState402.QUICK_STOP_ACTIVE: 'quick stop active'>
    """
    bits = _STATE_BITS[state] | SW_REMOTE | extra
    if state not in (S.NOT_READY_TO_SWITCH_ON, S.SWITCH_ON_DISABLED):
        bits |= SW_VOLTAGE_ENABLED
    return bits & ~(SW_QUICK_STOP if state is S.QUICK_STOP_ACTIVE else 0)


def _command(cw: int) -> str:
    """Decode a controlword into the command name of CiA 402 Table 'Device control commands'."""
    if cw & 0x0F == 0x0F or cw & 0x0F == 0x07:
        return "switch on" if cw & CW_ENABLE_OPERATION == 0 else "enable operation"
    if cw & 0x07 == 0x06:
        return "shutdown"
    if cw & CW_ENABLE_VOLTAGE == 0:
        return "disable voltage"
    if cw & 0x06 == 0x02:
        return "quick stop"
    return "none"


def device_transition(
    state: DriveState402, cw: int, last_cw: int, quick_stop_holds: bool = True
) -> DriveState402:
    """The drive's next state on controlword ``cw`` (the previous one was ``last_cw``).

    Transition numbers are those of CiA 402. ``quick_stop_holds`` is a quick stop option code
    of 5..8: the drive stays in Quick Stop Active (holding) until disable voltage (12) or
    enable operation (16).

    >>> device_transition(DriveState402.FAULT, 0x80, 0x00)
    <DriveState402.SWITCH_ON_DISABLED: 'switch on disabled'>
    """
    command = _command(cw)
    if state is S.NOT_READY_TO_SWITCH_ON:
        return S.SWITCH_ON_DISABLED  # 1: self-test done
    if state is S.FAULT:
        rising = cw & CW_FAULT_RESET and not last_cw & CW_FAULT_RESET
        return S.SWITCH_ON_DISABLED if rising else S.FAULT  # 15
    if state is S.FAULT_REACTION_ACTIVE:
        return S.FAULT  # 14: reaction done
    if cw & CW_FAULT_RESET:
        return state  # fault reset outside Fault: no effect
    if state is S.SWITCH_ON_DISABLED:
        return S.READY_TO_SWITCH_ON if command == "shutdown" else state  # 2
    if state is S.READY_TO_SWITCH_ON:
        if command in ("switch on", "enable operation"):
            return S.SWITCHED_ON  # 3 (4 follows on the next cycle)
        if command in ("disable voltage", "quick stop"):
            return S.SWITCH_ON_DISABLED  # 7
        return state
    if state is S.SWITCHED_ON:
        if command == "enable operation":
            return S.OPERATION_ENABLED  # 4
        if command == "shutdown":
            return S.READY_TO_SWITCH_ON  # 6
        if command in ("disable voltage", "quick stop"):
            return S.SWITCH_ON_DISABLED  # 10
        return state
    if state is S.OPERATION_ENABLED:
        if command == "switch on":
            return S.SWITCHED_ON  # 5
        if command == "shutdown":
            return S.READY_TO_SWITCH_ON  # 8
        if command == "disable voltage":
            return S.SWITCH_ON_DISABLED  # 9
        if command == "quick stop":
            return S.QUICK_STOP_ACTIVE  # 11
        return state
    # Quick Stop Active
    if command == "disable voltage":
        return S.SWITCH_ON_DISABLED  # 12
    if command == "enable operation" and quick_stop_holds:
        return S.OPERATION_ENABLED  # 16
    return state


class Goal(Enum):
    """What the master wants a drive to be doing."""

    ENABLED = "enabled"  # Operation Enabled, following the target
    RESET_AND_ENABLE = "reset and enable"  # clear a fault or quick stop first
    QUICK_STOP = "quick stop"  # brake on the quick stop ramp and hold
    DISABLED = "disabled"  # Switch On Disabled, no torque


def next_controlword(state: DriveState402 | None, goal: Goal, last: int) -> int:
    """The controlword that moves a drive in ``state`` one step toward ``goal``.

    A fault is only reset for ``RESET_AND_ENABLE``, by a rising edge of bit 7 (so the reset
    alternates 0x80 / 0x00 until the drive leaves Fault). ``ENABLED`` never leaves Quick Stop
    Active: an emergency stop holds until a reset.
    """
    if goal is Goal.DISABLED or state is None:
        return CMD_DISABLE_VOLTAGE
    if state in (S.FAULT, S.FAULT_REACTION_ACTIVE):
        if goal is Goal.RESET_AND_ENABLE and not last & CW_FAULT_RESET:
            return CMD_FAULT_RESET
        return CMD_DISABLE_VOLTAGE
    if goal is Goal.QUICK_STOP:
        if state in (S.OPERATION_ENABLED, S.QUICK_STOP_ACTIVE):
            return CMD_QUICK_STOP
        return CMD_DISABLE_VOLTAGE
    if state is S.QUICK_STOP_ACTIVE:
        return CMD_DISABLE_VOLTAGE if goal is Goal.RESET_AND_ENABLE else CMD_QUICK_STOP
    if state is S.SWITCH_ON_DISABLED or state is S.NOT_READY_TO_SWITCH_ON:
        return CMD_SHUTDOWN
    if state is S.READY_TO_SWITCH_ON:
        return CMD_SWITCH_ON
    return CMD_ENABLE_OPERATION  # Switched On → Operation Enabled, and staying there
