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
    from sortbot.planning.solution import _between_pads, _outline, choose_grasp

    banana = ObjectPose(1, "banana", 0.18, (0.4, 0.0, 0.64))
    grasp = choose_grasp(model, banana, (), banana.xyz)
    outline = _outline(banana)
    c, s = math.cos(grasp.yaw), math.sin(grasp.yaw)
    along = -grasp.offset[0] * s + grasp.offset[1] * c
    part = _between_pads(outline, grasp.yaw, along, model.finger_width / 2)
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
