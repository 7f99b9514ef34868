"""The perception pipeline (Fig. 9): one RGB-D frame or organized cloud to a semantic map.

pass-through -> table plane -> points above the table -> voxel grid -> clusters (``front``) ->
per cluster (``recognise``): colour and size from its points, CSHOT set -> eq. 6 ranking of
the plausible models -> pose (eqs. 9-11) and verification -> touching objects split
(``split``) -> merged objects, free space, one per place (``resolve``) -> eq. 12 to the robot
frame -> eq. 13 map.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace

import numpy as np
import numpy.typing as npt
from threadpoolctl import ThreadpoolController

from sortbot.perception import kernels
from sortbot.perception.arrays import Colors, Index, Points, percentile
from sortbot.perception.color import ColorTable
from sortbot.perception.config import PerceptionConfig
from sortbot.perception.contents import (
    container_contents,
    floor_of,
    holder,
    is_container,
    recognise_inside,
)
from sortbot.perception.context import Clock, Context, View
from sortbot.perception.errors import PerceptionError, given
from sortbot.perception.front import table_scene
from sortbot.perception.fusion import fuse
from sortbot.perception.geometry import extent_on_table
from sortbot.perception.models import ObjectModel
from sortbot.perception.pinhole import near_border, pixels
from sortbot.perception.plane import Plane
from sortbot.perception.recognise import recognise
from sortbot.perception.records import Detection
from sortbot.perception.resolve import free_space, merge, one_per_place
from sortbot.perception.split import join_pieces, split_rejected
from sortbot.perception.verify import intrinsics_from_cloud
from sortbot.scene import SceneObject, SemanticMap, kinect_to_robot
from sortbot.sensor import Mount, RGBDFrame
from sortbot.sensor.pcd import PointCloud

__all__ = [
    "UNIDENTIFIED",
    "Detection",
    "Perception",
    "PerceptionConfig",
    "perceive",
    "perceive_frames",
]

#: The map attribute (contracts §1, optional) of an object seen but not identified: the image
#: border cuts it and too little of it is in view to tell what it is. Its ``name`` is "object",
#: its ``shape`` "unknown"; x y z and size are those of the part in view.
UNIDENTIFIED = "unidentified"


@dataclass(frozen=True, eq=False)
class Perception:
    """The semantic map, stage timings (ms) and what a person debugging it wants to see."""

    map: SemanticMap
    timings: Mapping[str, float]
    detections: tuple[Detection, ...]
    points: Points = field(default_factory=lambda: np.zeros((0, 3)))  # object cloud (camera)
    colors: Colors = field(default_factory=lambda: np.zeros((0, 3), np.uint8))
    clusters: tuple[Index, ...] = ()
    plane: Plane | None = None
    image: npt.NDArray[np.uint8] | None = None
    K: npt.NDArray[np.float64] | None = None


@dataclass(frozen=True, eq=False)
class _Input:
    mount: Mount | None
    image: npt.NDArray[np.uint8] | None
    view: View | None


def _input(source: RGBDFrame | PointCloud) -> _Input:
    """Mount, image and depth view of the input (``front.table_scene`` takes its points)."""
    if isinstance(source, RGBDFrame):
        return _Input(source.mount, source.rgb, View(source.depth, source.K))
    if isinstance(source, PointCloud):
        if source.rgb is None:
            raise PerceptionError("the cloud has no colour (rgb/rgba field): colour is needed")
        if not source.organized:
            return _Input(None, None, None)
        K = intrinsics_from_cloud(source.xyz)
        return _Input(None, source.rgb, None if K is None else View(source.xyz[..., 2], K))
    raise PerceptionError(f"perceive needs an RGBDFrame or a PointCloud, got {type(source)}")


_BLAS = ThreadpoolController()


def perceive(
    source: RGBDFrame | PointCloud,
    models: Sequence[ObjectModel],
    frame: str = "robot",
    config: PerceptionConfig | None = None,
    colors: ColorTable | None = None,
) -> Perception:
    """Perceive one frame: the semantic map (eq. 13) in the robot or the camera frame."""
    # The numba kernels already use both cores; a multi-threaded BLAS beside them only
    # oversubscribes them (a 160 x 400 descriptor product took 28 ms instead of 2).
    with _BLAS.limit(limits=1, user_api="blas"):
        return _perceive(source, models, frame, config or PerceptionConfig(), colors)


def _perceive(
    source: RGBDFrame | PointCloud,
    models: Sequence[ObjectModel],
    frame: str,
    cfg: PerceptionConfig,
    colors: ColorTable | None,
) -> Perception:
    if frame not in ("robot", "camera"):
        raise PerceptionError(f"frame must be 'robot' or 'camera', got {frame!r}")
    if not models:
        raise PerceptionError("no object models: build them with 'sortbot models build'")
    clock = Clock()
    given = _input(source)
    mount = given.mount
    if frame == "robot" and mount is None:
        raise PerceptionError(
            "the input has no camera mount (eq. 12 parameters): use frame 'camera'"
        )
    up = None
    if mount is not None:  # the robot's z in camera coordinates: the table is horizontal
        up = mount.robot_from_camera()[:3, :3].T @ np.array([0.0, 0.0, 1.0])
    front = replace(cfg.front, leaf=cfg.features.resolution)  # clouds as described
    scene = table_scene(source, up, front, clock.lap)  # pass-through ... clusters
    ctx = Context(
        scene.points,
        scene.colors,
        scene.plane,
        models,
        cfg,
        colors or ColorTable.load(),
        clock,
        given.view,
    )
    raw = _recognise_all(scene.clusters, ctx)
    # A model the camera sees through is not there: its cluster is one nothing explains yet
    # (an apple sized as one sphere with the bottom of the pear it touches), split as such.
    raw = [free_space(d, ctx) for d in raw]
    raw = join_pieces(raw, scene.clusters, ctx)  # one object the camera sees in two pieces
    detections, clusters = split_rejected(raw, scene.clusters, ctx)
    detections, clusters = container_contents(detections, clusters, ctx)  # a can in a bin
    detections = merge(detections, clusters, ctx)
    detections = [free_space(d, ctx) for d in detections]  # the parts split and merged too
    detections = one_per_place(detections, clusters, ctx)
    clock.lap("verify")
    cut = _cut_by_border(detections, clusters, ctx)
    smap = _semantic_map(detections, cut, frame, mount)
    clock.lap("map")
    timings = dict(clock.timings)
    timings["total"] = (time.perf_counter() - clock.start) * 1000.0  # wall clock
    return Perception(
        smap,
        timings,
        tuple(detections),
        ctx.points,
        ctx.colors,
        tuple(clusters),
        ctx.plane,
        given.image,
        None if given.view is None else given.view.K,
    )


_POOLS: dict[int, ThreadPoolExecutor] = {}  # by their number of threads, made on first use
_POOLS_LOCK = threading.Lock()


def _pool(workers: int) -> ThreadPoolExecutor:
    """The recognition threads, ``workers`` of them: one pool for each number asked (a later
    call with another number does not get the first call's pool)."""
    with _POOLS_LOCK:
        pool = _POOLS.get(workers)
        if pool is None:
            pool = ThreadPoolExecutor(workers, thread_name_prefix="sortbot-recognise")
            _POOLS[workers] = pool
        return pool


def _recognise_all(clusters: Sequence[Index], ctx: Context) -> list[Detection]:
    """Each cluster recognised (``recognise``), in cluster order: first those as large as a
    container, then the others, each lying in an accepted container on its floor
    (``contents.recognise_inside``: a banana on a bin's floor showed the floor's height too
    and came out the long banana). The clusters of a phase are independent: with the compiled
    kernels (one core each, the GIL released) they are recognised on a thread per core
    (``kernels.threads``), the largest first; in numba one after another, its kernels
    spreading their own loops over the cores themselves."""
    large = ctx.config.features.large
    first = [ci for ci in range(len(clusters)) if _may_hold(ctx.points[clusters[ci]], ctx, large)]
    out: dict[int, Detection] = {}
    out.update(_recognise_each(first, clusters, ctx))
    holders = [d for d in out.values() if is_container(d, ctx)]
    floors = [
        floor_of(d, ctx, ctx.points[np.concatenate([clusters[c] for c in d.clusters])])
        for d in holders
    ]
    rest = [ci for ci in range(len(clusters)) if ci not in out]
    out.update(_recognise_each(rest, clusters, ctx, holders, floors))
    return [out[ci] for ci in range(len(clusters))]


def _may_hold(pts: Points, ctx: Context, large: float) -> bool:
    """Whether a cluster is as large as a container (its footprint's longer side)."""
    sub = pts[:: max(1, len(pts) // 500)]
    lo, hi = sub.min(axis=0), sub.max(axis=0)
    if float(np.linalg.norm(hi - lo)) < large:  # its box's diagonal: most clusters, at once
        return False
    return extent_on_table(sub, ctx.plane).length >= large


def _recognise_each(
    cis: Sequence[int],
    clusters: Sequence[Index],
    ctx: Context,
    holders: Sequence[Detection] = (),
    floors: Sequence[Plane] = (),
) -> dict[int, Detection]:
    """The clusters ``cis`` recognised, those lying in one of the ``holders`` on its floor
    (``floors``, one each)."""

    def one(ci: int) -> Detection:
        idx = clusters[ci]
        pts = ctx.points[idx]
        k = holder(pts, holders) if holders else None
        if k is not None:
            return recognise_inside(ci, idx, holders[k], ctx, floors[k])
        return recognise(ci, pts, ctx.colors[idx], ctx, ctx.partial(idx))

    workers = kernels.threads()
    if min(workers, len(cis)) < 2:
        return {ci: one(ci) for ci in cis}

    def timed(ci: int) -> Detection:
        ctx.clock.resume()
        return one(ci)

    largest = sorted(cis, key=lambda ci: -len(clusters[ci]))
    pool = _pool(workers)  # no more of its threads busy than there are clusters
    futures = {ci: pool.submit(timed, ci) for ci in largest}
    out = {ci: futures[ci].result() for ci in cis}
    ctx.clock.resume()  # the waiting is the workers' stages
    return out


def perceive_frames(
    frames: Sequence[RGBDFrame],
    models: Sequence[ObjectModel],
    frame: str = "robot",
    config: PerceptionConfig | None = None,
    colors: ColorTable | None = None,
) -> Perception:
    """Perceive a still scene from several frames of one camera (3-5): their per-pixel median
    (``fusion.fuse``), so that what one frame's noise breaks up or makes up does not count."""
    start = time.perf_counter()
    fused = fuse(frames)
    fuse_ms = (time.perf_counter() - start) * 1000.0
    result = perceive(fused, models, frame, config, colors)
    timings = {"fuse": fuse_ms, **result.timings}
    timings["total"] = result.timings["total"] + fuse_ms
    return replace(result, timings=timings)


def _cut_by_border(
    detections: Sequence[Detection], clusters: Sequence[Index], ctx: Context
) -> list[Detection]:
    """The rejected detections the image border cuts, whose points no accepted object took,
    that could be one object on the table (no larger than the largest model, and its lowest
    point in view no higher than the tallest model stands: not the arm reaching in from
    above): something is there, too little in view to say what."""
    if ctx.view is None:
        return []
    taken = {c for d in detections if d.label is not None for c in d.clusters}
    largest = max(m.sizes[1] for m in ctx.models)
    tallest = max(m.height or m.sizes[1] for m in ctx.models)
    out = []
    for d in detections:
        if d.label is not None or any(c in taken for c in d.clusters) or d.size > largest:
            continue
        idx = np.concatenate([clusters[c] for c in d.clusters])
        pts = ctx.points[idx]
        on_table = percentile(ctx.plane.heights(pts), 2.0) <= tallest
        if on_table and near_border(*pixels(pts, ctx.view.K), ctx.view.depth.shape):
            out.append(d)
    return out


def _semantic_map(
    detections: Sequence[Detection],
    unidentified: Sequence[Detection],
    frame: str,
    mount: Mount | None,
) -> SemanticMap:
    """eq. 13: the accepted detections, then the unidentified ones, in the robot frame by
    eq. 12 or in the camera's."""
    objects: list[SceneObject] = []
    for det in [*(d for d in detections if d.label is not None), *unidentified]:
        known = det.label is not None
        c = np.array(det.center)
        if frame == "robot":
            m = given(mount, "the camera mount of a robot-frame map")
            c = kinect_to_robot(c, m.theta, m.d, m.l, m.h)  # eq. 12
        objects.append(
            SceneObject(
                id=len(objects) + 1,
                name=det.label or "object",
                color=det.color,
                shape=det.shape if known else "unknown",
                x=round(float(c[0]), 4),
                y=round(float(c[1]), 4),
                z=round(float(c[2]), 4),
                size=round(det.size, 4),
                extra={} if known else {UNIDENTIFIED: "true"},
            )
        )
    return SemanticMap(objects=tuple(objects), frame=frame)
