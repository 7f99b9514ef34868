"""The simulated world: a table, fruit and baskets in PyBullet, built from a semantic map.

The robot frame (REP 103, contracts §1) is the world frame: the arm's base at the origin, the
table in front along +x (top at z = 0.625), baskets left (+y) and right (-y), the Kinect at the
far side of the table looking back at the robot (eq. 12, see :mod:`sortbot.sim.camera`).

Lifecycle as py_trees does it: ``__init__`` stores the scene, :meth:`World.setup` connects its
own physics client (headless DIRECT), builds and settles; :meth:`World.shutdown` disconnects.
No global state: two worlds can live in one process.
"""

from __future__ import annotations

import contextlib
import math
import tempfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from types import ModuleType
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from sortbot.errors import require
from sortbot.lifecycle import Lifecycle
from sortbot.scene import SceneObject, SemanticMap
from sortbot.sim.errors import SimError
from sortbot.workcell import TABLE, WorkcellError
from sortbot.workcell.objects import Geometry, ObjectClass, color_word, object_class


@dataclass(frozen=True)
class WorldConfig:
    """Physics and layout settings (SI units)."""

    table_x: float = TABLE.centre[0]  # the workcell's table (it spans x 0.10-1.10, y -0.75-0.75)
    time_step: float = 1.0 / 240.0
    settle_seconds: float = 5.0  # upper bound of a settle()
    settle_speed: float = 2e-3  # m/s (and 10x that in rad/s) counts as at rest
    renderer: Literal["tiny", "egl", "auto"] = "tiny"
    floor: bool = True


def _pybullet() -> tuple[ModuleType, str]:
    pybullet = require("pybullet", "sim", "the simulator")
    pybullet_data = require("pybullet_data", "sim", "the simulator")
    return pybullet, pybullet_data.getDataPath()


@dataclass(frozen=True)
class _Placement:
    obj: SceneObject
    cls: ObjectClass
    geometry: Geometry
    rgba: tuple[float, float, float, float]
    euler: tuple[float, float, float]  # roll, pitch, yaw (rad)


#: The optional attributes that turn an object (radians; the body rotated about the world's
#: x by roll, then y by pitch, then z by yaw): a pear with roll="1.5708" is put down on its
#: side and rests there (or wherever it rolls to). Without them an object stands upright.
ANGLES = ("roll", "pitch", "yaw")


def _angle(obj: SceneObject, key: str) -> float:
    raw = obj.extra.get(key, "0")
    try:
        value = float(raw)
    except ValueError:
        raise SimError(f"object {obj.id}: attribute {key!r} = {raw!r} is not a number") from None
    if not math.isfinite(value):
        raise SimError(f"object {obj.id}: attribute {key!r} = {raw!r} is not finite")
    return value


def _euler(obj: SceneObject) -> tuple[float, float, float]:
    roll, pitch, yaw = (_angle(obj, k) for k in ANGLES)
    return roll, pitch, yaw


def half_height(geometry: Geometry, rotation: npt.NDArray[np.float64]) -> float:
    """How far below its origin a body of ``geometry`` turned by ``rotation`` reaches."""
    if geometry.mesh is not None:
        corners = geometry.mesh.vertices
    else:
        signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)]) / 2
        corners = np.vstack(
            [np.array(b.centre) + signs * np.array(b.extents) for b in geometry.boxes]
        )
    return float(-(corners @ rotation[2]).min())


def plan_placements(scene: SemanticMap) -> list[_Placement]:
    """Check every object against the registry (before any simulator work) and order them:
    containers first, then the rest from the lowest up."""
    out = []
    for obj in scene:
        try:
            cls = object_class(obj.name)
            rgba = cls.rgba(color_word(obj.color))
            geometry = cls.geometry(obj.size)
        except WorkcellError as err:
            raise SimError(f"object {obj.id}: {err}") from None
        out.append(_Placement(obj, cls, geometry, rgba, _euler(obj)))
    return sorted(out, key=lambda p: (p.cls.container is None, p.obj.z))


