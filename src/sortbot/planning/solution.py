"""Solution parsing (Section II-B): the intention's actions → grasp and place waypoints.

The paper's sequence per object (Section IV-A-1, contracts §2) is: above the object by 100 mm,
open, down to the object, close, up, above the destination, open, home. Parsing keeps its
points and adds what a real arm needs: a top-down grasp whose fingers close across the
object's narrow side and away from its neighbours, a grasp height that keeps the fingertips
off the table, approach and transit heights that clear the other objects and the container
rims with the carried object hanging below the tool, and a free drop spot in the container.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel
from sortbot.planning.collision import TABLE_ID
from sortbot.planning.errors import PlanningError
from sortbot.planning.grasp import (
    Grasp,
    GraspCheck,
    choose_grasp,
    clearance,
    obstacles_near,
    outline,
)
from sortbot.planning.world_state import ObjectPose, WorldState
from sortbot.reasoning.intention import Action, Intention
from sortbot.workcell import TABLE

Xyz = tuple[float, float, float]
FloatArray = npt.NDArray[np.float64]

CLEARANCE = 0.03  # m kept above everything the gripper or the carried object passes over
GRIPPER_MARGIN = 0.004  # m a probed grasp keeps from the neighbours (the arm's 3 mm and 1 more)
TIP_ABOVE_SUPPORT = 0.008  # m of fingertip above the support (more than ARM_MARGIN)
SET_DOWN_GAP = 0.01  # m above its old support that a returned object is let go


@dataclass(frozen=True)
class PickPlace:
    """One object's pick-and-place, as the planner will execute it (robot frame, m, rad)."""

    object_id: int
    destination: int
    pregrasp: Xyz  # tool above the object
    grasp: Xyz  # tool between the fingers at the object
    lift: Xyz  # tool after the straight lift (at transit height)
    above_release: Xyz  # tool over the drop spot at transit height
    release: Xyz  # where the gripper opens
    yaw: float  # direction of the fingers' closing axis
    width: float  # the object's extent across the fingers
    opening: float  # how far the fingers open for it
    hang: float  # how far the carried object reaches below the tool
    onto: Xyz | None = None  # put back on its own place (a return) instead of into ``destination``


@dataclass(frozen=True)
class SolutionPoints:
    """The points one object's part of a solution names: above it, at it, over the target."""

    object_id: int
    above: Xyz
    at: Xyz
    destination: Xyz


def parse_solution(intention: Intention) -> tuple[SolutionPoints, ...]:
    """Split the solution into one run per object: the move before the close is the grasp, the
    move before that the approach, the open after the close the release point.

    >>> from sortbot.reasoning.intention import reuse_solution
    >>> from sortbot.reasoning.cases import PICK_AND_PLACE
    >>> steps = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
    >>> it = reuse_solution(steps, ((4, (0.35, 0.1, 0.66)),), (7, (0.4, -0.4, 0.68)), (0, 0, 0.789))
    >>> parse_solution(it)[0].at
    (0.35, 0.1, 0.66)
    """
    runs: list[SolutionPoints] = []
    moves: list[Action] = []
    grasp: tuple[Xyz, Xyz] | None = None
    for action in intention.solution:
        if action.op == "move":
            moves.append(action)
        elif action.op == "close":
            if not moves:
                raise PlanningError("invalid", "the solution closes the gripper before any move")
            at = moves[-1].xyz
            above = moves[-2].xyz if len(moves) >= 2 else (at[0], at[1], at[2] + 0.1)
            grasp = (above, at)
        elif action.op == "open" and grasp is not None:
            if len(runs) >= len(intention.objects):
                raise PlanningError("invalid", "the solution has more grasps than objects")
            obj_id = intention.objects[len(runs)]
            runs.append(SolutionPoints(obj_id, grasp[0], grasp[1], action.xyz))
            grasp, moves = None, []
    if grasp is not None:
        raise PlanningError("invalid", "the solution closes the gripper but never opens it")
    if len(runs) != len(intention.objects):
        raise PlanningError(
            "invalid",
            f"the solution has {len(runs)} pick-and-place runs for {len(intention.objects)} objects",
        )
    return tuple(runs)


