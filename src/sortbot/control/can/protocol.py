"""What goes on the bus: CANopen COB-IDs, the object dictionary entries we use, the fixed PDO
mapping, and joint units (rad ↔ encoder counts). Pure values and functions; see
``docs/can-protocol.md`` for the same in prose.

>>> decode_tpdo1(encode_tpdo1(Tpdo1(statusword=0x0237, position=-4096)))
Tpdo1(statusword=567, position=-4096)
>>> hex(rpdo1_cob_id(3))
'0x203'
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from typing import Final

# CiA 301 predefined connection set: function code + node id.
NMT_COB_ID: Final = 0x000
SYNC_COB_ID: Final = 0x080
EMCY_BASE: Final = 0x080
TPDO1_BASE: Final = 0x180
RPDO1_BASE: Final = 0x200
TPDO2_BASE: Final = 0x280
SDO_TX_BASE: Final = 0x580  # server → client
SDO_RX_BASE: Final = 0x600  # client → server
HEARTBEAT_BASE: Final = 0x700

# NMT command specifiers (CiA 301 §7.2.8.3.1) and heartbeat states.
NMT_START: Final = 0x01
NMT_STOP: Final = 0x02
NMT_PRE_OPERATIONAL: Final = 0x80
NMT_RESET_NODE: Final = 0x81
NMT_STATE_BOOTUP: Final = 0x00
NMT_STATE_STOPPED: Final = 0x04
NMT_STATE_OPERATIONAL: Final = 0x05
NMT_STATE_PRE_OPERATIONAL: Final = 0x7F


@dataclass(frozen=True)
class OdEntry:
    """One object dictionary entry: index, subindex, struct format (little-endian) and access."""

    index: int
    subindex: int
    name: str
    fmt: str  # struct code: "H" u16, "I" u32, "h" i16, "i" i32, "b" i8
    access: str  # "ro", "rw"

    def encode(self, value: int) -> bytes:
        return struct.pack("<" + self.fmt, value)

    def decode(self, data: bytes) -> int:
        (value,) = struct.unpack_from("<" + self.fmt, data)
        return int(value)


# CiA 301 communication objects.
DEVICE_TYPE: Final = OdEntry(0x1000, 0, "Device type", "I", "ro")
ERROR_REGISTER: Final = OdEntry(0x1001, 0, "Error register", "B", "ro")
CYCLE_PERIOD: Final = OdEntry(0x1006, 0, "Communication cycle period (us)", "I", "rw")
HEARTBEAT_TIME: Final = OdEntry(0x1017, 0, "Producer heartbeat time (ms)", "H", "rw")
# CiA 402 drive objects.
ERROR_CODE: Final = OdEntry(0x603F, 0, "Error code", "H", "ro")
CONTROLWORD: Final = OdEntry(0x6040, 0, "Controlword", "H", "rw")
STATUSWORD: Final = OdEntry(0x6041, 0, "Statusword", "H", "ro")
QUICK_STOP_OPTION: Final = OdEntry(0x605A, 0, "Quick stop option code", "h", "rw")
MODES_OF_OPERATION: Final = OdEntry(0x6060, 0, "Modes of operation", "b", "rw")
MODES_DISPLAY: Final = OdEntry(0x6061, 0, "Modes of operation display", "b", "ro")
POSITION_ACTUAL: Final = OdEntry(0x6064, 0, "Position actual value", "i", "ro")
FOLLOWING_ERROR_WINDOW: Final = OdEntry(0x6065, 0, "Following error window", "I", "rw")
FOLLOWING_ERROR_TIMEOUT: Final = OdEntry(0x6066, 0, "Following error time out (ms)", "H", "rw")
VELOCITY_ACTUAL: Final = OdEntry(0x606C, 0, "Velocity actual value", "i", "ro")
TARGET_POSITION: Final = OdEntry(0x607A, 0, "Target position", "i", "rw")
MIN_POSITION_LIMIT: Final = OdEntry(0x607D, 1, "Min position limit", "i", "rw")
MAX_POSITION_LIMIT: Final = OdEntry(0x607D, 2, "Max position limit", "i", "rw")
MAX_PROFILE_VELOCITY: Final = OdEntry(0x607F, 0, "Max profile velocity", "I", "rw")
QUICK_STOP_DECELERATION: Final = OdEntry(0x6085, 0, "Quick stop deceleration", "I", "rw")
SUPPORTED_DRIVE_MODES: Final = OdEntry(0x6502, 0, "Supported drive modes", "I", "ro")

OD_ENTRIES: Final[tuple[OdEntry, ...]] = (
    DEVICE_TYPE,
    ERROR_REGISTER,
    CYCLE_PERIOD,
    HEARTBEAT_TIME,
    ERROR_CODE,
    CONTROLWORD,
    STATUSWORD,
    QUICK_STOP_OPTION,
    MODES_OF_OPERATION,
    MODES_DISPLAY,
    POSITION_ACTUAL,
    FOLLOWING_ERROR_WINDOW,
    FOLLOWING_ERROR_TIMEOUT,
    VELOCITY_ACTUAL,
    TARGET_POSITION,
    MIN_POSITION_LIMIT,
    MAX_POSITION_LIMIT,
    MAX_PROFILE_VELOCITY,
    QUICK_STOP_DECELERATION,
    SUPPORTED_DRIVE_MODES,
)

DEVICE_PROFILE_402: Final = 402  # low 16 bits of 0x1000
MODE_CYCLIC_SYNC_POSITION: Final = 8  # 0x6060 value for CSP
CSP_SUPPORTED_BIT: Final = 1 << 7  # 0x6502 bit for CSP
QUICK_STOP_RAMP_AND_HOLD: Final = 6  # 0x605A: quick stop ramp, stay in Quick Stop Active

# CiA 402 error codes (0x603F / EMCY) the simulated drive raises.
ERROR_FOLLOWING: Final = 0x8611  # following error
ERROR_REFERENCE_LIMIT: Final = 0x8612  # target beyond the software position limits
ERROR_GENERIC: Final = 0x1000


def rpdo1_cob_id(node_id: int) -> int:
    return RPDO1_BASE + node_id


def tpdo1_cob_id(node_id: int) -> int:
    return TPDO1_BASE + node_id


def tpdo2_cob_id(node_id: int) -> int:
    return TPDO2_BASE + node_id


def heartbeat_cob_id(node_id: int) -> int:
    return HEARTBEAT_BASE + node_id


def emcy_cob_id(node_id: int) -> int:
    return EMCY_BASE + node_id


# Fixed PDO mapping (all synchronous, transmission type 1: acted on / sent at each SYNC).
_RPDO1: Final = struct.Struct("<Hi")  # 0x6040 controlword, 0x607A target position
_TPDO1: Final = struct.Struct("<Hi")  # 0x6041 statusword, 0x6064 position actual value
_TPDO2: Final = struct.Struct("<iH")  # 0x606C velocity actual value, 0x603F error code


@dataclass(frozen=True)
class Rpdo1:
    """Master → drive each cycle: controlword and target position (counts)."""

    controlword: int
    target: int


@dataclass(frozen=True)
class Tpdo1:
    """Drive → master after each SYNC: statusword and position actual value (counts)."""

    statusword: int
    position: int


@dataclass(frozen=True)
class Tpdo2:
    """Drive → master after each SYNC: velocity actual value (counts/s) and error code."""

    velocity: int
    error_code: int


def encode_rpdo1(pdo: Rpdo1) -> bytes:
    return _RPDO1.pack(pdo.controlword, pdo.target)


def decode_rpdo1(data: bytes) -> Rpdo1:
    cw, target = _RPDO1.unpack_from(data)
    return Rpdo1(int(cw), int(target))


def encode_tpdo1(pdo: Tpdo1) -> bytes:
    return _TPDO1.pack(pdo.statusword, pdo.position)


def decode_tpdo1(data: bytes) -> Tpdo1:
    sw, position = _TPDO1.unpack_from(data)
    return Tpdo1(int(sw), int(position))


def encode_tpdo2(pdo: Tpdo2) -> bytes:
    return _TPDO2.pack(pdo.velocity, pdo.error_code)


def decode_tpdo2(data: bytes) -> Tpdo2:
    velocity, code = _TPDO2.unpack_from(data)
    return Tpdo2(int(velocity), int(code))


I32_MIN: Final = -(2**31)
I32_MAX: Final = 2**31 - 1


@dataclass(frozen=True)
class JointUnits:
    """Joint radians ↔ motor encoder counts through the reducer.

    ``counts = zero + direction * rad * gear_ratio * counts_per_rev / 2π``

    >>> u = JointUnits(gear_ratio=100.0, counts_per_rev=4096)
    >>> u.to_counts(math.pi)
    204800
    >>> round(u.to_rad(204800), 6)
    3.141593
    """

    gear_ratio: float
    counts_per_rev: int
    zero_counts: int = 0
    direction: int = 1

    def __post_init__(self) -> None:
        if self.gear_ratio <= 0.0 or self.counts_per_rev <= 0:
            raise ValueError("joint units: gear_ratio and counts_per_rev must be > 0")
        if self.direction not in (1, -1):
            raise ValueError(f"joint units: direction must be 1 or -1, got {self.direction}")

    @property
    def counts_per_rad(self) -> float:
        return self.gear_ratio * self.counts_per_rev / (2.0 * math.pi)

    def to_counts(self, rad: float) -> int:
        counts = self.zero_counts + self.direction * round(rad * self.counts_per_rad)
        if not I32_MIN <= counts <= I32_MAX:
            raise ValueError(f"joint units: {rad} rad does not fit a 32-bit position")
        return counts

    def to_rad(self, counts: int) -> float:
        return self.direction * (counts - self.zero_counts) / self.counts_per_rad

    def velocity_to_counts(self, rad_s: float) -> int:
        return round(abs(rad_s) * self.counts_per_rad)

    def velocity_to_rad(self, counts_s: int) -> float:
        return self.direction * counts_s / self.counts_per_rad
