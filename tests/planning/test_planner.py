"""The planner: whole plans on random scenes, and each failure kind told."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from sortbot.planning.errors import PlanningError
from sortbot.planning.planner import Planner
from sortbot.planning.segment import GripperEvent, JointSegment
from sortbot.planning.world_state import WorldState
from sortbot.scene import SceneObject, SemanticMap
from sortbot.sim import random_scene

from .conftest import sort_intention


def _targets(scene: SemanticMap) -> tuple[list[int], list[int]]:
    loose = [o.id for o in scene if o.name not in ("basket", "box")]
    containers = [o.id for o in scene if o.name in ("basket", "box")]
    return loose, containers


def test_plans_are_continuous_and_follow_the_paper_sequence(planner: Planner) -> None:
    scene = random_scene(6)
    loose, containers = _targets(scene)
    state = WorldState.from_map(scene, planner.home)
    plan = planner.plan(sort_intention(scene, (loose[0],), containers[0]), state)
    kinds = [s.command if isinstance(s, GripperEvent) else "move" for s in plan.steps]
    assert kinds[:5] == ["move", "open", "move", "close", "move"]
    assert kinds[-2:] == ["open", "move"]
    segments = plan.segments
    assert np.allclose(segments[0].start, state.joints)
    for a, b in itertools.pairwise(segments):
        assert np.allclose(a.goal, b.start)
    assert np.allclose(segments[-1].goal, planner.home)
    assert [s.cartesian for s in segments[1:3]] == [True, True]  # descend and lift
    assert plan.planning_time_s > 0 and plan.duration > 1.0


def test_two_objects_are_planned_in_turn(planner: Planner) -> None:
    scene = random_scene(3)
    loose, containers = _targets(scene)
    plan = planner.plan(
        sort_intention(scene, (loose[0], loose[4]), containers[1]),
        WorldState.from_map(scene, planner.home),
    )
    closes = [
        s.object_id for s in plan.steps if isinstance(s, GripperEvent) and s.command == "close"
    ]
    assert closes == [loose[0], loose[4]]


def _with(scene: SemanticMap, obj: SceneObject) -> SemanticMap:
    return SemanticMap(objects=(*scene.objects, obj))


def test_an_object_out_of_reach_is_unreachable(planner: Planner) -> None:
    scene = _with(random_scene(6), SceneObject(50, "apple", "red", "sphere", 1.45, 0.0, 0.67, 0.09))
    _, containers = _targets(scene)
    with pytest.raises(PlanningError, match="out of reach") as err:
        planner.plan(
            sort_intention(scene, (50,), containers[0]), WorldState.from_map(scene, planner.home)
        )
    assert err.value.kind == "unreachable" and err.value.object_id == 50


def test_a_boxed_in_object_is_a_collision(planner: Planner) -> None:
    # Tall cans touching an apple all around: no room for the fingers.
    objs = [SceneObject(1, "apple", "red", "sphere", 0.45, 0.0, 0.6675, 0.085)]
    for k in range(8):
        a = k * np.pi / 4
        dx, dy = 0.079 * np.cos(a), 0.079 * np.sin(a)
        objs.append(SceneObject(k + 2, "can", "red", "cylinder", 0.45 + dx, dy, 0.6875, 0.125))
    objs.append(SceneObject(20, "basket", "brown", "box", 0.42, -0.38, 0.675, 0.30))
    scene = SemanticMap(objects=tuple(objs))
    with pytest.raises(PlanningError) as err:
        planner.plan(sort_intention(scene, (1,), 20), WorldState.from_map(scene, planner.home))
    assert err.value.kind == "collision"
    assert "would touch" in str(err.value)


def test_collision_check_finds_the_table(planner: Planner) -> None:
    from sortbot.planning.trajectory import joint_move

    scene = random_scene(6)
    planner._scene.update(WorldState.from_map(scene, planner.home))
    down = np.asarray(planner.model.home) + np.array([0.0, 1.2, 0.0, 0.0, 0.0, 0.0])
    seg: JointSegment = joint_move(planner.model, planner.home, down, "into the table")
    with pytest.raises(PlanningError, match="into the table") as err:
        planner._scene.check(seg)
    assert err.value.kind == "collision"


def test_home_plan_starts_where_the_arm_is(planner: Planner) -> None:
    scene = random_scene(6)
    q = tuple(v + 0.05 for v in planner.home)
    plan = planner.plan_home(WorldState.from_map(scene, q))
    assert np.allclose(plan.segments[0].start, q) and np.allclose(
        plan.segments[0].goal, planner.home
    )


def test_skipping_samples_misses_no_collision(planner: Planner) -> None:
    # Conservative advancement must agree with checking every sample.
    from sortbot.planning.trajectory import joint_move

    scene = random_scene(11)
    planner._scene.update(WorldState.from_map(scene, planner.home))
    rng = np.random.default_rng(5)
    for _ in range(6):
        goal = np.asarray(planner.model.home) + rng.uniform(-0.9, 0.9, 6) * [1, 0.8, 0.8, 1, 1, 1]
        goal = np.clip(goal, planner.model.lower, planner.model.upper)
        seg = joint_move(planner.model, planner.home, goal, "random")
        every = [
            planner._scene.contacts(np.asarray(q), frozenset(), None)[0] for q in seg.positions
        ]
        dense_hit = any(hit is not None for hit in every)
        try:
            planner._scene.check(seg)
            sparse_hit = False
        except PlanningError:
            sparse_hit = True
        assert sparse_hit == dense_hit


def test_each_parts_travel_bounds_its_motion(planner: Planner) -> None:
    # The per-part bound that lets samples be skipped: no link moves farther between samples.
    from sortbot.planning.trajectory import joint_move

    scene = planner._scene
    scene.update(WorldState.from_map(random_scene(11), planner.home))
    p, cid, arm = scene._p, scene._cid, scene._arm
    rng = np.random.default_rng(3)
    for _ in range(3):
        goal = np.clip(
            np.asarray(planner.model.home) + rng.uniform(-0.8, 0.8, 6),
            planner.model.lower,
            planner.model.upper,
        )
        positions = np.asarray(joint_move(planner.model, planner.home, goal, "random").positions)
        travel = scene._travel(positions, None)
        assert travel[:, :2].max() == 0.0  # the base and the housing under joint 1 never move
        points = []
        for q in positions:
            scene.set_joints(q)
            states = [p.getLinkState(arm, i, physicsClientId=cid) for i in scene._links[1:]]
            points.append([s[0] for s in states])  # each link's centre of mass
        moved = np.linalg.norm(np.diff(np.asarray(points), axis=0), axis=2)  # (N - 1, L - 1)
        assert np.all(moved <= travel[1:, 1:-1] + 1e-9)
        assert travel[1:, 2:-1].sum() > 0.0


def test_a_lift_that_would_rub_a_touching_neighbour_retreats_away_from_it(
    planner: Planner,
) -> None:
    # A lying banana touching a big apple, whose equator is higher than the banana's middle:
    # lifted straight up, the banana's side runs into the apple's bulge. The lift first moves
    # up and away from the apple, then straight up.
    import math

    from sortbot.planning.kinematics import tcp_pose, top_down
    from sortbot.planning.planner import RETREAT, _carried
    from sortbot.planning.solution import parse_solution, pick_place
    from sortbot.planning.trajectory import cartesian_line

    scene = planner._scene
    basket = SceneObject(9, "basket", "brown", "box", 0.42, 0.38, 0.675, 0.30)
    banana = SceneObject(1, "banana", "yellow", "cylinder", 0.32, -0.15, 0.642, 0.198)

    def world(dy: float) -> SemanticMap:
        apple = SceneObject(2, "apple", "red", "sphere", 0.32, -0.15 - dy, 0.670, 0.09)
        return SemanticMap((banana, apple, basket))

    lo, hi = 0.0, 0.12  # the apple slid sideways until 0.5 mm from the banana
    for _ in range(25):
        mid = (lo + hi) / 2
        scene.update(WorldState.from_map(world(mid), planner.home))
        pts = scene._p.getClosestPoints(
            scene._bodies[1][1], scene._bodies[2][1], 0.2, physicsClientId=scene._cid
        )
        lo, hi = (lo, mid) if min(pt[8] for pt in pts) > 0.0005 else (mid, hi)
    touching = world(hi)
    state = WorldState.from_map(touching, planner.home)
    intention = sort_intention(touching, (1,), 9)

    # Straight up would rub the apple.
    scene.update(state)
    pp = pick_place(planner.model, parse_solution(intention)[0], 9, state, scene)
    grasp, up = top_down(*pp.grasp, pp.yaw), top_down(*pp.lift, pp.yaw)
    q = planner.plan(intention, state).segments[1].goal  # where the descent ends
    carried = _carried(planner.model, q, state.get(1).xyz, state.get(1).quat, 1)
    straight = cartesian_line(planner.model, q, grasp, up, "straight")
    with pytest.raises(PlanningError, match="carried object 1 would touch object 2"):
        scene.check(straight, ignore=frozenset({1}), carried=carried, gripper_gap=pp.width)

    plan = planner.plan(intention, state)
    first, rise = (s for s in plan.segments if s.label.startswith("lift 1"))
    move = tcp_pose(planner.model, first.goal)[:3, 3] - tcp_pose(planner.model, first.start)[:3, 3]
    towards_apple = np.asarray(touching.by_id(2).xyz[:2]) - np.asarray(banana.xyz[:2])
    assert move[2] == pytest.approx(RETREAT, abs=1e-3)
    assert math.hypot(*move[:2]) == pytest.approx(RETREAT, abs=1e-3)
    assert float(np.dot(move[:2], towards_apple)) < 0.0  # away from the apple
    assert np.allclose(first.goal, rise.start)