def _radius(obj: ObjectPose) -> float:
    ex, ey, _ = obj.geometry.extents
    return max(ex, ey) / 2.0


def choose_grasp_yaw(
    model: ArmModel, target: ObjectPose, others: tuple[ObjectPose, ...], at: Xyz
) -> tuple[float, float]:
    """The fingers' closing direction (rad) and the object's width across it."""
    grasp = choose_grasp(model, target, others, at)
    return grasp.yaw, grasp.width


def _rim(obj: ObjectPose) -> float:
    return obj.top


def drop_spot(destination: ObjectPose, carried: ObjectPose, state: WorldState, nominal: Xyz) -> Xyz:
    """A spot inside the container away from what it already holds (the nominal centre first)."""
    geom = destination.geometry
    spec = destination.cls.container
    if spec is None:
        raise PlanningError(
            "invalid", f"object {destination.id} is not a container", destination.id
        )
    sx, sy, _ = geom.extents
    room_x = max(0.0, sx / 2 - spec.wall - _radius(carried) - 0.01)
    room_y = max(0.0, sy / 2 - spec.wall - _radius(carried) - 0.01)
    inside = []
    for o in state.objects:
        if o.id in (destination.id, carried.id) or o.is_container:
            continue
        local = _to_local(destination, o.xyz)
        if abs(local[0]) < sx / 2 and abs(local[1]) < sy / 2:
            inside.append((local, _radius(o)))
    best, best_gap = (0.0, 0.0), -math.inf
    for fx in (0.0, -0.5, 0.5, -1.0, 1.0):
        for fy in (0.0, -0.5, 0.5, -1.0, 1.0):
            cand = (fx * room_x, fy * room_y)
            gap = min(
                (math.hypot(cand[0] - l[0], cand[1] - l[1]) - r for l, r in inside),
                default=math.inf,
            )
            if gap > best_gap + 1e-6:
                best, best_gap = cand, gap
            if best_gap == math.inf:
                break
        if best_gap == math.inf:
            break
    x, y = _to_world(destination, best)
    if not inside:  # an empty container: the solution's own point, kept inside
        lx, ly, _ = _to_local(destination, nominal)
        lx, ly = float(np.clip(lx, -room_x, room_x)), float(np.clip(ly, -room_y, room_y))
        x, y = _to_world(destination, (lx, ly))
    return (x, y, nominal[2])


def _to_local(container: ObjectPose, xyz: Xyz) -> Xyz:
    c, s = math.cos(container.yaw), math.sin(container.yaw)
    dx, dy = xyz[0] - container.xyz[0], xyz[1] - container.xyz[1]
    return (c * dx + s * dy, -s * dx + c * dy, xyz[2] - container.xyz[2])


def _to_world(container: ObjectPose, local: tuple[float, float]) -> tuple[float, float]:
    c, s = math.cos(container.yaw), math.sin(container.yaw)
    return (
        container.xyz[0] + c * local[0] - s * local[1],
        container.xyz[1] + s * local[0] + c * local[1],
    )


def check_destination(intention: Intention, state: WorldState) -> ObjectPose:
    """The intention's container (where a sort puts the objects, where a return takes them
    from), which must be a container of the world state."""
    if intention.act not in ("sort", "return"):
        raise PlanningError("invalid", f"cannot plan an intention of act {intention.act!r}")
    if intention.act == "return" and len(intention.back_to) != len(intention.objects):
        raise PlanningError("invalid", "a return needs one place to go back to per object")
    destination = state.get(intention.to)
    if not destination.is_container:
        raise PlanningError(
            "invalid", f"the destination {destination.id} ({destination.name}) is not a container"
        )
    return destination


class GripperProbe(Protocol):
    """The exact gripper against the world (a :class:`~sortbot.planning.collision.CollisionScene`)."""

    def gripper_clearance(
        self,
        xy: tuple[float, float],
        yaw: float,
        tip_z: float,
        sweep: float,
        gaps: tuple[float, ...],
        ignore: frozenset[int],
    ) -> float: ...