class World(Lifecycle):
    """A PyBullet world holding the objects of a ground-truth semantic map."""

    def __init__(self, scene: SemanticMap, config: WorldConfig | None = None) -> None:
        self.scene = scene
        self.config = config or WorldConfig()
        self._placements = plan_placements(scene)  # bad maps fail here, before setup()
        self._p: ModuleType | None = None
        self._client = -1
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self._bodies: dict[int, int] = {}
        self._containers: dict[int, Geometry] = {}
        self.table_id = -1
        self.floor_id = -1
        self.renderer = "tiny"
        self._step_listeners: list[Callable[[int], None]] = []
        self.steps = 0  # physics steps taken since setup

    # -- lifecycle -------------------------------------------------------------------------
    def setup(self) -> None:
        """Connect a headless physics client, build the table and the objects, settle them."""
        if self._p is not None:
            return
        p, data = _pybullet()
        self._client = p.connect(p.DIRECT)
        if self._client < 0:
            raise SimError("PyBullet could not start a physics client")
        self._p = p
        try:
            self._load_renderer(p)
            self._tmp = tempfile.TemporaryDirectory(prefix="sortbot-sim-")
            cid = self._client
            p.setAdditionalSearchPath(data, physicsClientId=cid)
            p.setGravity(0.0, 0.0, -9.81, physicsClientId=cid)
            p.setTimeStep(self.config.time_step, physicsClientId=cid)
            if self.config.floor:
                self.floor_id = p.loadURDF("plane.urdf", physicsClientId=cid)
            turn = p.getQuaternionFromEuler((0.0, 0.0, math.pi / 2.0))
            self.table_id = p.loadURDF(
                "table/table.urdf",
                (self.config.table_x, 0.0, 0.0),
                turn,
                useFixedBase=True,
                physicsClientId=cid,
            )
            for placement in self._placements:
                self._bodies[placement.obj.id] = self._build(p, placement)
            self.settle()
        except BaseException:
            self.shutdown()
            raise

    def shutdown(self) -> None:
        """Disconnect the physics client and remove the generated mesh files."""
        if self._p is not None and self._client >= 0:
            with contextlib.suppress(Exception):  # already gone: nothing left to clean
                self._p.disconnect(physicsClientId=self._client)
        self._p, self._client = None, -1
        self._bodies.clear()
        self._containers.clear()
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    # -- access ----------------------------------------------------------------------------
    @property
    def pybullet(self) -> Any:
        """The pybullet module, for code that adds bodies (e.g. an arm) to this world."""
        if self._p is None:
            raise SimError("the world is not set up (call setup() or use it as a context manager)")
        return self._p

    @property
    def client(self) -> int:
        """This world's physics client id (pass it as ``physicsClientId``)."""
        self.pybullet  # noqa: B018 - raises when not set up
        return self._client

    @property
    def body_ids(self) -> Mapping[int, int]:
        """Scene-object id -> PyBullet body id."""
        return dict(self._bodies)

    def object_of_body(self) -> dict[int, int]:
        """PyBullet body id -> scene-object id."""
        return {body: obj for obj, body in self._bodies.items()}

    def pose(self, obj_id: int) -> tuple[tuple[float, float, float], tuple[float, ...]]:
        """Position (bounding-box centre) and orientation quaternion (x, y, z, w) of an object."""
        pos, quat = self.pybullet.getBasePositionAndOrientation(
            self._bodies[obj_id], physicsClientId=self._client
        )
        return (float(pos[0]), float(pos[1]), float(pos[2])), tuple(map(float, quat))

    def truth(self) -> SemanticMap:
        """The scene as it is now: same ids, words and sizes, the simulated positions."""
        objects = []
        for obj in self.scene:
            (x, y, z), quat = self.pose(obj.id)
            extra = dict(obj.extra)
            turned = [k for k in ANGLES if k in extra]
            if turned:  # as it rests now; a turned object says all three
                angles = self.pybullet.getEulerFromQuaternion(quat)
                keys = ANGLES if turned != ["yaw"] else ("yaw",)
                extra.update({k: f"{angles[ANGLES.index(k)]:.4f}" for k in keys})
            objects.append(replace(obj, x=round(x, 4), y=round(y, 4), z=round(z, 4), extra=extra))
        return SemanticMap(objects=tuple(objects), frame=self.scene.frame)

    def container_of(self, obj_id: int) -> int | None:
        """The container (basket, box) whose inside holds the object, if any."""
        pos, _ = self.pose(obj_id)
        for cid, geom in self._containers.items():
            if cid == obj_id:
                continue
            cpos, cquat = self.pose(cid)
            rot = np.asarray(self.pybullet.getMatrixFromQuaternion(cquat)).reshape(3, 3)
            local = rot.T @ (np.asarray(pos) - np.asarray(cpos))
            sx, sy, sz = geom.extents
            if abs(local[0]) < sx / 2 and abs(local[1]) < sy / 2 and -sz / 2 < local[2] < sz:
                return cid
        return None

    # -- simulation ------------------------------------------------------------------------
    def step(self, steps: int = 1) -> None:
        """Advance the physics by ``steps`` time steps."""
        for _ in range(steps):
            self.pybullet.stepSimulation(physicsClientId=self._client)
            self.steps += 1
            for listener in self._step_listeners:
                listener(self.steps)

    def on_step(self, listener: Callable[[int], None]) -> Callable[[], None]:
        """Call ``listener(steps so far)`` after every physics step (in the stepping thread;
        keep it short). Returns the function that removes it again."""
        self._step_listeners.append(listener)

        def remove() -> None:
            if listener in self._step_listeners:
                self._step_listeners.remove(listener)

        return remove

    def at_rest(self) -> bool:
        p, cid, tol = self.pybullet, self._client, self.config.settle_speed
        for body in self._bodies.values():
            lin, ang = p.getBaseVelocity(body, physicsClientId=cid)
            if np.linalg.norm(lin) > tol or np.linalg.norm(ang) > 10.0 * tol:
                return False
        return True

    def settle(self, seconds: float | None = None) -> bool:
        """Step until every object is at rest for 0.1 s, at most ``seconds``; True if at rest."""
        limit = self.config.settle_seconds if seconds is None else seconds
        steps = max(1, round(limit / self.config.time_step))
        calm_needed = max(1, round(0.1 / self.config.time_step))
        calm = 0
        for _ in range(steps):
            self.step()
            calm = calm + 1 if self.at_rest() else 0
            if calm >= calm_needed:
                return True
        return False

    def camera_image(
        self, width: int, height: int, view: list[float], projection: list[float]
    ) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.float64], npt.NDArray[np.int64]]:
        """RGBA (H, W, 4), depth buffer (H, W) and segmentation (H, W) from PyBullet."""
        p = self.pybullet
        flag = p.ER_BULLET_HARDWARE_OPENGL if self.renderer == "egl" else p.ER_TINY_RENDERER
        _, _, rgba, depth, seg = p.getCameraImage(
            width,
            height,
            view,
            projection,
            renderer=flag,
            shadow=0,
            lightAmbientCoeff=1.0,
            lightDiffuseCoeff=0.0,
            lightSpecularCoeff=0.0,
            physicsClientId=self._client,
        )
        return (
            np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4),
            np.asarray(depth, dtype=np.float64).reshape(height, width),
            np.asarray(seg, dtype=np.int64).reshape(height, width),
        )

    # -- building --------------------------------------------------------------------------
    def _load_renderer(self, p: ModuleType) -> None:
        # EGL must be loaded before any body, or its frames come out blank.
        self.renderer = "tiny"
        if self.config.renderer == "tiny":
            return
        import pkgutil

        loader = pkgutil.get_loader("eglRenderer")
        plugin = -1
        if loader is not None:
            path = loader.get_filename()  # type: ignore[attr-defined]
            plugin = p.loadPlugin(path, "_eglRendererPlugin", physicsClientId=self._client)
        if plugin >= 0:
            self.renderer = "egl"
        elif self.config.renderer == "egl":
            raise SimError("the EGL renderer plugin did not load (use renderer='tiny')")

    def _support(self, x: float, y: float) -> float:
        # The height an object at (x, y) rests on: a container's floor, the table, the floor.
        for cid, geom in self._containers.items():
            (cx, cy, cz), quat = self.pose(cid)
            yaw = self.pybullet.getEulerFromQuaternion(quat)[2]
            c, s = math.cos(yaw), math.sin(yaw)
            lx, ly = c * (x - cx) + s * (y - cy), -s * (x - cx) + c * (y - cy)
            sx, sy, sz = geom.extents
            if abs(lx) < sx / 2 and abs(ly) < sy / 2:
                return cz - sz / 2 + geom.boxes[0].extents[2]
        half_x, half_y = TABLE.depth / 2, TABLE.width / 2
        if abs(x - self.config.table_x) < half_x and abs(y) < half_y:
            return TABLE.top
        return 0.0

    def _build(self, p: ModuleType, pl: _Placement) -> int:
        cid, geom, obj = self._client, pl.geometry, pl.obj
        if geom.mesh is not None:
            if self._tmp is None:
                raise SimError("the world is not set up: no folder for its meshes")
            path = Path(self._tmp.name) / f"{pl.cls.name}-{obj.size:.6f}.obj"
            if not path.exists():
                path.write_text(geom.mesh.to_obj(), encoding="ascii")
            shape = p.createCollisionShape(p.GEOM_MESH, fileName=str(path), physicsClientId=cid)
            visual = p.createVisualShape(
                p.GEOM_MESH, fileName=str(path), rgbaColor=pl.rgba, physicsClientId=cid
            )
        else:
            halves = [[e / 2 for e in b.extents] for b in geom.boxes]
            centres = [list(b.centre) for b in geom.boxes]
            n = len(geom.boxes)
            shape = p.createCollisionShapeArray(
                [p.GEOM_BOX] * n,
                halfExtents=halves,
                collisionFramePositions=centres,
                physicsClientId=cid,
            )
            visual = p.createVisualShapeArray(
                [p.GEOM_BOX] * n,
                halfExtents=halves,
                visualFramePositions=centres,
                rgbaColors=[list(pl.rgba)] * n,
                physicsClientId=cid,
            )
        if shape < 0 or visual < 0:
            raise SimError(f"object {obj.id}: PyBullet could not build its shape")
        # Never inside the table or a basket floor: lift onto the support, or let it drop.
        bottom = self._support(obj.x, obj.y) + 0.0005
        quat = p.getQuaternionFromEuler(pl.euler)
        rotation = np.asarray(p.getMatrixFromQuaternion(quat)).reshape(3, 3)
        z = max(obj.z, bottom + half_height(geom, rotation))
        body = int(
            p.createMultiBody(
                geom.mass, shape, visual, (obj.x, obj.y, z), quat, physicsClientId=cid
            )
        )
        p.changeDynamics(
            body,
            -1,
            lateralFriction=0.8,
            rollingFriction=0.0005,
            spinningFriction=0.001,
            restitution=0.0,
            physicsClientId=cid,
        )
        if pl.cls.container is not None:
            self._containers[obj.id] = geom
        return body
