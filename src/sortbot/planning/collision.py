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
import tempfile
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import GRIPPER_JOINTS, ArmModel, write_urdf
from sortbot.planning.errors import PlanningError
from sortbot.planning.kinematics import tcp_pose
from sortbot.planning.segment import JointSegment
from sortbot.planning.world_state import (
    TABLE_CENTRE,
    TABLE_SIZE,
    TABLE_THICKNESS,
    TABLE_TOP,
    ObjectPose,
    WorldState,
)

FloatArray = npt.NDArray[np.float64]

#: m: no point of the arm (or a carried object) is farther than this from joint i's axis.
LEVERS = (1.3, 1.3, 0.95, 0.5, 0.5, 0.3)
MIN_CHECK_STEP = 0.004  # m of motion between checks at the closest
QUERY_DISTANCE = 0.04  # m: distances up to this are reported by each closest-points query
ARM_MARGIN = 0.003  # m the arm keeps from everything it must not touch
CARRIED_MARGIN = -0.002  # m: the carried object may graze (it starts resting on the table)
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


class CollisionScene:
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
        half = [TABLE_SIZE[0] / 2, TABLE_SIZE[1] / 2, TABLE_THICKNESS / 2]
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self._cid)
        centre = (TABLE_CENTRE[0], TABLE_CENTRE[1], TABLE_TOP - TABLE_THICKNESS / 2)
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

    def __enter__(self) -> CollisionScene:
        self.setup()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.shutdown()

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
        for index, value in zip(self._joint_index, q, strict=True):
            p.resetJointState(self._arm, index, float(value), physicsClientId=self._cid)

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
        and the clearance: how far (m) every checked part is from touching, at most
        :data:`QUERY_DISTANCE`."""
        p, cid = self._require(), self._cid
        self.set_joints(q)
        carried_body = -1
        if carried is not None:
            carried_body = self._bodies[carried.object_id][1]
            pose = tcp_pose(self.model, q) @ np.asarray(carried.in_tool)
            quat = _quaternion(pose[:3, :3])
            p.resetBasePositionAndOrientation(
                carried_body, pose[:3, 3].tolist(), quat, physicsClientId=cid
            )
        clearance = QUERY_DISTANCE
        # Broad phase: only link-obstacle pairs whose boxes, grown by the query distance, meet.
        links = np.array(
            [p.getAABB(self._arm, link, physicsClientId=cid) for link in self._links]
        )  # (L, 2, 3)
        lo, hi = self._aabb_lo, self._aabb_hi  # (B, 3) each
        near = np.all(links[:, None, 0] <= hi[None] + QUERY_DISTANCE, axis=2) & np.all(
            links[:, None, 1] >= lo[None] - QUERY_DISTANCE, axis=2
        )  # (L, B)
        for b, (body, obj) in enumerate(self._obstacles):
            if obj in ignore or body == carried_body:
                continue
            for index in np.flatnonzero(near[:, b]).tolist():
                for point in p.getClosestPoints(
                    self._arm,
                    body,
                    QUERY_DISTANCE,
                    linkIndexA=self._links[index],
                    physicsClientId=cid,
                ):
                    dist = point[8]
                    if dist < ARM_MARGIN:
                        return (f"arm link {point[3]}", obj, dist), 0.0
                    clearance = min(clearance, dist - ARM_MARGIN)
        if carried_body >= 0:
            assert carried is not None
            c_lo, c_hi = (np.asarray(v) for v in p.getAABB(carried_body, physicsClientId=cid))
            close = np.all(c_lo <= hi + QUERY_DISTANCE, axis=1) & np.all(
                c_hi >= lo - QUERY_DISTANCE, axis=1
            )
            for b in np.flatnonzero(close).tolist():
                body, obj = self._obstacles[b]
                if obj in ignore or body == carried_body:
                    continue
                for point in p.getClosestPoints(
                    carried_body, body, QUERY_DISTANCE, physicsClientId=cid
                ):
                    dist = point[8]
                    if dist < CARRIED_MARGIN:
                        return (f"the carried object {carried.object_id}", obj, dist), 0.0
                    clearance = min(clearance, dist - CARRIED_MARGIN)
        return None, clearance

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
        # Conservative advancement: no point of the arm moves farther than the joints' travel
        # times their levers, so samples within the last clearance need no check.
        steps = np.abs(np.diff(positions, axis=0)) @ np.asarray(LEVERS)
        travel = np.concatenate([[0.0], steps])
        budget, moved = 0.0, 0.0
        for k, q in enumerate(positions):
            moved += float(travel[k])
            if 0 < k < len(positions) - 1 and moved < budget:
                continue
            hit, clearance = self.contacts(q, ignore, carried)
            budget, moved = max(clearance, MIN_CHECK_STEP), 0.0
            if hit is not None:
                what, obj, dist = hit
                target = "the table" if obj == TABLE_ID else f"object {obj} ({self._names[obj]})"
                raise PlanningError(
                    "collision",
                    f"{segment.label}: {what} would touch {target} at t = "
                    f"{k * segment.period:.2f} s ({dist * 1000:.0f} mm)",
                    segment.object_id,
                )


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
