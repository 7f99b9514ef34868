"""Grasp selection: where the fingers close on an object, how far they open, at what height.

A top-down grasp closes the two pads across the object: candidates turn the closing axis in
12 directions over half a turn, open with the usual finger room or tighter ones, sit centred
or moved along the pads (a little, or along an elongated object's length), and close on the
object's part between the pads (its surface points in the strip the pads cover), so a curved
object is held where its body is. Candidates are ranked by a fast model of the neighbours
(discs of their largest extent, containers as boxes) and the exact gripper (a probe against
the world) takes the first ranked that fits.

When nothing fits at the usual height, the pads may hold the body higher up: just above a
neighbour they would otherwise pass beside (so they pass over it), or as high as a rounded
body still gives the pads a grip (the contact no more than :data:`MAX_CONTACT_ANGLE` up its
side, inside the friction cone). Pure geometry; the probe is passed in.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel
from sortbot.planning.errors import PlanningError
from sortbot.planning.world_state import ObjectPose

Xyz = tuple[float, float, float]
FloatArray = npt.NDArray[np.float64]

FINGER_ROOM = 0.010  # m between each open finger and the object it closes on
ROOMS = (FINGER_ROOM, 0.005)  # the usual room, then a tight one where it is crowded
PAD_SHIFT = 0.008  # m the tool may sit off the object's centre along the pads
SLICE_EXTRA = 0.004  # m beyond the pads' edges whose surface points count as between the pads
CLEAR_ENOUGH = 0.03  # m of finger clearance beyond which directions are equally good
YAW_CANDIDATES = 12  # closing directions tried over half a turn
#: How far up a rounded side the pads' lower edges may hold it: the contact normal tilts by
#: this angle, within the friction cone of fruit on rubber pads (tan 20° = 0.36).
MAX_CONTACT_ANGLE = math.radians(20.0)
PAD_OVERLAP = 0.015  # m of the object's height the pads cover at the least
OVER_NEIGHBOUR = 0.006  # m the fingertips keep above a neighbour they pass over
HEIGHT_STEP = 0.005  # m between the heights searched for the highest grip
PROBES_PER_HEIGHT = 16  # exact checks per raised height (the best ranked ones)


@dataclass(frozen=True)
class Grasp:
    """A top-down grasp: the fingers' closing direction, the object's width across it (where
    the pads hold it), how far the fingers open, the tool's offset from the object's centre
    (across and along the pads: on the body, not on the bounding box's centre, for a curved
    object) and the tool's height ``z`` (m, robot frame)."""

    yaw: float
    width: float
    opening: float
    offset: tuple[float, float]
    z: float


#: The exact gripper against the world: how far (m) it stays from the neighbours.
GraspCheck = Callable[[Grasp], float]


def outline(obj: ObjectPose) -> FloatArray:
    """Points (k, 3) of the object's surface as it lies, relative to its centre: the mesh's
    vertices, or a grid on each face of its boxes."""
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
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
    out: FloatArray = local @ rot.T
    return out


def between_pads(
    points: FloatArray, yaw: float, shift: float, half_pad: float, above: float = -math.inf
) -> tuple[float, float] | None:
    """Where the object's part between the pads (a strip ``shift`` along them, at or above
    the height ``above`` relative to its centre) is centred across them and how wide it is,
    or None when too little of the object lies there."""
    c, s = math.cos(yaw), math.sin(yaw)
    across = points[:, :2] @ np.array([c, s])
    along = points[:, :2] @ np.array([-s, c])
    inside = (np.abs(along - shift) <= half_pad + SLICE_EXTRA) & (points[:, 2] >= above)
    if np.count_nonzero(inside) < 3:
        return None
    lo, hi = float(across[inside].min()), float(across[inside].max())
    return (lo + hi) / 2.0, hi - lo


