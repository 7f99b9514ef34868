"""The perception pipeline (Fig. 9): one RGB-D frame or organized cloud to a semantic map.

pass-through -> table plane -> points above the table -> voxel grid -> clusters -> per cluster:
colour and size from its points, CSHOT set -> eq. 6 ranking of the plausible models -> pose
(eqs. 9-11) and verification -> merged objects -> eq. 12 to the robot frame -> eq. 13 map.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import numpy.typing as npt
from threadpoolctl import ThreadpoolController

from sortbot.perception.arrays import Colors, Index, Points
from sortbot.perception.cluster import (
    color_split,
    convex_segments,
    euclidean_clusters,
    merge_stacked,
)
from sortbot.perception.color import ColorTable, cluster_color, median_color
from sortbot.perception.errors import PerceptionError
from sortbot.perception.features import FeatureParams, Features, describe
from sortbot.perception.front import FrontParams, table_scene
from sortbot.perception.geometry import (
    Extent,
    extent_on_table,
    sphere_extent,
    sphere_segments,
    standing_poses,
)
from sortbot.perception.matching import SetStats, nearest_descriptors, set_distance, set_stats
from sortbot.perception.models import ObjectModel
from sortbot.perception.normals import estimate_normals
from sortbot.perception.plane import Plane, plane_basis
from sortbot.perception.pose import Pose, covered, ransac_pose, residual, scaled_icp
from sortbot.perception.verify import (
    Hypothesis,
    VerifyParams,
    accept,
    color_match,
    free_space_violation,
    intrinsics_from_cloud,
    lab,
    merge_groups,
    occluded,
    plausible,
    same_place,
    score,
    size_outside,
)
from sortbot.scene import SceneObject, SemanticMap, kinect_to_robot
from sortbot.sensor import Mount, RGBDFrame
from sortbot.sensor.pcd import PointCloud


@dataclass(frozen=True)
class PerceptionConfig:
    front: FrontParams = field(default_factory=FrontParams)  # pass-through ... clusters
    features: FeatureParams = field(default_factory=FeatureParams)
    verify: VerifyParams = field(default_factory=VerifyParams)
    candidates: int = 3  # at most this many shortlisted models are posed per cluster
    pose_threshold: float = 0.01
    free_space_margin: float = 0.01
    max_free_space: float = 0.1  # of a posed model's points may lie where the camera saw beyond
    good_start: float = 0.9  # a footprint pose this good needs no descriptor correspondences
    size_from_model: bool = True  # size from the fitted (scaled) model
    center_from_model: bool = True  # non-round objects' centre: the posed model's origin
    concavity: float = 0.2  # creases sharper than this split a cluster nothing explains


@dataclass(frozen=True, eq=False)
class Detection:
    """One cluster's outcome: accepted (``label`` set) or rejected (``label`` None)."""

    clusters: tuple[int, ...]
    label: str | None
    shape: str
    color: str
    size: float
    center: tuple[float, float, float]  # camera frame
    distance: float = float("nan")
    fitness: float = 0.0
    rmse: float = float("inf")
    pose: Pose | None = None
    model: ObjectModel | None = None
    #: Where its descriptors were computed (camera frame).
    keypoints: Points = field(default_factory=lambda: np.zeros((0, 3)))
    scale: float = 1.0  # of the model, as fitted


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


def _input(
    source: RGBDFrame | PointCloud,
) -> tuple[
    Mount | None,
    npt.NDArray[np.uint8] | None,
    npt.NDArray[np.float64] | None,
    npt.NDArray[np.floating] | None,
]:
    """Mount, image, intrinsics and depth of the input (``front.table_scene`` takes its points)."""
    if isinstance(source, RGBDFrame):
        return source.mount, source.rgb, source.K, source.depth
    if isinstance(source, PointCloud):
        if source.rgb is None:
            raise PerceptionError("the cloud has no colour (rgb/rgba field): colour is needed")
        if not source.organized:
            return None, None, None, None
        return None, source.rgb, intrinsics_from_cloud(source.xyz), source.xyz[..., 2]
    raise PerceptionError(f"perceive needs an RGBDFrame or a PointCloud, got {type(source)}")


class _Clock:
    def __init__(self) -> None:
        self.t = time.perf_counter()
        self.timings: dict[str, float] = {}

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.timings[name] = self.timings.get(name, 0.0) + (now - self.t) * 1000.0
        self.t = now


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
        return _perceive(source, models, frame, config, colors)


