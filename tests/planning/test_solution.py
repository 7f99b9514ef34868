"""Solution parsing: the paper's action list → grasp and place waypoints."""

from __future__ import annotations

import math

import pytest

from sortbot.planning.arm import ArmModel
from sortbot.planning.errors import PlanningError
from sortbot.planning.solution import (
    CLEARANCE,
    choose_grasp_yaw,
    drop_spot,
    parse_solution,
    pick_place,
)
from sortbot.planning.world_state import ObjectPose, WorldState
from sortbot.reasoning.intention import Action, Intention
from sortbot.scene import SceneObject, SemanticMap

from .conftest import sort_intention


def _scene(*objects: tuple[int, str, float, float, float, float]) -> SemanticMap:
    return SemanticMap(
        objects=tuple(
            SceneObject(i, n, "red" if n == "apple" else "brown", "x", x, y, z, size)
            for i, n, x, y, z, size in objects
        )
    )


BASKET = (9, "basket", 0.42, -0.38, 0.675, 0.30)


def test_parse_solution_finds_the_paper_points() -> None:
    scene = _scene(
        (1, "apple", 0.35, 0.10, 0.67, 0.09), (2, "apple", 0.5, 0.0, 0.66, 0.065), BASKET
    )
    runs = parse_solution(sort_intention(scene, (1, 2), 9))
    assert [r.object_id for r in runs] == [1, 2]
    assert runs[0].at == (0.35, 0.10, 0.67)
    assert runs[0].above == (0.35, 0.10, pytest.approx(0.77))
    assert runs[1].destination == (0.42, -0.38, pytest.approx(0.775))


@pytest.mark.parametrize(
    "solution",
    [
        (Action("close", (0, 0, 0)),),
        (Action("move", (0, 0, 0)), Action("close", (0, 0, 0))),
        (Action("move", (0, 0, 0)),),
    ],
)
def test_malformed_solutions_are_invalid(solution: tuple[Action, ...]) -> None:
    with pytest.raises(PlanningError) as err:
        parse_solution(Intention("sort", (1,), 9, solution))
    assert err.value.kind == "invalid"


def test_grasp_closes_away_from_a_touching_neighbour(model: ArmModel) -> None:
    target = ObjectPose(1, "apple", 0.09, (0.4, 0.0, 0.67))
    # A neighbour touching on +x: the fingers must close along y, not x.
    neighbour = ObjectPose(2, "apple", 0.09, (0.4 + 0.091, 0.0, 0.67))
    yaw, width = choose_grasp_yaw(model, target, (neighbour,), target.xyz)
    assert abs(math.sin(yaw)) > 0.95
    assert width == pytest.approx(0.09, abs=0.002)


def test_banana_is_taken_across(model: ArmModel) -> None:
    yaw_obj = 0.4
    quat = (0.0, 0.0, math.sin(yaw_obj / 2), math.cos(yaw_obj / 2))
    banana = ObjectPose(1, "banana", 0.19, (0.4, 0.0, 0.64), quat)
    yaw, width = choose_grasp_yaw(model, banana, (), banana.xyz)
    assert width < 0.07
    assert abs(math.cos(yaw - yaw_obj)) < 0.3  # across the long axis


def test_heights_clear_the_neighbours_and_the_rim(model: ArmModel) -> None:
    scene = _scene(
        (1, "apple", 0.40, 0.0, 0.67, 0.09),
        (2, "can", 0.40, 0.12, 0.6875, 0.125),  # a tall can nearby
        BASKET,
    )
    state = WorldState.from_map(scene, tuple(model.home))
    run = parse_solution(sort_intention(scene, (1,), 9))[0]
    pp = pick_place(model, run, 9, state)
    can_top = 0.6875 + 0.0625
    assert pp.pregrasp[2] >= can_top + model.tip_below_tcp
    assert pp.lift[2] - pp.hang >= can_top + CLEARANCE - 1e-9
    rim = state.get(9).top
    assert pp.release[2] - pp.hang >= rim
    assert pp.grasp[2] - model.tip_below_tcp > 0.625  # fingertips above the table