def pick_place(
    model: ArmModel,
    run: SolutionPoints,
    destination_id: int,
    state: WorldState,
    probe: GripperProbe | None = None,
    onto: Xyz | None = None,
) -> PickPlace:
    """One object's waypoints, planned against ``state``; with a ``probe`` (set to ``state``),
    the grasp is the best ranked one whose gripper clears the neighbours on its way down.
    With ``onto`` (a return), the object is set down with its centre there instead of being
    dropped into the container."""
    destination = state.get(destination_id)
    target = state.get(run.object_id)
    if target.is_container:
        raise PlanningError(
            "invalid", f"object {target.id} is a {target.name}: containers are not picked up"
        )
    others = tuple(o for o in state.objects if o.id != target.id)
    # Its lowest and highest surface points as it lies (a tilted box's corners reach lower).
    heights = outline(target)[:, 2]
    bottom, top = target.xyz[2] + float(heights.min()), target.xyz[2] + float(heights.max())
    support = max(bottom, TABLE.top)  # what the fingertips come down towards
    # At the solution's point, but the fingertips off the support and the pads on the object.
    grasp_z = max(min(run.at[2], top - 0.005), support + model.tip_below_tcp + TIP_ABOVE_SUPPORT)
    # Above whatever comes near the gripper (a container's wall too, not only its centre).
    reach = model.gap_open / 2 + model.finger_width + 0.05
    near = obstacles_near(others, run.at, reach)
    xy = np.array([run.at[:2]])
    local_tops = [o.top for o in near if float(clearance(xy, [o])[0]) < reach]
    pre_z = max(run.above[2], max(local_tops, default=0.0) + model.tip_below_tcp + CLEARANCE)
    verify: GraspCheck | None = None
    if probe is not None:
        # The table is kept off by the grasp height; the probe looks for the neighbours.
        ignore = frozenset({target.id, TABLE_ID})

        def verify(g: Grasp) -> float:
            xy = (run.at[0] + g.offset[0], run.at[1] + g.offset[1])
            gaps = (g.opening, g.width)  # open on the way down, closed on the way up
            tip_z = g.z - model.tip_below_tcp
            return probe.gripper_clearance(xy, g.yaw, tip_z, pre_z - g.z, gaps, ignore)

    grasp = choose_grasp(model, target, others, run.at, verify, z=grasp_z, margin=GRIPPER_MARGIN)
    grasp_z = grasp.z
    hang = grasp_z - bottom
    gx, gy = run.at[0] + grasp.offset[0], run.at[1] + grasp.offset[1]
    highest = max((o.top for o in others), default=0.0)
    transit = max(pre_z, run.destination[2], highest + hang + CLEARANCE, top + CLEARANCE)
    transit = max(transit, bottom + hang + (top - bottom) + CLEARANCE)
    if onto is None:
        spot = drop_spot(destination, target, state, run.destination)
        release_z = min(max(spot[2], _rim(destination) + hang + CLEARANCE), transit)
    else:  # set down where it stood: its bottom just above where its bottom was
        spot = onto
        release_z = min(onto[2] - (top - bottom) / 2 + hang + SET_DOWN_GAP, transit)
    return PickPlace(
        object_id=target.id,
        destination=destination.id,
        pregrasp=(gx, gy, pre_z),
        grasp=(gx, gy, grasp_z),
        lift=(gx, gy, transit),
        above_release=(spot[0], spot[1], transit),
        release=(spot[0], spot[1], release_z),
        yaw=grasp.yaw,
        width=grasp.width,
        opening=grasp.opening,
        hang=hang,
        onto=onto,
    )


def placed(state: WorldState, pp: PickPlace, joints: tuple[float, ...]) -> WorldState:
    """The world state expected after ``pp``: the object resting on the container's floor."""
    target, destination = state.get(pp.object_id), state.get(pp.destination)
    ez = target.geometry.extents[2]
    floor = destination.xyz[2] - destination.geometry.extents[2] / 2
    landed = (pp.release[0], pp.release[1], floor + 0.01 + ez / 2)
    if pp.onto is not None:  # back on its own place
        landed = (pp.release[0], pp.release[1], pp.onto[2])
    moved = ObjectPose(target.id, target.name, target.size, landed, target.quat)
    return WorldState(tuple(moved if o.id == target.id else o for o in state.objects), joints)
