"""CanArm against simulated CiA 402 joint modules on python-can's virtual bus."""

from __future__ import annotations

import math
import threading
import time
from dataclasses import replace

import pytest

from sortbot.control import ControlError, ExecutionResult, Manipulator
from sortbot.control.can import CanArm, CanArmConfig, SimJoints
from sortbot.control.can import protocol as p
from sortbot.control.can.cia402 import DriveState402
from sortbot.planning.segment import JointSegment

from .conftest import require_can_extra, wait_until

require_can_extra()
import can  # noqa: E402

S = DriveState402
ARM_IDS = (1, 2, 3, 4, 5, 6)


def segment(
    arm: CanArm,
    start: tuple[float, ...],
    goal: tuple[float, ...],
    duration: float,
    label: str = "move",
) -> JointSegment:
    """A quintic (rest-to-rest) joint segment sampled at 20 ms."""
    period = 0.02
    n = max(2, round(duration / period) + 1)
    positions, velocities = [], []
    for k in range(n):
        s = k / (n - 1)
        blend = 10 * s**3 - 15 * s**4 + 6 * s**5
        rate = (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
        positions.append(tuple(a + (b - a) * blend for a, b in zip(start, goal, strict=True)))
        velocities.append(tuple((b - a) * rate for a, b in zip(start, goal, strict=True)))
    return JointSegment(arm.joint_names, period, tuple(positions), tuple(velocities), label)


def hold(arm: CanArm, label: str = "hold") -> JointSegment:
    q = arm.read_joints().positions
    return segment(arm, q, q, 0.04, label)


def test_enable_sequence_reaches_operation_enabled_in_csp(arm: CanArm, sim: SimJoints) -> None:
    assert isinstance(arm, Manipulator)
    assert arm.status.state == "enabled"
    for node_id in (*ARM_IDS, 7):
        snap = sim.snapshot(node_id)
        assert snap.state is S.OPERATION_ENABLED
        assert snap.nmt_state == "OPERATIONAL"
        assert snap.error_code == 0
    assert arm.read_joints().positions == (0.0,) * 6


def test_position_command_and_encoder_feedback_converge(
    arm: CanArm, sim: SimJoints, config: CanArmConfig
) -> None:
    goal = (0.3, -0.2, -0.5, 0.4, 0.6, -0.7)
    result = arm.execute(segment(arm, (0.0,) * 6, goal, 0.4))
    assert result.ok, result.message
    assert wait_until(
        lambda: all(
            abs(a - b) < 1e-3 for a, b in zip(arm.read_joints().positions, goal, strict=True)
        )
    )
    assert wait_until(  # the encoders, in counts
        lambda: all(
            abs(sim.snapshot(j.node_id).position - j.units.to_counts(q)) < 5
            for j, q in zip(config.joints, goal, strict=True)
        )
    )


def test_trajectory_is_followed_within_tolerance(config: CanArmConfig, sim: SimJoints) -> None:
    tight = replace(config, following_error=0.05, settle_tolerance=0.002)
    with CanArm(tight) as arm:
        there = (0.5, 0.4, -0.8, 1.0, 0.5, -1.0)
        first = arm.execute(segment(arm, (0.0,) * 6, there, 0.8, "out"))
        back = arm.execute(segment(arm, first.final.positions, (0.0,) * 6, 0.8, "back"))
        assert first.ok and back.ok, (first.message, back.message)
        assert first.elapsed_s == pytest.approx(0.8, abs=0.1)
        assert all(abs(q) <= 0.002 for q in back.final.positions)


def test_joint_limits_are_refused_before_anything_is_sent(
    arm: CanArm, sim: SimJoints, config: CanArmConfig
) -> None:
    spy = can.Bus(interface="virtual", channel=config.bus.channel)
    try:
        too_far = (0.0, 2.5, 0.0, 0.0, 0.0, 0.0)  # joint2's upper limit is 2.09 rad
        with pytest.raises(ControlError, match=r"joint2 = .* outside its limits") as err:
            arm.execute(segment(arm, (0.0,) * 6, too_far, 1.0))
        assert err.value.kind == "invalid"
        assert wait_until(lambda: sim.snapshot(2).syncs > 10)  # the cycle runs on, holding
        joint2 = config.joints[1]
        sent = []
        while (msg := spy.recv(0.0)) is not None:
            if msg.arbitration_id == p.rpdo1_cob_id(2):
                sent.append(p.decode_rpdo1(bytes(msg.data)).target)
        assert sent and max(sent) == 0 < joint2.units.to_counts(joint2.upper)
    finally:
        spy.shutdown()
    with pytest.raises(ControlError, match="starts joint1") as start:
        arm.execute(segment(arm, (0.5,) + (0.0,) * 5, (0.5,) + (0.0,) * 5, 0.1))
    assert start.value.kind == "invalid"


def run_in_thread(fn: object) -> tuple[threading.Thread, list[ExecutionResult]]:
    out: list[ExecutionResult] = []
    thread = threading.Thread(target=lambda: out.append(fn()))  # type: ignore[operator]
    thread.start()
    return thread, out


def test_emergency_stop_halts_all_joints_and_refuses_motion_until_reset(
    arm: CanArm, sim: SimJoints, config: CanArmConfig
) -> None:
    long = segment(arm, (0.0,) * 6, (1.5, 1.0, -1.5, 1.5, 1.5, 1.5), 3.0, "long")
    thread, out = run_in_thread(lambda: arm.execute(long))
    counts = config.joints[0].units.counts_per_rad
    assert wait_until(lambda: sim.snapshot(1).position > 0.1 * counts)
    arm.stop()
    thread.join(10.0)
    assert out[0].kind == "estop" and not out[0].ok
    assert arm.status.state == "estop"
    assert wait_until(lambda: all(sim.snapshot(i).state is S.QUICK_STOP_ACTIVE for i in ARM_IDS))
    assert wait_until(lambda: all(sim.snapshot(i).velocity == 0.0 for i in ARM_IDS))
    held = [sim.snapshot(i).position for i in ARM_IDS]
    assert held[0] < 1.4 * counts  # stopped well short of the goal
    syncs = sim.snapshot(1).syncs
    assert wait_until(lambda: sim.snapshot(1).syncs > syncs + 20)
    assert [sim.snapshot(i).position for i in ARM_IDS] == held  # holding

    refused = arm.execute(hold(arm))
    assert refused.kind == "estop" and "refused" in refused.message
    assert arm.gripper("close").kind == "estop"
    assert arm.status.state == "estop"

    arm.reset()
    assert arm.status.state == "enabled"
    assert all(sim.snapshot(i).state is S.OPERATION_ENABLED for i in ARM_IDS)
    assert arm.execute(hold(arm)).ok


def test_a_dead_node_is_detected_and_everything_stops(arm: CanArm, sim: SimJoints) -> None:
    long = segment(arm, (0.0,) * 6, (1.0, 1.0, -1.0, 0.0, 0.0, 0.0), 3.0, "long")
    thread, out = run_in_thread(lambda: arm.execute(long))
    assert wait_until(lambda: sim.snapshot(1).position > 1000)
    sim.kill(4)
    thread.join(10.0)
    assert out[0].kind == "timeout"
    assert arm.status.state == "fault"
    assert "joint4 (node 4) stopped answering" in arm.status.message
    others = (1, 2, 3, 5, 6, 7)
    assert wait_until(lambda: all(sim.snapshot(i).state is S.QUICK_STOP_ACTIVE for i in others))
    with pytest.raises(ControlError, match=r"joint4 .* still not answering") as err:
        arm.reset()
    assert err.value.kind == "timeout"


def test_fault_then_reset_then_enabled(arm: CanArm, sim: SimJoints) -> None:
    sim.inject_fault(2, code=0x2310)  # over-current
    assert wait_until(lambda: arm.status.state == "fault")
    assert "joint2 (node 2) drive fault, error code 0x2310" in arm.status.message
    assert wait_until(lambda: sim.snapshot(2).state is S.FAULT)
    assert arm.execute(hold(arm)).kind == "fault"

    arm.reset()
    assert arm.status.state == "enabled"
    assert sim.snapshot(2).state is S.OPERATION_ENABLED and sim.snapshot(2).error_code == 0
    result = arm.execute(
        segment(arm, arm.read_joints().positions, (0.2, 0.2, -0.2, 0.2, 0.2, 0.2), 0.3)
    )
    assert result.ok, result.message


def test_gripper_opens_and_closes(arm: CanArm, sim: SimJoints, config: CanArmConfig) -> None:
    finger = config.gripper.joint
    opened = arm.gripper("open", object_id=3)
    assert opened.ok and opened.object_id == 3
    opened_at = finger.units.to_counts(config.gripper.open_position)
    assert wait_until(lambda: abs(sim.snapshot(7).position - opened_at) < 5)
    assert arm.gripper("close").ok
    closed_at = finger.units.to_counts(config.gripper.closed_position)
    assert wait_until(lambda: abs(sim.snapshot(7).position - closed_at) < 5)


def test_the_drive_faults_when_it_cannot_follow(config: CanArmConfig) -> None:
    slow = math.radians(5) * config.joints[0].units.counts_per_rad  # counts/s
    sluggish = SimJoints(
        [p_ for p_ in _params(config, max_velocity={1: int(slow)})], channel=config.bus.channel
    )
    with sluggish, CanArm(config) as arm:
        result = arm.execute(segment(arm, (0.0,) * 6, (1.0,) + (0.0,) * 5, 1.0))
        assert result.kind == "tracking"
        assert "joint1" in result.message and arm.status.state == "fault"


def _params(config: CanArmConfig, max_velocity: dict[int, int]) -> list:  # type: ignore[type-arg]
    from sortbot.control.can import SimJointParams

    return [
        SimJointParams(j.node_id, max_velocity=max_velocity.get(j.node_id, 1_000_000))
        for j in config.modules
    ]


def test_a_master_starved_of_the_processor_does_not_take_its_drives_for_dead(
    arm: CanArm, sim: SimJoints
) -> None:
    # Holding the master's lock stops its cycle and its receiving alike, as a process starved of
    # the processor is stopped; when it runs again the cycle can look before the frames that
    # waited meanwhile are read. Silence the master did not hear is no dead drive.
    for _ in range(3):
        with arm._lock:
            time.sleep(1.5 * arm.config.heartbeat_timeout)
        time.sleep(0.2)
        assert arm.status.state == "enabled", arm.status.message
    assert arm.execute(hold(arm)).ok