def test_drop_spot_avoids_what_the_basket_holds(model: ArmModel) -> None:
    scene = _scene(
        (1, "apple", 0.40, 0.0, 0.67, 0.09), (2, "apple", 0.42, -0.38, 0.67, 0.09), BASKET
    )
    state = WorldState.from_map(scene, tuple(model.home))
    spot = drop_spot(state.get(9), state.get(1), state, (0.42, -0.38, 0.775))
    assert math.dist(spot[:2], (0.42, -0.38)) > 0.06


def test_destination_must_be_a_container(planner: object, model: ArmModel) -> None:
    from sortbot.planning.planner import Planner

    assert isinstance(planner, Planner)
    scene = _scene((1, "apple", 0.40, 0.0, 0.67, 0.09), (2, "apple", 0.5, 0.1, 0.67, 0.09))
    with pytest.raises(PlanningError) as err:
        planner.plan(sort_intention(scene, (1,), 2), WorldState.from_map(scene, planner.home))
    assert err.value.kind == "invalid"


def test_a_curved_banana_is_held_on_its_body(model: ArmModel) -> None:
    # The banana's bounding-box centre is off the fruit: the grasp closes on the part of its
    # body between the pads, centred on it and sized to it, not on the box.
    from sortbot.planning.grasp import between_pads, choose_grasp, outline

    banana = ObjectPose(1, "banana", 0.18, (0.4, 0.0, 0.64))
    grasp = choose_grasp(model, banana, (), banana.xyz)
    points = outline(banana)
    c, s = math.cos(grasp.yaw), math.sin(grasp.yaw)
    along = -grasp.offset[0] * s + grasp.offset[1] * c
    part = between_pads(points, grasp.yaw, along, model.finger_width / 2)
    assert part is not None
    mid, width = part
    across = grasp.offset[0] * c + grasp.offset[1] * s
    assert abs(across - mid) < 1e-9 and grasp.width == pytest.approx(width)
    assert grasp.width < banana.geometry.extents[1] - 0.005  # narrower than its box


def test_a_probed_grasp_keeps_off_a_neighbour_the_discs_miss(planner: object) -> None:
    # A grasp is taken only when the exact gripper, swept down, clears the neighbours.
    from sortbot.planning.planner import Planner

    assert isinstance(planner, Planner)
    scene = _scene(
        (1, "apple", 0.45, 0.0, 0.67, 0.09), (2, "apple", 0.45, 0.08, 0.657, 0.065), BASKET
    )
    state = WorldState.from_map(scene, planner.home)
    planner._scene.update(state)
    pp = pick_place(
        planner.model, parse_solution(sort_intention(scene, (1,), 9))[0], 9, state, planner._scene
    )
    tip = pp.grasp[2] - planner.model.tip_below_tcp
    clear = planner._scene.gripper_clearance(
        pp.grasp[:2],
        pp.yaw,
        tip,
        pp.pregrasp[2] - pp.grasp[2],
        (pp.opening, pp.width),
        frozenset({1, 0}),
    )
    assert clear >= 0.004
    # Straight across towards the neighbour, the fingers would touch it.
    blocked = planner._scene.gripper_clearance(
        pp.grasp[:2], math.pi / 2, tip, 0.1, (pp.opening,), frozenset({1, 0})
    )
    assert blocked < 0.003


def test_without_a_clear_grasp_the_clearest_probed_one_is_taken(model: ArmModel) -> None:
    from sortbot.planning.grasp import choose_grasp

    apple = ObjectPose(1, "apple", 0.08, (0.4, 0.0, 0.665))
    probed: list[float] = []

    def verify(grasp: object) -> float:  # nothing fits; the closer to yaw 0.5 the clearer
        from sortbot.planning.grasp import Grasp

        assert isinstance(grasp, Grasp)
        probed.append(grasp.yaw)
        return -0.01 - abs(grasp.yaw - 0.5)

    grasp = choose_grasp(model, apple, (), apple.xyz, verify, margin=0.004)
    assert len(probed) > 12  # every candidate, then the raised ones
    assert abs(grasp.yaw - 0.5) == pytest.approx(min(abs(y - 0.5) for y in probed))