def _perceive(
    source: RGBDFrame | PointCloud,
    models: Sequence[ObjectModel],
    frame: str,
    config: PerceptionConfig | None,
    colors: ColorTable | None,
) -> Perception:
    cfg = config or PerceptionConfig()
    table_colors = colors or ColorTable.load()
    if frame not in ("robot", "camera"):
        raise PerceptionError(f"frame must be 'robot' or 'camera', got {frame!r}")
    if not models:
        raise PerceptionError("no object models: build them with 'sortbot models build'")
    clock = _Clock()
    start = clock.t
    mount, image, K, depth = _input(source)
    if frame == "robot" and mount is None:
        raise PerceptionError(
            "the input has no camera mount (eq. 12 parameters): use frame 'camera'"
        )
    up = None
    if mount is not None:  # the robot's z in camera coordinates: the table is horizontal
        up = mount.robot_from_camera()[:3, :3].T @ np.array([0.0, 0.0, 1.0])
    front = replace(cfg.front, leaf=cfg.features.resolution)  # clouds as described
    scene = table_scene(source, up, front, clock.lap)  # pass-through ... clusters
    plane, obj_pts, obj_col, clusters = scene.plane, scene.points, scene.colors, scene.clusters

    stats = [m.stats() for m in models]
    raw: list[Detection] = []
    kps: list[Points] = []

    view = (depth, K) if depth is not None and K is not None else None
    sees_through = None
    if view is not None:
        seen, intrinsics = view

        def sees_through(posed: Points) -> float:
            return free_space_violation(posed, seen, intrinsics, cfg.free_space_margin)

    def partial(idx: Index) -> Callable[[], bool]:
        """Whether part of the cluster is hidden (its measured size a lower bound): tested
        once, and only when a decision needs it."""
        return functools.cache(lambda: view is not None and occluded(obj_pts[idx], *view))

    # One cluster after another: the numba kernels inside each stage run on all cores.
    for ci, idx in enumerate(clusters):
        det, kp = _recognise(
            ci,
            obj_pts[idx],
            obj_col[idx],
            plane,
            models,
            stats,
            cfg,
            table_colors,
            clock,
            partial(idx),
            sees_through,
        )
        raw.append(replace(det, keypoints=kp))
        kps.append(kp)
    clusters = list(clusters)
    raw, kps = _split_rejected(
        raw,
        kps,
        clusters,
        obj_pts,
        obj_col,
        plane,
        models,
        stats,
        cfg,
        table_colors,
        clock,
    )
    detections = _merge(raw, clusters, obj_pts, obj_col, plane, models, table_colors, cfg)
    if sees_through is not None:  # a model the camera sees through is not there
        detections = [_free_space(d, sees_through, cfg) for d in detections]
    detections = _one_per_place(detections, clusters, obj_pts, plane, cfg)
    clock.lap("verify")

    objects: list[SceneObject] = []
    for det in detections:
        if det.label is None:
            continue
        c = np.array(det.center)
        if frame == "robot":
            assert mount is not None
            c = kinect_to_robot(c, mount.theta, mount.d, mount.l, mount.h)  # eq. 12
        objects.append(
            SceneObject(
                id=len(objects) + 1,
                name=det.label,
                color=det.color,
                shape=det.shape,
                x=round(float(c[0]), 4),
                y=round(float(c[1]), 4),
                z=round(float(c[2]), 4),
                size=round(det.size, 4),
            )
        )
    smap = SemanticMap(objects=tuple(objects), frame=frame)
    clock.lap("map")
    timings = dict(clock.timings)
    timings["total"] = (time.perf_counter() - start) * 1000.0  # wall clock
    return Perception(
        smap,
        timings,
        tuple(detections),
        obj_pts,
        obj_col,
        tuple(clusters),
        plane,
        image,
        K,
    )


