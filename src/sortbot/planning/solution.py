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
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel
from sortbot.planning.collision import TABLE_ID
from sortbot.planning.errors import PlanningError
from sortbot.planning.world_state import ObjectPose, WorldState
from sortbot.reasoning.intention import Action, Intention

Xyz = tuple[float, float, float]
FloatArray = npt.NDArray[np.float64]

CLEARANCE = 0.03  # m kept above everything the gripper or the carried object passes over
FINGER_ROOM = 0.010  # m between each open finger and the object it closes on
TIGHT_ROOM = 0.005  # m, the opening tried when the usual one touches a neighbour
PAD_SHIFT = 0.008  # m the tool may sit off the object's centre along the pads
GRIPPER_MARGIN = 0.004  # m a probed grasp keeps from the neighbours (the arm's 3 mm and 1 more)
SLICE_EXTRA = 0.004  # m beyond the pads' edges whose surface points count as between the pads
TIP_ABOVE_SUPPORT = 0.008  # m of fingertip above the support (more than ARM_MARGIN)
CLEAR_ENOUGH = 0.03  # m of finger clearance beyond which directions are equally good
_YAW_CANDIDATES = 12  # closing directions tried over half a turn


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


@dataclass(frozen=True)
class Grasp:
    """A top-down grasp: the fingers' closing direction, the object's width across it, how far
    the fingers open, and the tool's offset from the object's centre (across and along the
    pads: on the body, not on the bounding box's centre, for a curved object)."""

    yaw: float
    width: float
    opening: float
    offset: tuple[float, float]


#: A grasp checked against the world before it is taken: True when the gripper fits.
GraspCheck = Callable[[Grasp], bool]


def _outline(obj: ObjectPose) -> FloatArray:
    """Points (k, 2) of the object's surface as it lies, projected on the table, relative to
    its centre: the mesh's vertices, or a grid on each face of its boxes."""
    geom = obj.geometry
    if geom.mesh is not None:
        local = np.asarray(geom.mesh.vertices, dtype=np.float64)
    else:
        grid = np.linspace(-0.5, 0.5, 6)
        cube = np.array([(a, b, c) for a in grid for b in grid for c in grid])
        cube = cube[np.max(np.abs(cube), axis=1) > 0.499]  # the faces only
        local = np.concatenate(
            [np.asarray(b.centre) + cube * np.asarray(b.extents) for b in geom.boxes]
        )
    x, y, z, w = obj.quat
    rot = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        ]
    )
    out: FloatArray = local @ rot.T
    return out


def _between_pads(
    outline: FloatArray, yaw: float, shift: float, half_pad: float
) -> tuple[float, float] | None:
    """Where the object's part between the pads (a strip ``shift`` along them) is centred across
    them and how wide it is, or None when too little of the object lies in the strip."""
    c, s = math.cos(yaw), math.sin(yaw)
    across = outline @ np.array([c, s])
    along = outline @ np.array([-s, c])
    inside = np.abs(along - shift) <= half_pad + SLICE_EXTRA
    if np.count_nonzero(inside) < 3:
        return None
    lo, hi = float(across[inside].min()), float(across[inside].max())
    return (lo + hi) / 2.0, hi - lo


def choose_grasp(
    model: ArmModel,
    target: ObjectPose,
    others: tuple[ObjectPose, ...],
    at: Xyz,
    verify: GraspCheck | None = None,
) -> Grasp:
    """The grasp whose fingers stay farthest from the neighbours (discs of their largest
    extent) and containers; among those clear enough, the one across the narrowest side.

    Candidates close in 12 directions over half a turn, with the usual finger room or a tight
    one, centred or moved along the pads (a little, or along an elongated object's length).
    Each closes on the object's part between the pads (its surface points in the strip the
    pads cover), so a curved object is held where its body is. Candidates are ranked by the
    rule above and ``verify`` (the exact gripper against the world) takes the first that fits;
    when none does, the best ranked is returned and the planner's own check tells why.
    """
    near = _obstacles_near(others, at, 0.3)
    outline = _outline(target)
    pad = model.finger_width / 2.0
    thick = model.finger_thickness
    shifts = [0.0, PAD_SHIFT, -PAD_SHIFT]
    if target.cls.elongated:
        length = max(target.geometry.extents[:2])
        shifts += [f * length for f in (0.15, -0.15, 0.3, -0.3)]
    ranked: list[tuple[tuple[float, ...], Grasp]] = []
    for r_rank, room in enumerate((FINGER_ROOM, TIGHT_ROOM)):
        for k in range(_YAW_CANDIDATES):
            yaw = target.yaw + k * math.pi / _YAW_CANDIDATES
            c, s = math.cos(yaw), math.sin(yaw)
            for shift in shifts:
                part = _between_pads(outline, yaw, shift, pad)
                if part is None:
                    continue
                mid, width = part
                if width + 2 * room > model.gap_open + 1e-9:
                    continue
                opening = width + 2 * room
                ox, oy = mid * c - shift * s, mid * s + shift * c
                clearance = math.inf
                for side in (-1.0, 1.0):
                    for depth in (0.0, thick):
                        reach = side * (opening / 2 + depth)
                        fx, fy = at[0] + ox + reach * c, at[1] + oy + reach * s
                        for across in (-pad, 0.0, pad):
                            point = (fx - across * s, fy + across * c)
                            clearance = min(clearance, _clearance(point, near))
                # Clear enough is as good as clearer; then the usual room, centred, narrowest.
                score = min(clearance, CLEAR_ENOUGH)
                key = (-math.floor(score / 0.002), float(r_rank), abs(shift), round(width, 3))
                ranked.append((key, Grasp(math.remainder(yaw, math.pi), width, opening, (ox, oy))))
    if not ranked:
        ex, ey, _ = target.geometry.extents
        raise PlanningError(
            "invalid",
            f"object {target.id} ({target.name}, {ex * 100:.0f} x {ey * 100:.0f} cm) does not fit "
            f"between the open fingers ({model.gap_open * 100:.0f} cm) in any direction",
            target.id,
        )
    ranked.sort(key=lambda kg: kg[0])
    if verify is not None:
        for _, grasp in ranked:
            if verify(grasp):
                return grasp
    return ranked[0][1]


