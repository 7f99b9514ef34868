"""The thin I/O edge: open the CAN bus, and configure one drive over SDO at setup."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from sortbot.control.can import protocol as p
from sortbot.control.can.config import BusConfig, CanArmConfig, JointConfig
from sortbot.control.errors import ControlError

if TYPE_CHECKING:
    import can
    import canopen

_HINTS = {
    "socketcan": "plug in the USB-CAN adapter and bring its link up "
    "(sudo ip link set {channel} up type can bitrate {bitrate})",
    "pcan": "install PEAK's PCAN-Basic driver and plug in the adapter (channel e.g. PCAN_USBBUS1)",
    "slcan": "pip install pyserial and give the adapter's serial port as the channel "
    "(e.g. /dev/ttyACM0)",
}


WITHOUT_HARDWARE = (
    "BusConfig(interface='virtual', channel=...) with the simulated joints "
    "(sortbot.control.can.SimJoints)"
)


def open_bus(
    can_mod: Any, config: BusConfig, without_hardware: str = WITHOUT_HARDWARE
) -> can.BusABC:
    """Open the configured bus, or say which interface failed, how to configure it, and what
    to use without hardware (``without_hardware``)."""
    try:
        bus: can.BusABC = can_mod.Bus(
            interface=config.interface, channel=config.channel, bitrate=config.bitrate
        )
    except Exception as err:  # python-can raises OSError, CanError, ImportError by interface
        hint = _HINTS.get(
            config.interface, "check the interface name (python-can: socketcan, pcan, slcan, ...)"
        ).format(channel=config.channel, bitrate=config.bitrate)
        raise ControlError(
            "communication",
            f"cannot open CAN interface {config.interface!r} channel {config.channel!r} at "
            f"{config.bitrate} bit/s ({err}): {hint}; without hardware, use {without_hardware}",
        ) from err
    return bus


def _where(joint: JointConfig, config: CanArmConfig) -> str:
    bus = config.bus
    return f"{joint.name} (node {joint.node_id}) on {bus.interface} {bus.channel}"


def _upload(
    node: canopen.RemoteNode, entry: p.OdEntry, joint: JointConfig, cfg: CanArmConfig
) -> int:
    return entry.decode(_sdo(node, entry, joint, cfg, None))


def _download(
    node: canopen.RemoteNode, entry: p.OdEntry, value: int, joint: JointConfig, cfg: CanArmConfig
) -> None:
    _sdo(node, entry, joint, cfg, entry.encode(value))


def _sdo(
    node: canopen.RemoteNode,
    entry: p.OdEntry,
    joint: JointConfig,
    cfg: CanArmConfig,
    data: bytes | None,
) -> bytes:
    import canopen

    what = f"0x{entry.index:04X}:{entry.subindex} ({entry.name})"
    try:
        if data is None:
            return bytes(node.sdo.upload(entry.index, entry.subindex))
        node.sdo.download(entry.index, entry.subindex, data)
        return data
    except canopen.SdoCommunicationError as err:
        raise ControlError(
            "timeout",
            f"{_where(joint, cfg)} did not answer an SDO request for {what} ({err}): is it "
            f"powered, is its node id {joint.node_id}, is the bitrate {cfg.bus.bitrate}?",
        ) from err
    except canopen.SdoAbortedError as err:
        raise ControlError("communication", f"{_where(joint, cfg)} refused {what}: {err}") from err


def configure_drive(node: canopen.RemoteNode, joint: JointConfig, cfg: CanArmConfig) -> int:
    """Check the drive is a CiA 402 CSP drive, write its parameters; return its position."""
    device = _upload(node, p.DEVICE_TYPE, joint, cfg)
    if device & 0xFFFF != p.DEVICE_PROFILE_402:
        raise ControlError(
            "communication",
            f"{_where(joint, cfg)} is not a CiA 402 drive (device type 0x{device:08X})",
        )
    if not _upload(node, p.SUPPORTED_DRIVE_MODES, joint, cfg) & p.CSP_SUPPORTED_BIT:
        raise ControlError(
            "communication",
            f"{_where(joint, cfg)} does not support cyclic synchronous position mode",
        )
    units = joint.units
    low, high = sorted((units.to_counts(joint.lower), units.to_counts(joint.upper)))
    window = round(2 * cfg.following_error * units.counts_per_rad)  # the drive is the backstop
    writes = (
        (p.MODES_OF_OPERATION, p.MODE_CYCLIC_SYNC_POSITION),
        (p.CYCLE_PERIOD, round(cfg.cycle_period * 1e6)),
        (p.MIN_POSITION_LIMIT, low),
        (p.MAX_POSITION_LIMIT, high),
        (p.MAX_PROFILE_VELOCITY, units.velocity_to_counts(joint.max_velocity * 1.2)),
        (p.FOLLOWING_ERROR_WINDOW, window),
        (p.FOLLOWING_ERROR_TIMEOUT, max(1, math.ceil(5 * cfg.cycle_period * 1000))),
        (p.QUICK_STOP_OPTION, p.QUICK_STOP_RAMP_AND_HOLD),
        (p.QUICK_STOP_DECELERATION, units.velocity_to_counts(cfg.quick_stop_deceleration)),
    )
    for entry, value in writes:
        _download(node, entry, value, joint, cfg)
    mode = _upload(node, p.MODES_DISPLAY, joint, cfg)
    if mode != p.MODE_CYCLIC_SYNC_POSITION:
        raise ControlError(
            "communication", f"{_where(joint, cfg)} stays in mode {mode}, not CSP (8)"
        )
    return _upload(node, p.POSITION_ACTUAL, joint, cfg)


def start_heartbeat(node: canopen.RemoteNode, joint: JointConfig, cfg: CanArmConfig) -> None:
    _download(node, p.HEARTBEAT_TIME, max(1, round(cfg.heartbeat_period * 1000)), joint, cfg)
