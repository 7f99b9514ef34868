"""Setup without hardware, or without the drives, says what is wrong and how to fix it."""

from __future__ import annotations

import sys
import uuid

import pytest

from sortbot.control import ControlError
from sortbot.control.can import BusConfig, CanArm, CanArmConfig
from sortbot.planning.segment import JointSegment

from .conftest import require_can_extra


def test_without_the_extra_the_error_names_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "can", None)  # as if python-can were not installed
    with pytest.raises(
        ControlError, match=r"needs the 'can' extra \(can missing\): pip install 'sortbot\[can\]'"
    ) as err:
        CanArm().setup()
    assert err.value.kind == "communication"


@pytest.mark.parametrize(
    ("interface", "channel"),
    [("socketcan", "can0"), ("pcan", "PCAN_USBBUS1"), ("slcan", "/dev/ttyACM0")],
)
def test_a_real_interface_without_hardware_gives_a_clear_error(
    interface: str, channel: str
) -> None:
    require_can_extra()
    arm = CanArm(CanArmConfig(bus=BusConfig(interface, channel)))
    with pytest.raises(ControlError) as err:
        arm.setup()
    assert err.value.kind == "communication"
    message = str(err.value)
    assert f"cannot open CAN interface {interface!r} channel {channel!r}" in message
    assert "interface='virtual'" in message
    assert arm.status.state == "disabled"
    arm.shutdown()  # idempotent after a failed setup


def test_silent_drives_time_out_naming_the_node() -> None:
    require_can_extra()
    bus = BusConfig("virtual", f"empty-{uuid.uuid4().hex}")
    with pytest.raises(
        ControlError, match=r"joint1 \(node 1\) on virtual .* did not answer"
    ) as err:
        CanArm(CanArmConfig(bus=bus, sdo_timeout=0.1)).setup()
    assert err.value.kind == "timeout"


def test_motion_before_setup_is_not_ready() -> None:
    arm = CanArm()
    names = arm.joint_names
    seg = JointSegment(names, 0.02, ((0.0,) * 6, (0.0,) * 6), ((0.0,) * 6, (0.0,) * 6), "x")
    with pytest.raises(ControlError) as err:
        arm.execute(seg)
    assert err.value.kind == "not_ready"
    arm.stop()  # harmless when nothing runs
