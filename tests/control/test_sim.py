"""The simulator backend: a real pick-and-place, and every failure told with its kind."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

pytest.importorskip("pybullet", reason="the simulator backend needs the 'sim' extra (PyBullet)")

from sortbot.control.base import Manipulator
from sortbot.control.errors import ControlError
from sortbot.control.outcome import execute_intention, split_intention
from sortbot.control.sim import SimRobot
from sortbot.planning.planner import Planner
from sortbot.planning.segment import JointSegment
from sortbot.planning.trajectory import joint_move
from sortbot.reasoning.cases import PICK_AND_PLACE
from sortbot.reasoning.intention import Intention, reuse_solution
from sortbot.scene import SceneObject, SemanticMap
from sortbot.sim import World, random_scene

STEPS = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)


def _intention(scene: SemanticMap, objects: tuple[int, ...], to: int) -> Intention:
    objs = tuple((i, scene.by_id(i).xyz) for i in objects)
    return reuse_solution(STEPS, objs, (to, scene.by_id(to).xyz), (0.0, 0.0, 0.789))


SCENE = SemanticMap(
    objects=(
        SceneObject(1, "apple", "red", "sphere", 0.40, 0.05, 0.6705, 0.09),
        SceneObject(2, "apple", "green", "sphere", 0.45, -0.10, 0.6580, 0.065),
        SceneObject(3, "orange", "orange", "sphere", 0.60, 0.12, 0.6650, 0.08),
        SceneObject(7, "basket", "brown", "box", 0.42, 0.39, 0.675, 0.30),
        SceneObject(8, "basket", "brown", "box", 0.42, -0.39, 0.675, 0.30),
    )
)


@pytest.fixture(scope="module")
def planner() -> Iterator[Planner]:
    with Planner() as p:
        yield p


@pytest.fixture(scope="module")
def robot() -> Iterator[SimRobot]:
    with World(SCENE) as world, SimRobot(world) as arm:
        yield arm


def test_it_is_a_manipulator(robot: SimRobot) -> None:
    assert isinstance(robot, Manipulator)
    assert robot.status.state == "enabled"
    assert np.allclose(robot.read_joints().positions, robot.model.home, atol=0.02)


def test_pick_and_place_ends_in_the_basket(robot: SimRobot, planner: Planner) -> None:
    truth = robot.world.truth()
    outcome = execute_intention(robot, _intention(truth, (1,), 8), planner)
    assert outcome.ok, outcome.sentence
    assert robot.world.container_of(1) == 8
    assert outcome.objects[0].execution_s > 1.0
    assert outcome.sentence.startswith("done")
    assert robot.holding is None


def test_closing_on_nothing_is_a_slipped_grasp(robot: SimRobot) -> None:
    result = robot.gripper("close")  # the arm is home: nothing between the fingers
    assert not result.ok and result.kind == "slipped_grasp"
    assert "nothing" in result.message
    assert robot.gripper("open").ok


def test_a_grasp_of_an_object_far_away_fails_honestly(robot: SimRobot) -> None:
    result = robot.gripper("close", 3)
    assert not result.ok and result.kind == "slipped_grasp"
    assert "not between the fingers" in result.message
    assert robot.holding is None
    robot.gripper("open")


def test_bad_segments_are_refused(robot: SimRobot) -> None:
    home = robot.model.home
    seg = joint_move(robot.model, home, home + 0.1, "fine")
    wrong = JointSegment(("a",) * 6, seg.period, seg.positions, seg.velocities, "wrong names")
    with pytest.raises(ControlError) as err:
        robot.execute(wrong)
    assert err.value.kind == "invalid"
    far = joint_move(robot.model, home + 0.5, home, "far start")
    with pytest.raises(ControlError, match="starts"):
        robot.execute(far)


def test_driving_into_the_table_is_a_collision(robot: SimRobot) -> None:
    start = np.asarray(robot.read_joints().positions)
    down = start + np.array([0.0, 1.3, 0.0, 0.0, 0.0, 0.0])
    result = robot.execute(joint_move(robot.model, start, down, "into the table"))
    assert not result.ok and result.kind in ("collision", "tracking")
    assert "into the table" in result.message
    back = joint_move(robot.model, result.final.positions, robot.model.home, "back")
    assert robot.execute(back).ok


def test_emergency_stop_latches_until_reset(robot: SimRobot) -> None:
    robot.stop()
    assert robot.status.state == "estop"
    home = robot.read_joints().positions
    seg = joint_move(robot.model, home, np.asarray(home) + 0.05, "after estop")
    result = robot.execute(seg)
    assert not result.ok and result.kind == "estop"
    robot.reset()
    assert robot.status.state == "enabled"
    assert robot.execute(seg).ok
    back = joint_move(robot.model, robot.read_joints().positions, robot.model.home, "home")
    assert robot.execute(back).ok


def test_an_unreachable_object_is_told_and_not_a_success(robot: SimRobot, planner: Planner) -> None:
    truth = robot.world.truth()
    far = SemanticMap(
        objects=tuple(
            o if o.id != 3 else SceneObject(3, "orange", "orange", "sphere", 1.5, 0.0, 0.665, 0.08)
            for o in truth
        )
    )
    outcome = execute_intention(robot, _intention(far, (3, 2), 7), planner)
    assert not outcome.ok
    first, second = outcome.objects
    assert first.kind in ("unreachable", "no_ik") and not first.placed
    assert second.kind == "not_attempted"
    assert outcome.sentence.startswith("failed")
    assert robot.world.container_of(3) is None  # nothing moved


def test_split_intention_gives_one_per_object() -> None:
    scene = random_scene(3)
    loose = [o.id for o in scene if o.name not in ("basket", "box")]
    it = _intention(scene, (loose[0], loose[1]), max(o.id for o in scene))
    parts = split_intention(it)
    assert [p.objects for p in parts] == [(loose[0],), (loose[1],)]
    assert sum(len(p.solution) for p in parts) == len(it.solution)
