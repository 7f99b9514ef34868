"""The CAN arm driving the simulated world: the fruit moves as the encoders say, failures told."""

from __future__ import annotations

import threading
import time
import uuid
from collections.abc import Callable, Iterator
from dataclasses import replace

import numpy as np
import pytest

from .conftest import require_can_extra

require_can_extra()
pytest.importorskip("pybullet", reason="the simulated world needs the 'sim' extra (PyBullet)")

from sortbot.control import twin as twin_module  # noqa: E402
from sortbot.control.can import BusConfig, CanArm, SimJoints, sim_joints_for  # noqa: E402
from sortbot.control.can import protocol as p  # noqa: E402
from sortbot.control.can.config import config_for_arm  # noqa: E402
from sortbot.control.errors import ControlError  # noqa: E402
from sortbot.control.outcome import execute_intention  # noqa: E402
from sortbot.control.twin import TwinRobot  # noqa: E402
from sortbot.planning.arm import ArmModel, xarm6  # noqa: E402
from sortbot.planning.planner import Planner  # noqa: E402
from sortbot.planning.trajectory import joint_move  # noqa: E402
from sortbot.reasoning.cases import PICK_AND_PLACE  # noqa: E402
from sortbot.reasoning.intention import reuse_solution  # noqa: E402
from sortbot.scene import SceneObject, SemanticMap  # noqa: E402
from sortbot.sim import World  # noqa: E402

SCENE = SemanticMap(
    objects=(
        # Off the arm's home plane (y = 0), so that a move straight down meets only the table.
        SceneObject(1, "apple", "red", "sphere", 0.40, 0.16, 0.6705, 0.09),
        SceneObject(2, "apple", "green", "sphere", 0.45, -0.15, 0.6580, 0.065),
        SceneObject(7, "basket", "brown", "box", 0.42, 0.39, 0.675, 0.30),
        SceneObject(8, "basket", "brown", "box", 0.42, -0.39, 0.675, 0.30),
    )
)


@pytest.fixture(scope="module")
def model() -> ArmModel:
    return xarm6()


@pytest.fixture
def sim_and_twin(model: ArmModel) -> Iterator[tuple[SimJoints, TwinRobot]]:
    config = config_for_arm(
        model.joint_names,
        tuple(float(v) for v in model.lower),
        tuple(float(v) for v in model.upper),
        tuple(float(v) for v in model.max_velocity),
        BusConfig("virtual", f"twin-{uuid.uuid4().hex}"),
    )
    config = replace(config, heartbeat_timeout=1.0)
    home = dict(zip(model.joint_names, (float(v) for v in model.home), strict=True))
    with (
        World(SCENE) as world,
        sim_joints_for(config, home) as joints,
        TwinRobot(world, CanArm(config), model) as twin,
    ):
        world.settle()
        yield joints, twin


def _twin_joints(twin: TwinRobot) -> np.ndarray:
    return np.asarray(twin.sim.read_joints().positions)


def _once_moved(
    twin: TwinRobot, start: np.ndarray, rad: float, then: Callable[[], None]
) -> threading.Thread:
    """A thread that calls ``then`` once the first joint's encoder is ``rad`` past ``start``
    (where the motion is, not when: a loaded machine moves the arm later)."""

    def watch() -> None:
        give_up = time.monotonic() + 60.0  # (a motion that never starts fails the test, late)
        while abs(twin.read_joints().positions[0] - start[0]) < rad:
            if time.monotonic() > give_up:
                break
            time.sleep(0.001)
        then()

    thread = threading.Thread(target=watch, name="stop-once-moved", daemon=True)
    thread.start()
    return thread


def test_the_twin_starts_and_ends_where_the_encoders_are(
    sim_and_twin: tuple[SimJoints, TwinRobot],
) -> None:
    _, twin = sim_and_twin
    assert twin.status.state == "enabled"
    start = np.asarray(twin.read_joints().positions)
    assert np.allclose(start, twin.model.home, atol=1e-4)  # encoders at home
    assert np.allclose(_twin_joints(twin), start, atol=0.01)
    goal = start + np.array([0.3, -0.1, 0.1, 0.2, -0.2, 0.3])
    result = twin.execute(joint_move(twin.model, start, goal, "turn"))
    assert result.ok, result.message
    encoders = np.asarray(twin.read_joints().positions)
    assert np.allclose(encoders, goal, atol=0.01)
    assert np.allclose(_twin_joints(twin), encoders, atol=0.01)


def test_pick_and_place_over_can_moves_the_fruit_in_the_world(
    sim_and_twin: tuple[SimJoints, TwinRobot], model: ArmModel
) -> None:
    _, twin = sim_and_twin
    truth = twin.world.truth()
    steps = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
    intention = reuse_solution(
        steps, ((2, truth.by_id(2).xyz),), (8, truth.by_id(8).xyz), (0.0, 0.0, 0.789)
    )
    with Planner(model) as planner:
        outcome = execute_intention(twin, intention, planner)
    assert outcome.ok, outcome.sentence
    assert twin.world.container_of(2) == 8 and twin.holding is None
    assert outcome.objects[0].execution_s > 1.0  # the CAN cycles' time


