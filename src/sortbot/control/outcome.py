"""The whole of one intention in the simulator: plan each object, execute, check the world.

``execute_intention`` is what the loop (``sortbot run``) calls for a confirmed intention. Each
object is planned against the world as it is (so the second apple sees the first already in
the basket), executed, and checked: did it end in the container the user named, did anything
else move out of place? A failure stops the intention safely (gripper opened, arm home when a
path home exists) and is told in a sentence; it is never reported as a success.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal, Protocol, get_args

from sortbot.control.base import ExecutionResult, JointState, ManipulatorStatus, PlanResult
from sortbot.control.errors import CONTROL_FAILURE_KINDS, ControlError, ControlFailureKind
from sortbot.planning.arm import ArmModel
from sortbot.planning.errors import PLANNING_FAILURE_KINDS, PlanningError, PlanningFailureKind
from sortbot.planning.planner import Planner
from sortbot.planning.segment import GripperCommand, Plan
from sortbot.planning.world_state import state_of_world
from sortbot.reasoning.intention import Action, Intention, Xyz
from sortbot.sim.world import World

#: What the outcome itself finds, beyond planning's and control's failure kinds.
CheckKind = Literal[
    "misplaced",  # executed, but the object did not end in the container
    "not_attempted",  # an earlier object failed, so this one was left alone
]
MISPLACED: CheckKind = "misplaced"
NOT_ATTEMPTED: CheckKind = "not_attempted"
#: Why an object was not placed: a closed set, so that whoever words it (the robot's report)
#: is checked against the kinds that exist (a table keyed by a kind no one emits is a type error).
OutcomeKind = PlanningFailureKind | ControlFailureKind | CheckKind
OUTCOME_KINDS: tuple[OutcomeKind, ...] = tuple(
    dict.fromkeys((*PLANNING_FAILURE_KINDS, *CONTROL_FAILURE_KINDS, *get_args(CheckKind)))
)  # "collision" and "invalid" are kinds of both planning and control

DISTURB_TOLERANCE = 0.03  # m an object on the table may move before it counts as disturbed
RETURN_TOLERANCE = 0.05  # m from its old place a returned object may come to rest


class WorldArm(Protocol):
    """An arm acting in a simulated world: the simulator backend
    (:class:`~sortbot.control.sim.SimRobot`) or a twin following the CAN arm's encoders
    (:class:`~sortbot.control.twin.TwinRobot`)."""

    @property
    def world(self) -> World: ...

    @property
    def model(self) -> ArmModel: ...

    @property
    def holding(self) -> int | None: ...

    @property
    def status(self) -> ManipulatorStatus: ...

    def read_joints(self) -> JointState: ...

    def execute_plan(self, plan: Plan) -> PlanResult: ...

    def operate_gripper(
        self, command: GripperCommand, object_id: int | None, width: float | None, label: str
    ) -> ExecutionResult: ...

    def stop(self) -> None: ...


@dataclass(frozen=True)
class ObjectOutcome:
    """What happened to one object of the intention."""

    object_id: int
    placed: bool
    container: int | None  # where the world says it is now (None: not in a container)
    kind: OutcomeKind | None  # None when placed
    message: str  # a sentence saying what happened
    planning_s: float = 0.0
    execution_s: float = 0.0  # simulated seconds of motion
    wall_s: float = 0.0  # wall-clock seconds of the execution


@dataclass(frozen=True)
class Outcome:
    """The result of an intention: per object, and what else moved out of place."""

    intention: Intention
    objects: tuple[ObjectOutcome, ...]
    disturbed: tuple[int, ...]  # objects not being sorted that moved or changed container

    @property
    def ok(self) -> bool:
        return all(o.placed for o in self.objects) and not self.disturbed

    @property
    def placed(self) -> tuple[int, ...]:
        return tuple(o.object_id for o in self.objects if o.placed)

    @property
    def sentence(self) -> str:
        """One line for the user, e.g. "done: 4, 5 are in 7" or what went wrong."""
        parts = []
        if self.placed:
            ids = ", ".join(str(i) for i in self.placed)
            parts.append(f"objects {ids} are in {self.intention.to}")
        parts += [o.message for o in self.objects if not o.placed and o.kind != NOT_ATTEMPTED]
        skipped = [o.object_id for o in self.objects if o.kind == NOT_ATTEMPTED]
        if skipped:
            parts.append("left alone: " + ", ".join(map(str, skipped)))
        if self.disturbed:
            parts.append("moved out of place: " + ", ".join(map(str, self.disturbed)))
        head = "done" if self.ok else "failed"
        return f"{head}: " + "; ".join(parts)


def split_intention(intention: Intention) -> tuple[Intention, ...]:
    """One intention per object: the solution cut after each object's "home" action."""
    chunks: list[tuple[Action, ...]] = []
    current: list[Action] = []
    for action in intention.solution:
        current.append(action)
        if action.op == "home":
            chunks.append(tuple(current))
            current = []
    if current:
        if chunks:
            chunks[-1] = chunks[-1] + tuple(current)
        else:
            chunks.append(tuple(current))
    if len(chunks) != len(intention.objects) or len(intention.back_to) not in (0, len(chunks)):
        return (intention,)
    backs: tuple[tuple[Xyz, ...], ...] = (
        tuple((b,) for b in intention.back_to) if intention.back_to else ((),) * len(chunks)
    )
    return tuple(
        replace(intention, objects=(obj,), solution=chunk, back_to=back)
        for obj, chunk, back in zip(intention.objects, chunks, backs, strict=True)
    )


