"""Collision checks of planned segments on a kinematic copy of the world (no physics stepped).

A :class:`CollisionScene` owns its own headless PyBullet client holding the arm, the table top,
the containers and the objects as static bodies. Each segment is checked along its samples,
with the carried object, if any, following the tool. Distances come from ``getClosestPoints``
with an explicit query distance (:data:`QUERY_DISTANCE`; Bullet's contact threshold is a
process-wide global, so it is left alone), for the link-obstacle pairs whose bounding boxes
come that close. A sample is skipped when the arm cannot have moved as far as the clearance
found at the last checked one (conservative advancement), so the check is dense near
obstacles and sparse in free space.
"""

from __future__ import annotations

import contextlib
import math
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from sortbot.lifecycle import Lifecycle
from sortbot.planning import gripper
from sortbot.planning.arm import GRIPPER_JOINTS, ArmModel, write_urdf
from sortbot.planning.errors import PlanningError
from sortbot.planning.kinematics import joint_frames_batch, tcp_pose
from sortbot.planning.segment import JointSegment
from sortbot.planning.world_state import ObjectPose, WorldState
from sortbot.workcell import TABLE

FloatArray = npt.NDArray[np.float64]

MIN_CHECK_STEP = 0.004  # m of motion between checks at the closest
QUERY_DISTANCE = 0.04  # m: distances up to this are reported by each closest-points query
ARM_MARGIN = 0.003  # m the arm keeps from everything it must not touch
CARRIED_MARGIN = -0.002  # m: the carried object may graze (it starts resting on the table)
MAX_CLEARANCE = 0.5  # m: a clearance bound is never taken larger than this
_PARKED = (0.0, 0.0, -10.0)  # where the gripper probes wait, far below everything
TABLE_ID = 0  # the table's id in collision reports (scene ids are positive)


@dataclass(frozen=True)
class Carried:
    """An object held by the gripper: its pose in the tool frame (4, 4 as nested tuples)."""

    object_id: int
    in_tool: tuple[tuple[float, ...], ...]


def _pybullet() -> Any:
    try:
        import pybullet
    except ImportError:
        raise PlanningError(
            "invalid", "collision checks need PyBullet: pip install 'sortbot[sim]'"
        ) from None
    return pybullet


