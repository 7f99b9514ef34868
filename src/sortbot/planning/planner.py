"""The planner: an intention and the world state → a checked, timed :class:`Plan`.

Per object: a joint move above it, open, a straight descent, close, a straight lift to transit
height, a joint move over the drop spot (a straight descent when the drop is lower), open, and
a joint move home. Every segment is collision-checked on a kinematic copy before the plan is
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
from sortbot.planning.ik import solve
from sortbot.planning.kinematics import tcp_pose, top_down
from sortbot.planning.segment import GripperEvent, JointSegment, Plan, Step
from sortbot.planning.solution import (
    SolutionPoints,
    check_destination,
    parse_solution,
    pick_place,
    placed,
)
from sortbot.planning.trajectory import cartesian_line, joint_move
from sortbot.planning.world_state import WorldState
from sortbot.reasoning.intention import Intention

FloatArray = npt.NDArray[np.float64]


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
        for run in parse_solution(intention):
            run_steps, state = self._plan_run(run, intention.to, state)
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
        self, run: SolutionPoints, destination: int, state: WorldState
    ) -> tuple[list[Step], WorldState]:
        model, scene = self.model, self._scene
        scene.update(state)
        pp = pick_place(model, run, destination, state, scene)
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
        carried = _carried(model, grasp_q, state.get(oid).xyz, state.get(oid).quat, oid)
        lift = cartesian_line(
            model, grasp_q, poses["grasp"], poses["lift"], f"lift {oid}", object_id=oid
        )
        scene.check(lift, ignore=frozenset({oid}), carried=carried, gripper_gap=pp.width)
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
            lift,
            *moves,
            GripperEvent("open", f"release {oid} into {destination}", oid, opening),
            home,
        ]
        return steps, placed(state, pp, home.goal)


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