def _describe(world_scene_name: str, obj_id: int) -> str:
    return f"object {obj_id} ({world_scene_name})"


def execute_intention(
    robot: WorldArm, intention: Intention, planner: Planner | None = None
) -> Outcome:
    """Plan and execute ``intention`` object by object in ``robot``'s world; check the result."""
    world = robot.world
    own = planner is None
    planner = planner or Planner(robot.model)
    planner.setup()
    sorting = set(intention.objects)
    start = {oid: world.pose(oid)[0] for oid in world.body_ids}
    start_in = {oid: world.container_of(oid) for oid in world.body_ids}
    results: list[ObjectOutcome] = []
    try:
        parts = split_intention(intention)
        for part in parts:
            if results and not results[-1].placed:
                results += [
                    ObjectOutcome(o, False, world.container_of(o), NOT_ATTEMPTED, "not attempted")
                    for o in part.objects
                ]
                continue
            results += _execute_part(robot, planner, part)
    finally:
        if own:
            planner.shutdown()
    disturbed = tuple(
        oid
        for oid in world.body_ids
        if oid not in sorting
        and oid != intention.to
        and out_of_place(start[oid], start_in[oid], world.pose(oid)[0], world.container_of(oid))
    )
    return Outcome(intention, tuple(results), disturbed)


def out_of_place(
    before: Sequence[float], was_in: int | None, after: Sequence[float], is_in: int | None
) -> bool:
    """Whether an object the robot was not sorting has been moved out of its place: into or out
    of a container, or, on the table, by more than ``DISTURB_TOLERANCE``. In a container its
    place is the container: nudged inside it, it is still there.

    >>> out_of_place((0.4, 0.1, 0.7), None, (0.45, 0.1, 0.7), None)
    True
    >>> out_of_place((0.4, 0.4, 0.7), 9, (0.44, 0.4, 0.7), 9)
    False
    >>> out_of_place((0.4, 0.4, 0.7), 9, (0.4, 0.2, 0.66), None)
    True
    """
    if is_in != was_in:
        return True
    return was_in is None and math.dist(before, after) > DISTURB_TOLERANCE


def _execute_part(robot: WorldArm, planner: Planner, part: Intention) -> list[ObjectOutcome]:
    world = robot.world
    name = {o.id: o.name for o in world.scene}
    state = state_of_world(world, robot.read_joints().positions)
    try:
        plan = planner.plan(part, state)
    except PlanningError as err:
        return [
            ObjectOutcome(o, False, world.container_of(o), err.kind, str(err)) for o in part.objects
        ]
    wall = time.perf_counter()
    try:
        result = robot.execute_plan(plan)
    except ControlError as err:
        result = None
        failure_kind: OutcomeKind = err.kind
        failure_text = str(err)
    wall = time.perf_counter() - wall
    per_object = plan.planning_time_s / max(1, len(part.objects))
    if result is None or not result.ok:
        if result is not None and result.failure is not None:
            failure_kind = result.failure.kind or "fault"
            failure_text = result.failure.message
        _recover(robot, planner)
        elapsed = result.elapsed_s if result is not None else 0.0
        return [
            ObjectOutcome(
                o,
                False,
                world.container_of(o),
                failure_kind,
                f"{_describe(name.get(o, '?'), o)}: {failure_text}",
                per_object,
                elapsed,
                wall,
            )
            for o in part.objects
        ]
    world.settle(1.0)
    out = []
    for o in part.objects:
        where = world.container_of(o)
        if part.act == "return":
            out.append(_returned(world, o, part, name.get(o, "?"), where))
            continue
        if where == part.to:
            out.append(
                ObjectOutcome(
                    o,
                    True,
                    where,
                    None,
                    f"{_describe(name.get(o, '?'), o)} is in {part.to}",
                    per_object,
                    result.elapsed_s,
                    wall,
                )
            )
        else:
            there = "on the table" if where is None else f"in {where}"
            out.append(
                ObjectOutcome(
                    o,
                    False,
                    where,
                    MISPLACED,
                    f"{_describe(name.get(o, '?'), o)} ended {there}, not in {part.to}",
                    per_object,
                    result.elapsed_s,
                    wall,
                )
            )
    return out


def _returned(world: World, o: int, part: Intention, name: str, where: int | None) -> ObjectOutcome:
    """A returned object is placed when it is out of the container and back at its place."""
    back = part.back_to[0]
    now = world.pose(o)[0]
    home = where != part.to and math.dist(now[:2], back[:2]) <= RETURN_TOLERANCE
    what = _describe(name, o)
    at = f"({back[0]:.2f}, {back[1]:.2f})"
    if home:
        return ObjectOutcome(o, True, where, None, f"{what} is back at {at}")
    there = "on the table" if where is None else f"in {where}"
    return ObjectOutcome(o, False, where, MISPLACED, f"{what} ended {there}, not back at {at}")


def _recover(robot: WorldArm, planner: Planner) -> None:
    # Stop safely: let go of anything held, then go home if a collision-free path exists.
    if robot.status.state != "enabled":
        return
    held = robot.holding
    robot.operate_gripper("open", None, None, "open after a failure")
    state = state_of_world(robot.world, robot.read_joints().positions)
    ignore = frozenset({held}) if held is not None else frozenset()
    try:
        home = planner.plan_home(state, ignore=ignore)
    except PlanningError:
        return  # no safe way home: stay where it is
    robot.execute_plan(home)