def _split_rejected(
    raw: list[Detection],
    kps: list[Points],
    clusters: list[Index],
    pts: Points,
    col: Colors,
    plane: Plane,
    models: Sequence[ObjectModel],
    stats: Sequence[SetStats],
    cfg: PerceptionConfig,
    table_colors: ColorTable,
    clock: _Clock,
) -> tuple[list[Detection], list[Points]]:
    """Touching objects make one cluster that no model explains. Split it, in turn, at its
    concave creases, by colour, and into spheres; recognise the parts; what no model explains
    is joined again and handed to the next way of splitting."""
    out: list[Detection] = []
    out_kps: list[Points] = []

    def recognise(idx: Index) -> Detection:
        clusters.append(idx)
        d, k = _recognise(
            len(clusters) - 1,
            pts[idx],
            col[idx],
            plane,
            models,
            stats,
            cfg,
            table_colors,
            clock,
        )
        if d.label is None:
            clusters.pop()
        return replace(d, keypoints=k)

    def regroup(rest: Index, found: list[Detection]) -> list[Index]:
        """Cluster ``rest`` again and recognise each part: those recognised go to ``found``,
        the others are returned."""
        left = []
        for c in euclidean_clusters(pts[rest], cfg.front.cluster_tolerance, cfg.front.min_cluster):
            d = recognise(rest[c])
            if d.label is None:
                left.append(rest[c])
            else:
                found.append(d)
        return left

    def by_crease(idx: Index) -> list[Index]:
        normals = estimate_normals(pts[idx], cfg.features.normal_radius)
        parts = convex_segments(
            pts[idx],
            normals,
            cfg.front.cluster_tolerance,
            cfg.concavity,
            cfg.front.min_cluster // 2,
        )
        return [idx[p] for p in parts]

    def by_colour(idx: Index) -> list[Index]:
        labels = color_split(col[idx])
        if labels is None:
            return []
        parts = []
        for side in (0, 1):
            sel = idx[labels == side]
            parts += [
                sel[c]
                for c in euclidean_clusters(
                    pts[sel], cfg.front.cluster_tolerance, cfg.front.min_cluster // 2
                )
            ]
        return parts

    def by_sphere(idx: Index) -> list[Index]:
        parts = [idx[p] for p in sphere_segments(pts[idx], min_inliers=cfg.front.min_cluster // 2)]
        taken = np.concatenate(parts) if parts else np.zeros(0, np.int64)
        rest = np.setdiff1d(idx, taken)
        return parts + [
            rest[c]
            for c in euclidean_clusters(
                pts[rest], cfg.front.cluster_tolerance, cfg.front.min_cluster // 2
            )
        ]

    for det, kp in zip(raw, kps, strict=True):
        idx = clusters[det.clusters[0]]
        if det.label is not None or len(idx) < 2 * cfg.front.min_cluster:
            out.append(det)
            out_kps.append(kp)
            continue
        pending = [idx]
        found: list[Detection] = []
        for split in (by_crease, by_colour, by_sphere):
            still: list[Index] = []
            for group in pending:
                parts = split(group)
                if len(parts) >= 2:  # a pear's bulb and top are still one pear
                    parts = merge_stacked(pts, parts, plane_basis(plane))
                if len(parts) < 2:
                    still.append(group)
                    continue
                leftover = []
                for part in parts:
                    d = recognise(part)
                    if d.label is None:
                        leftover.append(part)
                    else:
                        found.append(d)
                if leftover:
                    still += regroup(np.concatenate(leftover), found)
            pending = still
        if found:  # what the objects found explain is theirs: the rest may be one more object
            still = []
            for group in pending:
                taken = np.zeros(len(group), dtype=bool)
                for d in found:
                    taken |= _covers(d, pts[group], cfg)
                still += regroup(group[~taken], found)
            pending = still
        clock.lap("split")
        # All or nothing: touching objects are explained entirely by known models; a cluster
        # with a sizeable unexplained part is something unknown, and pieces of it that happen
        # to fit a model are not objects. A part may belong to an object recognised in
        # another cluster (a pear's bulb cut from its top): that object explains it.
        known = [d for d in raw if d.label is not None] + found
        unexplained = [
            g
            for g in pending
            if len(g) >= cfg.front.min_cluster
            and not any(_explains_part(d, pts[g], cfg) for d in known)
        ]
        if found and not unexplained:
            out += found
            out_kps += [d.keypoints for d in found]
        else:
            out.append(det)
            out_kps.append(kp)
    return out, out_kps


def _extents(pts: Points, plane: Plane) -> tuple[Extent, Extent | None]:
    box = extent_on_table(pts, plane)
    try:
        sph: Extent | None = sphere_extent(pts, plane, box)
    except PerceptionError:
        sph = None
    return box, sph


def _recognise(
    ci: int,
    pts: Points,
    col: Colors,
    plane: Plane,
    models: Sequence[ObjectModel],
    stats: Sequence[SetStats],
    cfg: PerceptionConfig,
    table_colors: ColorTable,
    clock: _Clock,
    partial: Callable[[], bool] = lambda: False,
    sees_through: Callable[[Points], float] | None = None,
) -> tuple[Detection, Points]:
    """Recognise one cluster. ``partial()``: whether part of it may be hidden, asked only when
    it matters; if so, a measured size below a model's band does not rule the model out (among
    the candidates it still counts) and an elongated model is also posed with either end at the
    visible end. ``sees_through``: the free-space violation of posed model points, to choose
    among those poses."""
    color = cluster_color(col, table_colors)
    median = median_color(col)
    box, sph = _extents(pts[:: max(1, len(pts) // 3000)], plane)
    clock.lap("color_size")
    feats = describe(pts, col, cfg.features.for_size(box.size))
    clock.lap("features")
    rejected = Detection((ci,), None, "unknown", color, box.size, box.center)
    if len(feats.descriptors) < 3:
        return rejected, feats.points[feats.keypoints]
    scene_stats = set_stats(feats.descriptors)
    ranked = []
    median_lab = lab(median)
    for mi, m in enumerate(models):
        ext = sph if (m.shape == "sphere" and sph is not None) else box
        de, cname = color_match(m, median, color, median_lab)
        size = ext.size * m.size_scale
        if plausible(m, de, size, cfg.verify) or (
            plausible(m, de, size, cfg.verify, True) and partial()
        ):
            ranked.append((set_distance(scene_stats, stats[mi]), mi, ext, de, cname))  # eq. 6
    ranked.sort(key=lambda r: r[0])
    clock.lap("match")
    if not ranked:
        return rejected, feats.points[feats.keypoints]
    # eq. 6 shortlists the models; verification picks the one that explains the cluster best
    shortlist = [r for r in ranked if r[0] <= cfg.verify.shortlist * ranked[0][0]]
    w_color, w_size, _ = cfg.verify.weights

    def cheap(r: tuple[float, int, Extent, float, str]) -> float:
        # the measured size only hints (part of an object may be hidden): the pose decides
        m = models[r[1]]
        size_hint = cfg.verify.w_cheap_size * size_outside(m, r[2].size * m.size_scale)
        return w_color * r[3] + w_size * size_hint

    shortlist.sort(key=cheap)
    # pose only the models whose colour and size are near the best's
    shortlist = [r for r in shortlist if cheap(r) <= cheap(shortlist[0]) + cfg.verify.gate]
    sub = pts[:: max(1, len(pts) // 250)]
    kept: list[tuple[float, Hypothesis, Extent, str]] = []
    for dist, mi, ext, de, cname in shortlist[: cfg.candidates]:
        m = models[mi]
        h = _hypothesis(
            ci, m, dist, ext, feats, sub, cfg, partial=partial, sees_through=sees_through
        )
        if h is not None and accept(h, cfg.verify):
            size = _instance_size(h, ext, cfg)
            kept.append((score(h, de, size, box.height, cfg.verify), h, ext, cname))
    clock.lap("pose")
    if not kept:
        return rejected, feats.points[feats.keypoints]
    _, h, ext, cname = min(kept, key=lambda k: k[0])
    refine = h.model.shape != "sphere" and h.model.size < cfg.features.large
    if refine and not h.from_descriptors:  # the chosen one: its descriptor pose (eqs. 9-10)
        better = _hypothesis(
            ci,
            h.model,
            h.distance,
            ext,
            feats,
            sub,
            cfg,
            force_descriptors=True,
        )
        if better is not None and accept(better, cfg.verify) and better.rmse < h.rmse:
            h = better
    m = h.model
    size, centre = _calibrated(ext, m)
    if cfg.size_from_model:  # the posed, scaled model: its whole extent, its own origin
        size = _instance_size(h, ext, cfg)
        assert h.pose is not None
        if m.shape != "sphere" and cfg.center_from_model:
            centre = (float(h.pose.t[0]), float(h.pose.t[1]), float(h.pose.t[2]))
    det = Detection(
        (ci,),
        m.label,
        m.shape,
        cname if m.rgb else color,
        size,
        centre,
        h.distance,
        h.fitness,
        h.rmse,
        h.pose,
        m,
        scale=h.scale,
    )
    clock.lap("pose")  # the chosen one's descriptor pose
    return det, feats.points[feats.keypoints]


def _hypothesis(
    ci: int,
    m: ObjectModel,
    dist: float,
    ext: Extent,
    feats: Features,
    sub: Points,
    cfg: PerceptionConfig,
    force_descriptors: bool = False,
    partial: Callable[[], bool] = lambda: False,
    sees_through: Callable[[Points], float] | None = None,
) -> Hypothesis | None:
    """Pose the model on the cluster (footprint and descriptor hypotheses, ICP-refined)."""
    inits = [Pose(r, t) for r, t in standing_poses(ext)]  # hypotheses from the footprint
    if m.shape == "sphere":
        inits = inits[:1]  # a round thing: its yaw does not change the fit
    tree = m.grid
    hidden = m.size - ext.length  # how much of an elongated object the camera may not see
    elongated = m.shape != "sphere" and hidden > cfg.pose_threshold
    if elongated and sees_through is not None and partial():
        return _hidden_end(ci, m, dist, ext, sub, cfg, inits, hidden, sees_through)
    trials = _trials(m, sub, inits, cfg)
    used = force_descriptors or max(t[0][0] for t in trials) < cfg.good_start
    if force_descriptors:
        trials = []
    if used:
        # ... and, when the footprint does not place it, from descriptor correspondences
        i, j, _ = nearest_descriptors(feats.descriptors, m.descriptors)
        if len(i) >= 3:  # RANSAC over the correspondences, Arun's fit (eqs. 9-10)
            scene_kp = feats.points[feats.keypoints[i]]
            try:
                p0 = ransac_pose(m.keypoints[j], scene_kp, cfg.pose_threshold)[0]
                trials += _trials(m, sub, [p0], cfg)
            except PerceptionError:
                pass
    if not trials:
        return None
    pose, scale, fit, rmse = scaled_icp(m.cloud, sub, _best(trials), cfg.pose_threshold, 10, tree)
    return Hypothesis((ci,), m, pose, dist, fit, rmse, scale, used)


Trial = tuple[tuple[float, float], Pose]  # ((fitness, rmse), start pose)


def _trials(
    m: ObjectModel, sub: Points, poses: Sequence[Pose], cfg: PerceptionConfig
) -> list[Trial]:
    """Start poses with how well the model, posed there, explains the cluster's points."""
    return [(residual(m.grid, sub, p, 2 * cfg.pose_threshold), p) for p in poses]


def _best(trials: Sequence[Trial]) -> Pose:
    """The start that explains most of the cluster, then fits it closest."""
    return max(trials, key=lambda tr: (tr[0][0], -tr[0][1]))[1]


def _hidden_end(
    ci: int,
    m: ObjectModel,
    dist: float,
    ext: Extent,
    sub: Points,
    cfg: PerceptionConfig,
    inits: list[Pose],
    hidden: float,
    sees_through: Callable[[Points], float],
) -> Hypothesis | None:
    """A partly hidden elongated object: its visible part may be either end of it, so the model
    is also posed shifted by the hidden length either way along the footprint; of the ICP-refined
    poses the one the camera does not see through (free space), then the best fit, is kept."""
    axis = np.array(ext.axis)
    starts = []
    for shift in (0.0, hidden / 2, -hidden / 2):
        moved = [Pose(p.R, p.t + shift * axis) for p in inits]
        starts.append(_best(_trials(m, sub, moved, cfg)))
    best: tuple[tuple[bool, float, float], Hypothesis] | None = None
    for start in starts:
        pose, scale, fit, rmse = scaled_icp(m.cloud, sub, start, cfg.pose_threshold, 10, m.grid)
        clear = sees_through(pose.apply(m.cloud * scale)) <= cfg.max_free_space
        key = (clear, fit, -rmse)
        if best is None or key > best[0]:
            best = (key, Hypothesis((ci,), m, pose, dist, fit, rmse, scale, False))
    return None if best is None else best[1]


def _instance_size(h: Hypothesis, ext: Extent, cfg: PerceptionConfig) -> float:
    """The object's size: a round one's from its sphere fit (calibrated on the model's views),
    any other from the scaled model fitted to it."""
    if h.model.shape == "sphere" or not cfg.size_from_model:
        return ext.size * h.model.size_scale
    return h.size


def _free_space(
    det: Detection, sees_through: Callable[[Points], float], cfg: PerceptionConfig
) -> Detection:
    if det.label is None or det.pose is None or det.model is None:
        return det
    if sees_through(det.pose.apply(det.model.cloud * det.scale)) <= cfg.max_free_space:
        return det
    return replace(det, label=None)


def _explains(d: Detection, points: Points, cfg: PerceptionConfig) -> tuple[float, float]:
    """How well a detection's posed model explains ``points``: (fitness, -rmse)."""
    assert d.model is not None and d.pose is not None
    fit, rmse = residual(d.model.grid, points, d.pose, 2 * cfg.pose_threshold, d.scale)
    return fit, -rmse


def _covers(d: Detection, points: Points, cfg: PerceptionConfig) -> npt.NDArray[np.bool_]:
    """Mask of the points a detection's posed model covers."""
    assert d.model is not None and d.pose is not None
    return covered(d.model.grid, points, d.pose, 2 * cfg.pose_threshold, d.scale)


def _explains_part(d: Detection, points: Points, cfg: PerceptionConfig) -> bool:
    """Whether a detection's posed model covers these points (they are part of it)."""
    if d.model is None or d.pose is None:
        return False
    sub = points[:: max(1, len(points) // 200)]
    return _explains(d, sub, cfg)[0] >= cfg.verify.min_fitness


def _width(d: Detection) -> float:
    """The narrower side of a detection's footprint: its posed model's, scaled."""
    return d.size if d.model is None else d.model.width * d.scale


def _one_per_place(
    detections: Sequence[Detection],
    clusters: Sequence[Index],
    pts: Points,
    plane: Plane,
    cfg: PerceptionConfig,
) -> list[Detection]:
    """Two accepted objects in one place (a pear's bulb taken for an apple below the pear):
    the one whose posed model explains more of both clusters' points stays and takes the
    other's clusters; the other is rejected."""
    out = list(detections)
    live = [
        k
        for k, d in enumerate(out)
        if d.label is not None
        and d.pose is not None
        and d.model is not None
        and d.size < cfg.features.large  # what lies in a basket shares its footprint
    ]
    widths = [_width(out[k]) for k in live]
    pairs = same_place([out[k].center for k in live], widths, plane.normal)
    for a, b in pairs:
        i, j = live[a], live[b]
        if out[i].label is None or out[j].label is None:
            continue  # already resolved against another
        both = np.concatenate([clusters[c] for k in (i, j) for c in out[k].clusters])
        sub = pts[both[:: max(1, len(both) // 400)]]
        better = _explains(out[i], sub, cfg) >= _explains(out[j], sub, cfg)
        keep, drop = (i, j) if better else (j, i)
        out[keep] = replace(out[keep], clusters=out[keep].clusters + out[drop].clusters)
        out[drop] = replace(out[drop], label=None)
    return out


def _calibrated(ext: Extent, m: ObjectModel) -> tuple[float, tuple[float, float, float]]:
    """Size and centre corrected by the model's calibration (measured against its views)."""
    c = np.array(ext.center) + m.height_offset * np.array(ext.normal)
    return ext.size * m.size_scale, (float(c[0]), float(c[1]), float(c[2]))


def _merge(
    raw: Sequence[Detection],
    clusters: Sequence[Index],
    pts: Points,
    col: Colors,
    plane: Plane,
    models: Sequence[ObjectModel],
    table_colors: ColorTable,
    cfg: PerceptionConfig,
) -> list[Detection]:
    """Clusters of one object (same label, overlapping, and one of their posed models explains
    them all) become one detection."""
    accepted = [d for d in raw if d.label is not None]
    out = [d for d in raw if d.label is None]
    groups = merge_groups(
        [str(d.label) for d in accepted],
        [np.array(d.center) for d in accepted],
        [d.size for d in accepted],
    )
    for g in groups:
        if len(g) == 1:
            out.append(accepted[g[0]])
            continue
        members = [accepted[k] for k in g]
        idx = np.concatenate([clusters[c] for d in members for c in d.clusters])
        if not any(_explains_part(d, pts[idx], cfg) for d in members):
            out += members  # two of a kind side by side, not one object in pieces
            continue
        best = min(members, key=lambda d: d.distance)
        box, sph = _extents(pts[idx], plane)
        ext = sph if (best.shape == "sphere" and sph is not None) else box
        assert best.model is not None
        size, centre = _calibrated(ext, best.model)
        out.append(
            Detection(
                tuple(c for d in members for c in d.clusters),
                best.label,
                best.shape,
                color_match(best.model, median_color(col[idx]), best.color)[1],
                size,
                centre,
                best.distance,
                best.fitness,
                best.rmse,
                best.pose,
                best.model,
            )
        )
    return out