def choose_grasp_yaw(
    model: ArmModel, target: ObjectPose, others: tuple[ObjectPose, ...], at: Xyz
) -> tuple[float, float]:
    """The fingers' closing direction (rad) and the object's width across it."""
    grasp = choose_grasp(model, target, others, at)
    return grasp.yaw, grasp.width


@dataclass(frozen=True)
class _Obstacle:
    x: float
    y: float
    radius: float  # a disc; for a container, 0 and the box below
    box: tuple[float, float, float, float] | None = None  # half x, half y, cos, sin of its yaw


def _obstacles_near(others: tuple[ObjectPose, ...], at: Xyz, within: float) -> list[_Obstacle]:
    out = []
    for o in others:
        if math.hypot(o.xyz[0] - at[0], o.xyz[1] - at[1]) > within + o.geometry.extents[0]:
            continue
        if o.is_container:
            sx, sy, _ = o.geometry.extents
            box = (sx / 2, sy / 2, math.cos(o.yaw), math.sin(o.yaw))
            out.append(_Obstacle(o.xyz[0], o.xyz[1], 0.0, box))
        else:
            out.append(_Obstacle(o.xyz[0], o.xyz[1], _radius(o)))
    return out


def _clearance(point: tuple[float, float], near: list[_Obstacle]) -> float:
    # Distance from a finger point to the nearest neighbour (a disc) or container (a box).
    out = math.inf
    for o in near:
        dx, dy = point[0] - o.x, point[1] - o.y
        if o.box is not None:
            hx, hy, c, s = o.box
            out = min(out, max(abs(c * dx + s * dy) - hx, abs(-s * dx + c * dy) - hy))
        else:
            out = min(out, math.hypot(dx, dy) - o.radius)
    return out


def _rim(obj: ObjectPose) -> float:
    return obj.top


def drop_spot(destination: ObjectPose, carried: ObjectPose, state: WorldState, nominal: Xyz) -> Xyz:
    """A spot inside the container away from what it already holds (the nominal centre first)."""
    geom = destination.geometry
    spec = destination.cls.container
    assert spec is not None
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
    """The intention's destination, which must be a container of the world state."""
    if intention.act != "sort":
        raise PlanningError("invalid", f"cannot plan an intention of act {intention.act!r}")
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
) -> PickPlace:
    """One object's waypoints, planned against ``state``; with a ``probe`` (set to ``state``),
    the grasp is the best ranked one whose gripper clears the neighbours on its way down."""
    destination = state.get(destination_id)
    target = state.get(run.object_id)
    if target.is_container:
        raise PlanningError(
            "invalid", f"object {target.id} is a {target.name}: containers are not picked up"
        )
    others = tuple(o for o in state.objects if o.id != target.id)
    half_z = target.half_height
    bottom, top = target.xyz[2] - half_z, target.xyz[2] + half_z
    # At the solution's point, but the fingertips off the support and the pads on the object.
    grasp_z = max(min(run.at[2], top - 0.005), bottom + model.tip_below_tcp + TIP_ABOVE_SUPPORT)
    hang = grasp_z - bottom
    reach = model.gap_open / 2 + model.finger_width + 0.05
    local_tops = [
        o.top for o in others if math.hypot(o.xyz[0] - run.at[0], o.xyz[1] - run.at[1]) < reach
    ]
    pre_z = max(run.above[2], max(local_tops, default=0.0) + model.tip_below_tcp + CLEARANCE)
    verify: GraspCheck | None = None
    if probe is not None:
        # The table is kept off by the grasp height; the probe looks for the neighbours.
        tip_z, ignore = grasp_z - model.tip_below_tcp, frozenset({target.id, TABLE_ID})

        def verify(g: Grasp) -> bool:
            xy = (run.at[0] + g.offset[0], run.at[1] + g.offset[1])
            gaps = (g.opening, g.width)  # open on the way down, closed on the way up
            clear = probe.gripper_clearance(xy, g.yaw, tip_z, pre_z - grasp_z, gaps, ignore)
            return clear >= GRIPPER_MARGIN

    grasp = choose_grasp(model, target, others, run.at, verify)
    gx, gy = run.at[0] + grasp.offset[0], run.at[1] + grasp.offset[1]
    highest = max((o.top for o in others), default=0.0)
    transit = max(pre_z, run.destination[2], highest + hang + CLEARANCE, top + CLEARANCE)
    transit = max(transit, bottom + hang + (top - bottom) + CLEARANCE)
    spot = drop_spot(destination, target, state, run.destination)
    release_z = min(max(spot[2], _rim(destination) + hang + CLEARANCE), transit)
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
    )


def placed(state: WorldState, pp: PickPlace, joints: tuple[float, ...]) -> WorldState:
    """The world state expected after ``pp``: the object resting on the container's floor."""
    target, destination = state.get(pp.object_id), state.get(pp.destination)
    ez = target.geometry.extents[2]
    floor = destination.xyz[2] - destination.geometry.extents[2] / 2
    landed = (pp.release[0], pp.release[1], floor + 0.01 + ez / 2)
    moved = ObjectPose(target.id, target.name, target.size, landed, target.quat)
    return WorldState(tuple(moved if o.id == target.id else o for o in state.objects), joints)