def test_a_grasp_among_lower_neighbours_holds_the_body_higher(planner: object) -> None:
    # A big apple with small ones touching it all round: at the usual height the fingers
    # would pass beside the small apples' widest parts; raised, they pass above them, and the
    # pads still hold the big apple close to its widest part.
    from sortbot.planning.grasp import MAX_CONTACT_ANGLE
    from sortbot.planning.planner import Planner

    assert isinstance(planner, Planner)
    big = (1, "apple", 0.45, 0.0, 0.625 + 0.045, 0.09)
    small = []
    for k in range(5):
        a = 0.3 + k * 2 * math.pi / 5
        d = 0.045 + 0.031 + 0.001
        small.append((k + 2, "apple", 0.45 + d * math.cos(a), d * math.sin(a), 0.656, 0.062))
    scene = _scene(big, *small, BASKET)
    state = WorldState.from_map(scene, planner.home)
    planner._scene.update(state)
    run = parse_solution(sort_intention(scene, (1,), 9))[0]
    pp = pick_place(planner.model, run, 9, state, planner._scene)
    tip = pp.grasp[2] - planner.model.tip_below_tcp
    assert tip > 0.670  # above the big apple's equator (0.670) ...
    assert math.asin((tip - 0.670) / 0.045) <= MAX_CONTACT_ANGLE + 0.01  # ... within the grip
    assert pp.width < 0.09  # the chord the pads hold up there
    plan = planner.plan(sort_intention(scene, (1,), 9), state)
    assert plan.steps


def test_the_approach_clears_a_container_wall_next_to_the_object(model: ArmModel) -> None:
    # The box's centre is far, but its wall is 3 cm from the apple: the gripper comes down
    # to the apple from above the rim, not beside it.
    box = (9, "box", 0.42, 0.40, 0.685, 0.30)  # wall at y = 0.25, rim at ~0.745
    scene = _scene((1, "apple", 0.40, 0.19, 0.659, 0.068), box)
    state = WorldState.from_map(scene, (0.0,) * 6)
    pp = pick_place(model, parse_solution(sort_intention(scene, (1,), 9))[0], 9, state)
    rim = state.get(9).top
    assert pp.pregrasp[2] - model.tip_below_tcp >= rim + CLEARANCE - 1e-9


def test_fingertips_keep_off_the_table_under_a_tilted_object(model: ArmModel) -> None:
    # Tilted, a banana's box reaches below the table while its body rests on it: the
    # fingertips keep their height above the table, not above the box's corner.
    from sortbot.planning.grasp import outline
    from sortbot.planning.solution import TIP_ABOVE_SUPPORT
    from sortbot.workcell import TABLE

    TABLE_TOP = TABLE.top

    tilt = 0.2
    quat = (math.sin(tilt / 2), 0.0, 0.0, math.cos(tilt / 2))
    banana = ObjectPose(1, "banana", 0.199, (0.40, 0.05, 0.0), quat)
    resting = ObjectPose(
        1, "banana", 0.199, (0.40, 0.05, TABLE_TOP - outline(banana)[:, 2].min()), quat
    )
    assert resting.xyz[2] - resting.half_height < TABLE_TOP - 0.002  # the box is below the table
    basket = ObjectPose(9, "basket", 0.30, (0.42, -0.38, 0.675))
    state = WorldState((resting, basket), (0.0,) * 6)
    scene = _scene((1, "banana", *resting.xyz, 0.199), BASKET)
    pp = pick_place(model, parse_solution(sort_intention(scene, (1,), 9))[0], 9, state)
    assert pp.grasp[2] - model.tip_below_tcp >= TABLE_TOP + TIP_ABOVE_SUPPORT - 1e-9