@dataclass(frozen=True, eq=False)
class _Obstacle:
    x: float
    y: float
    radius: float  # a disc; for a container, 0 and the box below
    top: float
    box: tuple[float, float, float, float] | None = None  # half x, half y, cos, sin of its yaw
    pose: ObjectPose | None = None  # a loose object's pose (its shape, for :meth:`above`)

    def above(self, height: float) -> _Obstacle | None:
        """The obstacle as far as it reaches above ``height`` (m): a container as it is, a
        loose object as the disc of its part above (a rounded one is narrower up there), or
        None when nothing of it is that high."""
        if self.box is not None or self.pose is None:
            return self
        surface = outline(self.pose)
        part = surface[surface[:, 2] >= height - self.pose.xyz[2]]
        if len(part) == 0:
            return None
        radius = float(np.sqrt(np.max(np.sum(part[:, :2] ** 2, axis=1))))
        return _Obstacle(self.x, self.y, radius, self.top)


def obstacles_near(others: tuple[ObjectPose, ...], at: Xyz, within: float) -> list[_Obstacle]:
    """The neighbours and containers within ``within`` m of ``at`` (as discs and boxes)."""
    out = []
    for o in others:
        if math.hypot(o.xyz[0] - at[0], o.xyz[1] - at[1]) > within + o.geometry.extents[0]:
            continue
        if o.is_container:
            sx, sy, _ = o.geometry.extents
            box = (sx / 2, sy / 2, math.cos(o.yaw), math.sin(o.yaw))
            out.append(_Obstacle(o.xyz[0], o.xyz[1], 0.0, o.top, box))
        else:
            ex, ey, _ = o.geometry.extents
            out.append(_Obstacle(o.xyz[0], o.xyz[1], max(ex, ey) / 2.0, o.top, None, o))
    return out


def clearance(points: FloatArray, near: list[_Obstacle]) -> FloatArray:
    """Distance (m) from each point (k, 2) to the nearest disc or box of ``near``."""
    out = np.full(len(points), math.inf)
    for o in near:
        dx, dy = points[:, 0] - o.x, points[:, 1] - o.y
        if o.box is not None:
            hx, hy, c, s = o.box
            d = np.maximum(np.abs(c * dx + s * dy) - hx, np.abs(-s * dx + c * dy) - hy)
        else:
            d = np.hypot(dx, dy) - o.radius
        out = np.minimum(out, d)
    return out


def choose_grasp(
    model: ArmModel,
    target: ObjectPose,
    others: tuple[ObjectPose, ...],
    at: Xyz,
    verify: GraspCheck | None = None,
    *,
    z: float | None = None,
    margin: float = 0.0,
) -> Grasp:
    """The grasp at tool height ``z`` (default: ``at``'s) whose fingers stay farthest from the
    neighbours; among those clear enough, the one with the usual room, centred, across the
    narrowest side. With ``verify``, the first ranked whose exact clearance is ``margin`` or
    more is taken, at the usual height or else at a raised one (see the module docstring);
    when none is, the one ``verify`` found clearest (the planner's own check tells why).
    """
    z0 = at[2] if z is None else z
    near = obstacles_near(others, at, 0.3)
    points = outline(target)
    ranked = _ranked(model, target, points, near, at, z0, raised=False)
    if not ranked:
        ex, ey, _ = target.geometry.extents
        raise PlanningError(
            "invalid",
            f"object {target.id} ({target.name}, {ex * 100:.0f} x {ey * 100:.0f} cm) does not fit "
            f"between the open fingers ({model.gap_open * 100:.0f} cm) in any direction",
            target.id,
        )
    if verify is None:
        return ranked[0]
    best, best_clear = ranked[0], -math.inf
    for grasp in ranked:
        clear = verify(grasp)
        if clear >= margin:
            return grasp
        if clear > best_clear:
            best, best_clear = grasp, clear
    for zr in raised_heights(model, target, points, near, z0):
        for grasp in _ranked(model, target, points, near, at, zr, raised=True)[:PROBES_PER_HEIGHT]:
            clear = verify(grasp)
            if clear >= margin:
                return grasp
            if clear > best_clear:
                best, best_clear = grasp, clear
    return best


def raised_heights(
    model: ArmModel,
    target: ObjectPose,
    points: FloatArray,
    near: list[_Obstacle],
    z0: float,
) -> list[float]:
    """Tool heights above ``z0`` worth trying, lowest first: the fingertips just over each
    neighbour they would pass beside, and the highest grip the body gives."""
    tip_below = model.tip_below_tcp
    top = float(points[:, 2].max())
    highest = _highest_grip(model, target, points, z0 - tip_below - target.xyz[2], top)
    if highest is None:
        return []
    z_max = target.xyz[2] + highest + tip_below
    over = sorted(
        o.top + OVER_NEIGHBOUR + tip_below
        for o in near
        if o.box is None and z0 < o.top + OVER_NEIGHBOUR + tip_below < z_max
    )
    return [*over, z_max] if z_max > z0 + 0.002 else over


