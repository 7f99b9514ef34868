"""The planner: an intention and the world state → a checked, timed :class:`Plan`.

Per object: a joint move above it, open, a straight descent, close, a straight lift to transit
height (first a short retreat up and away from the neighbours when straight up would rub one
it touches), a joint move over the drop spot (a straight descent when the drop is lower), open,
and a joint move home. Every segment is collision-checked on a kinematic copy before the plan is
returned; a failure raises :class:`PlanningError` with its kind.

    with Planner() as planner:
        plan = planner.plan(intention, state)
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from sortbot.lifecycle import Lifecycle
from sortbot.planning.arm import ArmModel, xarm6
from sortbot.planning.collision import Carried, CollisionScene
from sortbot.planning.errors import PlanningError
from sortbot.planning.ik import solve
from sortbot.planning.kinematics import tcp_pose, top_down
from sortbot.planning.segment import GripperEvent, JointSegment, Plan, Step
from sortbot.planning.solution import (
    PickPlace,
    SolutionPoints,
    Xyz,
    check_destination,
    parse_solution,
    pick_place,
    placed,
)
from sortbot.planning.trajectory import cartesian_line, joint_move
from sortbot.planning.world_state import ObjectPose, WorldState
from sortbot.reasoning.intention import Intention

FloatArray = npt.NDArray[np.float64]

RETREAT = 0.015  # m up and as far sideways: a lift's first move away from touching neighbours
RETREAT_NEAR = 0.005  # m: neighbours this near the lifted object push it away
RETREAT_TURNS = (0.0, math.pi / 4, -math.pi / 4, math.pi / 2, -math.pi / 2)  # off the push


def _seeds(model: ArmModel, q: Sequence[float], x: float, y: float) -> list[FloatArray]:
    # The current pose and home, each turned to face the point first.
    facing = math.atan2(y, x)
    out = []
    for base in (np.asarray(q, dtype=np.float64), model.home):
        seed = base.copy()
        seed[0] = facing
        out.append(seed)
    out.append(np.asarray(q, dtype=np.float64))
    return out


class Planner(Lifecycle):
    """Plans intentions for one arm; holds the kinematic copy used for collision checks."""

    def __init__(self, model: ArmModel | None = None) -> None:
        self.model = model or xarm6()
        self._scene = CollisionScene(self.model)

    def setup(self) -> None:
        self._scene.setup()

    def shutdown(self) -> None:
        self._scene.shutdown()

    @property
    def home(self) -> tuple[float, ...]:
        return tuple(float(v) for v in self.model.home)

    def plan(self, intention: Intention, state: WorldState) -> Plan:
        """The whole intention, object after object, each against the state the last leaves."""
        started = time.perf_counter()
        self.setup()
        check_destination(intention, state)
        steps: list[Step] = []
        for i, run in enumerate(parse_solution(intention)):
            onto = intention.back_to[i] if intention.act == "return" else None
            run_steps, state = self._plan_run(run, intention.to, state, onto)
            steps += run_steps
        return Plan(intention, tuple(steps), time.perf_counter() - started)

    def plan_home(self, state: WorldState, *, ignore: frozenset[int] = frozenset()) -> Plan:
        """A joint move home from the state's joints (to recover after a failure)."""
        started = time.perf_counter()
        self.setup()
        self._scene.update(state)
        seg = joint_move(self.model, state.joints, self.model.home, "home")
        self._scene.check(seg, ignore=ignore)
        empty = Intention(act="sort", objects=(), to=0, solution=())
        return Plan(empty, (seg,), time.perf_counter() - started)

    def _plan_run(
        self, run: SolutionPoints, destination: int, state: WorldState, onto: Xyz | None = None
    ) -> tuple[list[Step], WorldState]:
        model, scene = self.model, self._scene
        scene.update(state)
        pp = pick_place(model, run, destination, state, scene, onto)
        oid = pp.object_id
        q = state.joints
        poses = {
            name: top_down(*xyz, pp.yaw)
            for name, xyz in (
                ("pregrasp", pp.pregrasp),
                ("grasp", pp.grasp),
                ("lift", pp.lift),
                ("above_release", pp.above_release),
                ("release", pp.release),
            )
        }
        what = f"object {oid}"
        pre = solve(
            model,
            poses["pregrasp"],
            _seeds(model, q, *pp.pregrasp[:2]),
            what=f"the approach to {what}",
            object_id=oid,
        )
        approach = joint_move(model, q, pre.q, f"approach {oid}", object_id=oid)
        scene.check(approach)
        descend = cartesian_line(
            model, pre.q, poses["pregrasp"], poses["grasp"], f"descend to {oid}", object_id=oid
        )
        opening = pp.opening
        scene.check(descend, ignore=frozenset({oid}), gripper_gap=opening)
        grasp_q = descend.goal
        target = state.get(oid)
        carried = _carried(model, grasp_q, target.xyz, target.quat, oid)
        lifts = self._lift(grasp_q, poses["grasp"], poses["lift"], carried, pp, target)
        lift = lifts[-1]
        over = solve(
            model,
            poses["above_release"],
            _seeds(model, lift.goal, *pp.above_release[:2]),
            what=f"the drop of {what} into {destination}",
            object_id=oid,
        )
        transfer = joint_move(
            model, lift.goal, over.q, f"carry {oid} to {destination}", object_id=oid
        )
        scene.check(transfer, ignore=frozenset({oid}), carried=carried, gripper_gap=pp.width)
        moves: list[JointSegment] = [transfer]
        if pp.release[2] < pp.above_release[2] - 0.005:
            lower = cartesian_line(
                model,
                over.q,
                poses["above_release"],
                poses["release"],
                f"lower {oid} into {destination}",
                object_id=oid,
            )
            scene.check(lower, ignore=frozenset({oid}), carried=carried, gripper_gap=pp.width)
            moves.append(lower)
        home = joint_move(model, moves[-1].goal, model.home, f"home after {oid}")
        scene.update(state)  # the carried body back; the released object is ignored below
        scene.check(home, ignore=frozenset({oid}), gripper_gap=opening)
        steps: list[Step] = [
            approach,
            GripperEvent("open", f"open above {oid}", oid, opening),
            descend,
            GripperEvent("close", f"grasp {oid}", oid, pp.width),
            *lifts,
            *moves,
            GripperEvent("open", f"release {oid} into {destination}", oid, opening),
            home,
        ]
        return steps, placed(state, pp, home.goal)

    def _lift(
        self,
        q: tuple[float, ...],
        grasp: FloatArray,
        lift: FloatArray,
        carried: Carried,
        pp: PickPlace,
        target: ObjectPose,
    ) -> list[JointSegment]:
        """Straight up to transit height; when that rubs a touching neighbour, first a short
        retreat up and away from the neighbours (their contact normals), then straight up."""
        model, scene, oid = self.model, self._scene, target.id

        def check(segment: JointSegment) -> JointSegment:
            scene.check(segment, ignore=frozenset({oid}), carried=carried, gripper_gap=pp.width)
            return segment

        try:
            return [check(cartesian_line(model, q, grasp, lift, f"lift {oid}", object_id=oid))]
        except PlanningError as err:
            if err.kind != "collision":
                raise
            refused = err
        away = scene.away_from_neighbours(oid, target.xyz, target.quat, RETREAT_NEAR)
        if away is None:
            raise refused
        for turn in RETREAT_TURNS:
            c, s = math.cos(turn), math.sin(turn)
            dx, dy = (c * away[0] - s * away[1]) * RETREAT, (s * away[0] + c * away[1]) * RETREAT
            out, up = grasp.copy(), lift.copy()
            out[:3, 3] += (dx, dy, RETREAT)
            up[:3, 3] += (dx, dy, 0.0)
            try:
                label = f"lift {oid} away from its neighbours"
                back = check(cartesian_line(model, q, grasp, out, label, object_id=oid))
                rise = cartesian_line(model, back.goal, out, up, f"lift {oid}", object_id=oid)
                return [back, check(rise)]
            except PlanningError as err:
                if err.kind not in ("collision", "no_ik"):
                    raise
        raise refused


def _carried(
    model: ArmModel,
    q: tuple[float, ...],
    xyz: tuple[float, float, float],
    quat: tuple[float, float, float, float],
    oid: int,
) -> Carried:
    tool = tcp_pose(model, q)
    obj = np.eye(4)
    x, y, z, w = quat
    obj[:3, :3] = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]
    obj[:3, 3] = xyz
    rel = np.linalg.inv(tool) @ obj
    return Carried(oid, tuple(tuple(float(v) for v in row) for row in rel))


def plan(intention: Intention, state: WorldState, planner: Planner | None = None) -> Plan:
    """Plan ``intention`` against ``state`` (a throw-away planner when none is given)."""
    if planner is not None:
        return planner.plan(intention, state)
    with Planner() as own:
        return own.plan(intention, state)
