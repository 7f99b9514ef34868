"""Fixtures: simulated joint modules and a CanArm on a fresh python-can virtual bus each test."""

from __future__ import annotations

import time
import uuid
from collections.abc import Callable, Iterator

import pytest

from sortbot.control.can import BusConfig, CanArm, CanArmConfig, SimJoints, sim_joints_for

NEEDS_CAN = "python-can and canopen are the optional extra 'can': pip install 'sortbot[can]'"


def require_can_extra() -> None:
    """Skip the calling test module when the extra ``can`` is not installed."""
    pytest.importorskip("can", reason=NEEDS_CAN)
    pytest.importorskip("canopen", reason=NEEDS_CAN)


def wait_until(predicate: Callable[[], bool], timeout: float = 5.0) -> bool:
    """Poll ``predicate`` until true; generous timeouts keep the tests free of timing flakes."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.005)
    return predicate()


@pytest.fixture
def config() -> CanArmConfig:
    # A heartbeat timeout of a second: a loaded 2-core machine must not look like a dead node.
    bus = BusConfig("virtual", f"test-{uuid.uuid4().hex}")
    return CanArmConfig(bus=bus, heartbeat_timeout=1.0)


@pytest.fixture
def sim(config: CanArmConfig) -> Iterator[SimJoints]:
    with sim_joints_for(config) as joints:
        yield joints


@pytest.fixture
def arm(config: CanArmConfig, sim: SimJoints) -> Iterator[CanArm]:
    with CanArm(config) as a:
        yield a