class CollisionScene(Lifecycle):
    """A kinematic copy of the arm and the world for collision queries (setup/shutdown)."""

    def __init__(self, model: ArmModel) -> None:
        self.model = model
        self._p: Any = None
        self._cid = -1
        self._arm = -1
        self._table = -1
        self._bodies: dict[int, tuple[tuple[str, float], int]] = {}  # id -> (key, body)
        self._finger_index: list[int] = []
        self._shapes: dict[tuple[str, float], int] = {}
        self._body_to_id: dict[int, int] = {}
        self._obstacles: list[tuple[int, int]] = []  # (body, object id)
        self._aabb_lo: FloatArray = np.zeros((0, 3))
        self._aabb_hi: FloatArray = np.zeros((0, 3))
        self._links: list[int] = []
        self._names: dict[int, str] = {}
        self._part_frame: npt.NDArray[np.int_] = np.zeros(0, dtype=int)
        self._probes: dict[float, tuple[tuple[int, int], int]] = {}
        self._active_cache: dict[tuple[frozenset[int], int], npt.NDArray[np.bool_]] = {}

    def setup(self) -> None:
        if self._p is not None:
            return
        p = _pybullet()
        self._cid = p.connect(p.DIRECT)
        self._p = p
        with tempfile.TemporaryDirectory(prefix="sortbot-arm-") as tmp:
            urdf = write_urdf(self.model, Path(tmp))
            self._arm = p.loadURDF(
                str(urdf),
                (0.0, 0.0, self.model.mount),
                useFixedBase=True,
                globalScaling=self.model.scale,
                physicsClientId=self._cid,
            )
        half = [TABLE.depth / 2, TABLE.width / 2, TABLE.thickness / 2]
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self._cid)
        centre = (TABLE.centre[0], TABLE.centre[1], TABLE.top - TABLE.thickness / 2)
        self._table = p.createMultiBody(0, shape, -1, centre, physicsClientId=self._cid)
        # No setPhysicsEngineParameter(contactBreakingThreshold=...): Bullet keeps that threshold
        # in a process-wide global, so setting it here changes the contacts of every physics
        # client in the process (the simulated world never came to rest). getClosestPoints
        # takes its query distance as an argument instead.
        self._joint_index = self._joint_indices()

    def shutdown(self) -> None:
        if self._p is not None:
            with contextlib.suppress(Exception):
                self._p.disconnect(physicsClientId=self._cid)
        self._p, self._cid = None, -1
        self._bodies.clear()
        self._shapes.clear()
        self._probes.clear()

    def _joint_indices(self) -> list[int]:
        p, out = self._p, []
        names = {
            p.getJointInfo(self._arm, j, physicsClientId=self._cid)[1].decode(): j
            for j in range(p.getNumJoints(self._arm, physicsClientId=self._cid))
        }
        for name in self.model.joint_names:
            out.append(names[name])
        self._finger_index = [names[n] for n in GRIPPER_JOINTS if n in names]
        self._links = list(range(-1, p.getNumJoints(self._arm, physicsClientId=self._cid)))
        # Each part's frame: the moving link it is fixed to (the palm and the fingers, whose
        # opening is fixed during a segment, ride on link6), or -1 for the base and the housing
        # under joint 1, which never move. The carried object (the last part) rides on link6.
        parent = {
            j: p.getJointInfo(self._arm, j, physicsClientId=self._cid)[16] for j in self._links[1:]
        }
        frame_of = []
        for link in self._links:
            while link >= 0 and link not in out:
                link = parent[link]
            frame_of.append(out.index(link) if link >= 0 else -1)
        frame_of.append(self.model.dof - 1)
        self._part_frame = np.asarray(frame_of)
        return out

    # -- the world -------------------------------------------------------------------------
    def update(self, state: WorldState) -> None:
        """Make the copy's objects those of ``state`` (bodies are reused by class and size)."""
        p, cid = self._require(), self._cid
        wanted = {o.id: o for o in state.objects}
        for obj_id in list(self._bodies):
            key, body = self._bodies[obj_id]
            o = wanted.get(obj_id)
            if o is None or key != (o.name, o.size):
                p.removeBody(body, physicsClientId=cid)
                del self._bodies[obj_id]
        for o in state.objects:
            if o.id not in self._bodies:
                self._bodies[o.id] = ((o.name, o.size), self._build(o))
            self._names[o.id] = o.name
            p.resetBasePositionAndOrientation(
                self._bodies[o.id][1], o.xyz, o.quat, physicsClientId=cid
            )
        self._body_to_id = {body: obj_id for obj_id, (_, body) in self._bodies.items()}
        self._body_to_id[self._table] = TABLE_ID
        self._obstacles = list(self._body_to_id.items())
        boxes = np.array([p.getAABB(body, physicsClientId=cid) for body, _ in self._obstacles])
        self._aabb_lo, self._aabb_hi = boxes[:, 0], boxes[:, 1]
        self._active_cache.clear()

    def _build(self, o: ObjectPose) -> int:
        key = (o.name, o.size)
        shape = self._shapes.get(key)
        if shape is None:
            shape = self._shapes[key] = self._shape(o)
        return int(self._p.createMultiBody(0, shape, -1, o.xyz, o.quat, physicsClientId=self._cid))

    def _shape(self, o: ObjectPose) -> int:
        p, cid, geom = self._p, self._cid, o.geometry
        if geom.mesh is not None:
            verts = np.asarray(geom.mesh.vertices, dtype=np.float64).tolist()
            shape = p.createCollisionShape(p.GEOM_MESH, vertices=verts, physicsClientId=cid)
        else:
            n = len(geom.boxes)
            shape = p.createCollisionShapeArray(
                [p.GEOM_BOX] * n,
                halfExtents=[[e / 2 for e in b.extents] for b in geom.boxes],
                collisionFramePositions=[list(b.centre) for b in geom.boxes],
                physicsClientId=cid,
            )
        return int(shape)

    def _require(self) -> Any:
        if self._p is None:
            raise PlanningError("invalid", "the collision scene is not set up")
        return self._p

    # -- queries ---------------------------------------------------------------------------
    def set_joints(self, q: FloatArray | tuple[float, ...]) -> None:
        p = self._require()
        values = [[float(v)] for v in q]
        p.resetJointStatesMultiDof(self._arm, self._joint_index, values, physicsClientId=self._cid)

    def set_gripper(self, gap: float | None) -> None:
        """Fingers at the angle leaving ``gap`` m between the pads (None: fully open)."""
        p = self._require()
        position = self.model.finger_position(gap)
        for index in self._finger_index:
            p.resetJointState(self._arm, index, position, physicsClientId=self._cid)

    def contacts(
        self, q: FloatArray, ignore: frozenset[int], carried: Carried | None
    ) -> tuple[tuple[str, int, float] | None, float]:
        """The first forbidden contact at ``q`` as (what touched, object id, distance), or None,
        and the clearance: a lower bound (m) on how far every checked part is from touching."""
        hit, per_part = self.clearances(q, ignore, carried)
        return hit, float(per_part.min())

    def clearances(
        self, q: FloatArray, ignore: frozenset[int], carried: Carried | None
    ) -> tuple[tuple[str, int, float] | None, FloatArray]:
        """The first forbidden contact at ``q`` (or None) and, per moving part (each arm link,
        then the carried object), a lower bound (m) on its distance from touching.

        Only pairs whose bounding boxes come within :data:`QUERY_DISTANCE` are queried exactly;
        any other pair is at least as far apart as its boxes, which bounds the clearance in free
        space far beyond the query distance (so fewer samples need a check).
        """
        p, cid = self._require(), self._cid
        self.set_joints(q)
        n_links = len(self._links)
        out = np.full(n_links + 1, MAX_CLEARANCE)
        carried_body = -1
        if carried is not None:
            carried_body = self._bodies[carried.object_id][1]
            pose = tcp_pose(self.model, q) @ np.asarray(carried.in_tool)
            quat = _quaternion(pose[:3, :3])
            p.resetBasePositionAndOrientation(
                carried_body, pose[:3, 3].tolist(), quat, physicsClientId=cid
            )
        active = self._active(ignore, carried_body)
        if not active.any():
            return None, out
        lo, hi = self._aabb_lo[active], self._aabb_hi[active]  # (B, 3) each
        bodies = [self._obstacles[b] for b in np.flatnonzero(active).tolist()]
        links = np.array(
            [p.getAABB(self._arm, link, physicsClientId=cid) for link in self._links]
        )  # (L, 2, 3)
        gaps = _box_gaps(links[:, 0], links[:, 1], lo, hi)  # (L, B)
        # A queried pair without a point is farther apart than the query distance.
        near = gaps < QUERY_DISTANCE
        out[:n_links] = np.minimum(np.where(near, QUERY_DISTANCE, gaps).min(axis=1), MAX_CLEARANCE)
        out[:n_links] -= ARM_MARGIN
        for li, b in np.argwhere(near).tolist():
            body, obj = bodies[b]
            for point in p.getClosestPoints(
                self._arm, body, QUERY_DISTANCE, linkIndexA=self._links[li], physicsClientId=cid
            ):
                dist = point[8]
                if dist < ARM_MARGIN:
                    return (f"arm link {point[3]}", obj, dist), np.zeros(n_links + 1)
                out[li] = min(out[li], dist - ARM_MARGIN)
        if carried_body >= 0 and carried is not None:
            c_lo, c_hi = (np.asarray(v)[None] for v in p.getAABB(carried_body, physicsClientId=cid))
            c_gaps = _box_gaps(c_lo, c_hi, lo, hi)[0]  # (B,)
            c_near = c_gaps < QUERY_DISTANCE
            free = float(np.where(c_near, QUERY_DISTANCE, c_gaps).min())
            out[n_links] = min(free, MAX_CLEARANCE) - CARRIED_MARGIN
            for b in np.flatnonzero(c_near).tolist():
                body, obj = bodies[b]
                for point in p.getClosestPoints(
                    carried_body, body, QUERY_DISTANCE, physicsClientId=cid
                ):
                    dist = point[8]
                    if dist < CARRIED_MARGIN:
                        hit = (f"the carried object {carried.object_id}", obj, dist)
                        return hit, np.zeros(n_links + 1)
                    out[n_links] = min(out[n_links], dist - CARRIED_MARGIN)
        return None, np.maximum(out, 0.0)

    def _active(self, ignore: frozenset[int], carried_body: int) -> npt.NDArray[np.bool_]:
        key = (ignore, carried_body)
        mask = self._active_cache.get(key)
        if mask is None:
            mask = np.array(
                [obj not in ignore and body != carried_body for body, obj in self._obstacles],
                dtype=bool,
            )
            self._active_cache[key] = mask
        return mask

    def gripper_clearance(
        self,
        xy: tuple[float, float],
        yaw: float,
        tip_z: float,
        sweep: float,
        gaps: tuple[float, ...],
        ignore: frozenset[int],
    ) -> float:
        """How far (m, at most :data:`QUERY_DISTANCE`) the gripper stays from everything but
        ``ignore`` as it comes straight down ``sweep`` m onto a top-down grasp at ``xy``, its
        fingertips at ``tip_z`` and its closing axis at ``yaw``, with the pads ``gaps`` apart:
        the fingers and the palm as boxes swept over the descent, no arm and no IK needed."""
        p, cid = self._require(), self._cid
        c, s = math.cos(yaw), math.sin(yaw)
        turn = yaw + math.pi / 2  # the boxes' x axis along the pads, y along the closing axis
        quat = (0.0, 0.0, math.sin(turn / 2), math.cos(turn / 2))
        sweep = math.ceil(max(sweep, 0.0) / 0.01) * 0.01  # shapes are kept per centimetre
        finger, palm = self._probe_bodies(sweep)
        f_len, p_len = gripper.FINGER[2] + sweep, gripper.PALM[2] + sweep
        placements = [(palm, (xy[0], xy[1], tip_z + gripper.FINGER[2] + p_len / 2))]
        for gap in gaps:
            for side in (-1.0, 1.0):
                off = side * (gap / 2 + gripper.FINGER[1] / 2)
                centre = (xy[0] + off * c, xy[1] + off * s, tip_z + f_len / 2)
                placements.append((finger[len(placements) % 2], centre))
        out = QUERY_DISTANCE
        keep = np.array([o not in ignore for _, o in self._obstacles], dtype=bool)
        lo, hi = self._aabb_lo[keep], self._aabb_hi[keep]
        candidates = [b for (b, o), k in zip(self._obstacles, keep.tolist(), strict=True) if k]
        # Each box's axis-aligned bounds (turned by ``turn`` about z): only obstacles whose
        # bounds come within the query distance are queried exactly.
        ac, as_ = abs(math.cos(turn)), abs(math.sin(turn))
        finger_half = (gripper.FINGER[0] / 2, gripper.FINGER[1] / 2, f_len / 2)
        palm_half = (gripper.PALM[0] / 2, gripper.PALM[1] / 2, p_len / 2)
        for i, (body, centre) in enumerate(placements):
            hx, hy, hz = palm_half if i == 0 else finger_half
            half = np.array([ac * hx + as_ * hy, as_ * hx + ac * hy, hz])
            mid = np.asarray(centre)
            apart = _box_gaps((mid - half)[None], (mid + half)[None], lo, hi)[0]
            near = np.flatnonzero(apart < QUERY_DISTANCE).tolist()
            if not near:
                continue
            p.resetBasePositionAndOrientation(body, centre, quat, physicsClientId=cid)
            for b in near:
                for point in p.getClosestPoints(
                    body, candidates[b], QUERY_DISTANCE, physicsClientId=cid
                ):
                    out = min(out, float(point[8]))
            p.resetBasePositionAndOrientation(body, _PARKED, quat, physicsClientId=cid)
        return out

    def away_from_neighbours(
        self,
        obj_id: int,
        xyz: tuple[float, float, float],
        quat: tuple[float, float, float, float],
        within: float,
    ) -> tuple[float, float] | None:
        """The horizontal direction (unit x, y) leading object ``obj_id``, at ``xyz``,
        ``quat``, away from the objects its body comes within ``within`` m of (their contact
        normals, the nearer the more), or None when nothing is that near."""
        p, cid = self._require(), self._cid
        body = self._bodies[obj_id][1]
        p.resetBasePositionAndOrientation(body, xyz, quat, physicsClientId=cid)
        push = np.zeros(2)
        for other, oid in self._obstacles:
            if oid in (obj_id, TABLE_ID):
                continue
            for point in p.getClosestPoints(body, other, within, physicsClientId=cid):
                normal = np.asarray(point[7][:2])  # on the other body, pointing at this one
                push += normal * (within - float(point[8]))
        norm = float(np.linalg.norm(push))
        if norm < 1e-9:
            return None
        return float(push[0] / norm), float(push[1] / norm)

    def _probe_bodies(self, sweep: float) -> tuple[tuple[int, int], int]:
        key = round(sweep, 3)
        bodies = self._probes.get(key)
        if bodies is None:
            p, cid = self._p, self._cid
            f_half = [gripper.FINGER[0] / 2, gripper.FINGER[1] / 2, (gripper.FINGER[2] + sweep) / 2]
            p_half = [gripper.PALM[0] / 2, gripper.PALM[1] / 2, (gripper.PALM[2] + sweep) / 2]
            f_shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=f_half, physicsClientId=cid)
            p_shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=p_half, physicsClientId=cid)
            made = [
                int(p.createMultiBody(0, shape, -1, _PARKED, physicsClientId=cid))
                for shape in (f_shape, f_shape, p_shape)
            ]
            bodies = self._probes[key] = ((made[0], made[1]), made[2])
        return bodies

    def _travel(self, positions: FloatArray, carried: Carried | None) -> FloatArray:
        """How far (m) each moving part (arm links, then the carried object) can have moved
        from each sample to the next (row 0 is zeros): its frame's displacement plus its
        radius about the frame's origin times the frame's turn."""
        p, cid = self._require(), self._cid
        frames = joint_frames_batch(self.model, positions)  # (N, dof, 4, 4)
        origins, rots = frames[:, :, :3, 3], frames[:, :, :3, :3]
        shift = np.linalg.norm(np.diff(origins, axis=0), axis=2)  # (N - 1, dof)
        cos = (np.einsum("kjab,kjab->kj", rots[:-1], rots[1:]) - 1.0) / 2.0
        turn = np.arccos(np.clip(cos, -1.0, 1.0))  # (N - 1, dof)
        # Radii from the parts' boxes at the first sample (a box's far corner bounds its shape).
        self.set_joints(positions[0])
        boxes = [p.getAABB(self._arm, link, physicsClientId=cid) for link in self._links]
        if carried is not None:
            body = self._bodies[carried.object_id][1]
            pose = tcp_pose(self.model, positions[0]) @ np.asarray(carried.in_tool)
            p.resetBasePositionAndOrientation(
                body, pose[:3, 3].tolist(), _quaternion(pose[:3, :3]), physicsClientId=cid
            )
            boxes.append(p.getAABB(body, physicsClientId=cid))
        out = np.zeros((len(positions), len(self._links) + 1))  # no carried object: 0
        for part, (lo, hi) in enumerate(boxes):
            j = int(self._part_frame[part])
            if j < 0:
                continue
            corners = np.array(
                [[a, b, c] for a in (lo[0], hi[0]) for b in (lo[1], hi[1]) for c in (lo[2], hi[2])]
            )
            radius = float(np.max(np.linalg.norm(corners - origins[0, j], axis=1)))
            out[1:, part] = shift[:, j] + radius * turn[:, j]
        return out

    def restore(self, state: WorldState) -> None:
        """Put a carried object's body back where the state has it."""
        self.update(state)

    def check(
        self,
        segment: JointSegment,
        *,
        ignore: frozenset[int] = frozenset(),
        carried: Carried | None = None,
        gripper_gap: float | None = None,
    ) -> None:
        """Raise a ``collision`` PlanningError at the first sample of ``segment`` that touches.

        ``gripper_gap`` is the fingers' opening during the segment (None: fully open).
        """
        self.set_gripper(gripper_gap)
        positions = np.asarray(segment.positions)
        # Conservative advancement: a sample needs no check while every part has moved (summed
        # from sample to sample) less than its clearance at the last checked one.
        travel = self._travel(positions, carried)  # (N, parts): how far each part moved
        reach = np.cumsum(travel, axis=0)  # (N, parts): how far each part has come, in all
        last = len(positions) - 1
        k = 0
        while True:
            hit, clearance = self.clearances(positions[k], ignore, carried)
            if hit is not None:
                what, obj, dist = hit
                target = "the table" if obj == TABLE_ID else f"object {obj} ({self._names[obj]})"
                raise PlanningError(
                    "collision",
                    f"{segment.label}: {what} would touch {target} at t = "
                    f"{k * segment.period:.2f} s ({dist * 1000:.0f} mm)",
                    segment.object_id,
                )
            if k == last:
                return
            # The next sample to check: the first where some part has moved its clearance.
            budget = reach[k] + np.maximum(clearance, MIN_CHECK_STEP)
            k = min(
                last,
                min(
                    int(np.searchsorted(reach[:, j], budget[j], side="left"))
                    for j in range(reach.shape[1])
                ),
            )


def _box_gaps(a_lo: FloatArray, a_hi: FloatArray, b_lo: FloatArray, b_hi: FloatArray) -> FloatArray:
    """Distances (A, B) between axis-aligned boxes: a lower bound on the distance of what they
    hold (0 when they overlap)."""
    sep = np.maximum(b_lo[None] - a_hi[:, None], a_lo[:, None] - b_hi[None])
    out: FloatArray = np.sqrt(np.sum(np.maximum(sep, 0.0) ** 2, axis=2))
    return out


def _quaternion(r: FloatArray) -> list[float]:
    # Rotation matrix to (x, y, z, w), Shepperd's method.
    t = float(np.trace(r))
    if t > 0.0:
        s = 2.0 * np.sqrt(t + 1.0)
        return [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, s / 4]
    i = int(np.argmax(np.diag(r)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
    q = [0.0, 0.0, 0.0, 0.0]
    q[i] = s / 4
    q[j] = (r[j, i] + r[i, j]) / s
    q[k] = (r[k, i] + r[i, k]) / s
    q[3] = (r[k, j] - r[j, k]) / s
    return [float(v) for v in q]