def _highest_grip(
    model: ArmModel, target: ObjectPose, points: FloatArray, low: float, top: float
) -> float | None:
    """The highest fingertip height (relative to the object's centre) above ``low`` at which
    the pads still hold the body in some direction: at least :data:`PAD_OVERLAP` of it
    between them, and their lower edges within the contact angle of its widest part."""
    half_pad = model.finger_width / 2.0
    keep = math.cos(MAX_CONTACT_ANGLE)
    best = None
    for k in range(YAW_CANDIDATES):
        yaw = target.yaw + k * math.pi / YAW_CANDIDATES
        full = between_pads(points, yaw, 0.0, half_pad)
        if full is None:
            continue
        h = top - PAD_OVERLAP
        while h > low + 1e-6 and (best is None or h > best):
            part = between_pads(points, yaw, 0.0, half_pad, above=h)
            if part is not None and part[1] >= keep * full[1]:
                best = h
                break
            h -= HEIGHT_STEP
    return best


def _ranked(
    model: ArmModel,
    target: ObjectPose,
    points: FloatArray,
    near: list[_Obstacle],
    at: Xyz,
    z: float,
    *,
    raised: bool,
) -> list[Grasp]:
    """Every candidate at tool height ``z``, best first (see :func:`choose_grasp`); a
    ``raised`` grasp holds only the part of the body above its fingertips."""
    tip = z - model.tip_below_tcp
    above = tip - target.xyz[2] if raised else -math.inf
    if raised:  # only what reaches up to the fingertips, as wide as it is up there
        blocking = [b for o in near if (b := o.above(tip - OVER_NEIGHBOUR)) is not None]
    else:
        blocking = near
    pad = model.finger_width / 2.0
    thick = model.finger_thickness
    keep = math.cos(MAX_CONTACT_ANGLE)
    shifts = [0.0, PAD_SHIFT, -PAD_SHIFT]
    if target.cls.elongated:
        length = max(target.geometry.extents[:2])
        shifts += [f * length for f in (0.15, -0.15, 0.3, -0.3)]
    keys: list[tuple[float, ...]] = []
    grasps: list[Grasp] = []
    fingers: list[FloatArray] = []
    for k in range(YAW_CANDIDATES):
        yaw = target.yaw + k * math.pi / YAW_CANDIDATES
        c, s = math.cos(yaw), math.sin(yaw)
        for shift in shifts:
            part = between_pads(points, yaw, shift, pad, above)
            if part is None:
                continue
            if raised:
                full = between_pads(points, yaw, shift, pad)
                if full is None or part[1] < keep * full[1]:
                    continue  # too high up a rounded side to hold
            mid, width = part
            for r_rank, room in enumerate(ROOMS):
                opening = width + 2 * room
                if opening > model.gap_open + 1e-9:
                    continue
                ox, oy = mid * c - shift * s, mid * s + shift * c
                pts = []
                for side in (-1.0, 1.0):
                    for depth in (0.0, thick):
                        reach = side * (opening / 2 + depth)
                        fx, fy = at[0] + ox + reach * c, at[1] + oy + reach * s
                        for across in (-pad, 0.0, pad):
                            pts.append((fx - across * s, fy + across * c))
                fingers.append(np.asarray(pts))
                keys.append((float(r_rank), abs(shift), round(width, 3)))
                grasps.append(Grasp(math.remainder(yaw, math.pi), width, opening, (ox, oy), z))
    if not grasps:
        return []
    per_finger = clearance(np.concatenate(fingers), blocking).reshape(len(grasps), -1)
    score = np.minimum(per_finger.min(axis=1), CLEAR_ENOUGH)
    # Clear enough is as good as clearer; then the usual room, centred, narrowest.
    order = sorted(range(len(grasps)), key=lambda i: (-math.floor(score[i] / 0.002), *keys[i]))
    return [grasps[i] for i in order]