def test_a_drive_fault_stops_the_arm_and_says_so(
    sim_and_twin: tuple[SimJoints, TwinRobot],
) -> None:
    joints, twin = sim_and_twin
    start = np.asarray(twin.read_joints().positions)
    goal = start + np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    faulty = _once_moved(twin, start, 0.2, lambda: joints.inject_fault(1, p.ERROR_GENERIC))
    try:
        result = twin.execute(joint_move(twin.model, start, goal, "long turn"))
    finally:
        faulty.join()
    assert not result.ok and result.kind == "fault"
    assert "joint1" in result.message and "fault" in result.message
    assert twin.status.state == "fault"
    stopped = np.asarray(twin.read_joints().positions)
    assert 0.2 <= stopped[0] - start[0] < 0.99  # stopped on the way
    assert np.allclose(_twin_joints(twin), stopped, atol=0.02)  # the world stopped with it
    again = twin.execute(joint_move(twin.model, stopped, start, "back"))
    assert not again.ok and again.kind == "fault"  # latched until reset


def test_a_twin_starved_of_the_processor_still_follows_the_encoders(
    sim_and_twin: tuple[SimJoints, TwinRobot], monkeypatch: pytest.MonkeyPatch
) -> None:
    """On a loaded machine the twin looks at the encoders seldom (here every 0.25 s, against
    2 ms): the world still follows the path they took, in their time, and no joint lags."""
    _, twin = sim_and_twin
    monkeypatch.setattr(twin_module, "POLL", 0.25)
    start = np.asarray(twin.read_joints().positions)
    goal = start + np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    result = twin.execute(joint_move(twin.model, start, goal, "long turn"))
    assert result.ok, result.message
    assert np.allclose(_twin_joints(twin), goal, atol=0.02)


@pytest.mark.parametrize("first", ["arm", "twin"])
def test_an_emergency_stop_from_another_thread_halts_both(
    sim_and_twin: tuple[SimJoints, TwinRobot], first: str
) -> None:
    """Latched on both whichever side sees the stop first (under load the twin's world can
    see it before the arm's motion thread returns; that path once reset the arm)."""
    _, twin = sim_and_twin
    start = np.asarray(twin.read_joints().positions)
    goal = start + np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])

    def stop() -> None:
        if first == "twin":
            twin.sim.stop()
            time.sleep(0.05)
        twin.stop()

    stopper = _once_moved(twin, start, 0.2, stop)  # mid-turn, however slow the machine
    try:
        result = twin.execute(joint_move(twin.model, start, goal, "long turn"))
    finally:
        stopper.join()  # the stop has been said to both before anything is reset
    assert not result.ok and result.kind == "estop"
    stopped = np.asarray(twin.read_joints().positions)
    assert 0.2 <= stopped[0] - start[0] < 0.99  # halted on the way
    assert twin.status.state == "estop"
    twin.reset()
    assert twin.status.state == "enabled"
    here = twin.read_joints().positions
    assert twin.execute(joint_move(twin.model, here, start, "back")).ok


def test_a_collision_seen_in_the_world_quick_stops_the_arm(
    sim_and_twin: tuple[SimJoints, TwinRobot],
) -> None:
    _, twin = sim_and_twin
    start = np.asarray(twin.read_joints().positions)
    down = start + np.array([0.0, 1.3, 0.0, 0.0, 0.0, 0.0])
    result = twin.execute(joint_move(twin.model, start, down, "into the table"))
    assert not result.ok and result.kind in ("collision", "tracking")
    assert "into the table" in result.message
    assert twin.status.state == "enabled", twin.status.message  # held, ready to back off
    encoders = np.asarray(twin.read_joints().positions)
    assert np.allclose(encoders, _twin_joints(twin), atol=0.02)  # back where the world held it
    back = joint_move(twin.model, encoders, start, "back")
    assert twin.execute(back).ok


def test_segments_for_another_arm_are_refused(sim_and_twin: tuple[SimJoints, TwinRobot]) -> None:
    _, twin = sim_and_twin
    home = twin.read_joints().positions
    seg = joint_move(twin.model, home, np.asarray(home) + 0.1, "fine")
    wrong = replace(seg, joint_names=("a",) * 6)
    with pytest.raises(ControlError) as err:
        twin.execute(wrong)
    assert err.value.kind == "invalid"
    far = joint_move(twin.model, np.asarray(home) + 0.5, home, "far start")
    with pytest.raises(ControlError, match="starts"):
        twin.execute(far)
