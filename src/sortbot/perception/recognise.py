"""Recognition of one cluster: colour and size from its points, its CSHOT set, the eq. 6
ranking of the plausible models, pose hypotheses (eqs. 9-11) and verification."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Colors, Points
from sortbot.perception.color import median_color
from sortbot.perception.context import Context, never
from sortbot.perception.errors import PerceptionError, given
from sortbot.perception.features import Features, describe
from sortbot.perception.geometry import Extent, extent_on_table, sphere_extent, standing_poses
from sortbot.perception.matching import SetStats, nearest_descriptors, set_stats
from sortbot.perception.models import ObjectModel
from sortbot.perception.modeltable import model_table
from sortbot.perception.plane import Plane
from sortbot.perception.pose import Pose, best_start, ransac_pose, scaled_icp
from sortbot.perception.records import Candidate, Detection, Verified
from sortbot.perception.support import resting_sphere
from sortbot.perception.verify import (
    Hypothesis,
    VerifyParams,
    accept,
    lab,
    score,
    size_outside,
    unusual,
)


def extents(pts: Points, plane: Plane) -> tuple[Extent, Extent | None]:
    """The cluster's footprint box and, when it is round enough to fit one, its sphere (resting
    on the plane when its lower half is hidden: ``support.resting_sphere``)."""
    box = extent_on_table(pts, plane)
    try:
        sph: Extent | None = resting_sphere(pts, plane, sphere_extent(pts, plane, box))
    except PerceptionError:
        sph = None
    return box, sph


def calibrated(ext: Extent, m: ObjectModel) -> tuple[float, tuple[float, float, float]]:
    """Size and centre corrected by the model's calibration (measured against its views)."""
    c = np.array(ext.center) + m.height_offset * np.array(ext.normal)
    return ext.size * m.size_scale, (float(c[0]), float(c[1]), float(c[2]))


def recognise(
    ci: int,
    pts: Points,
    col: Colors,
    ctx: Context,
    partial: Callable[[], bool] = never,
) -> Detection:
    """Recognise one cluster (index ``ci``). ``partial()``: whether part of it may be hidden,
    asked only when it matters; if so, a measured size below a model's band does not rule the
    model out (among the candidates it still counts) and an elongated model is also posed with
    either end at the visible end, choosing among those poses by free space. The detection
    carries the keypoints its descriptors were computed at."""
    cfg, clock = ctx.config, ctx.clock
    median = median_color(col)
    color = ctx.color_table.name_of(median)  # cluster_color, from the median at hand
    box, sph = extents(pts[:: max(1, len(pts) // 3000)], ctx.plane)
    clock.lap("color_size")
    feats = describe(pts, col, cfg.features.for_size(box.size))
    clock.lap("features")
    rejected = Detection(
        (ci,), None, "unknown", color, box.size, box.center, keypoints=feats.points[feats.keypoints]
    )
    if len(feats.descriptors) < 3:
        return rejected
    ranked = _candidates(feats, box, sph, median, color, ctx, partial)
    clock.lap("match")
    if not ranked:
        return rejected
    sub = pts[:: max(1, len(pts) // 250)]
    cut = partial() and ctx.cut_by_border(pts)  # its top may be out of view too
    kept: list[Verified] = []
    seeds: dict[int, Pose | None] = {}  # each model's descriptor start, found once
    forced: dict[int, Hypothesis | None] = {}  # and the pose refined from it, once

    def from_descriptors(posing: Posing) -> Hypothesis | None:
        # a model's is asked when its pose fits loosely and again when it is the chosen one
        if id(posing.model) not in forced:
            forced[id(posing.model)] = _hypothesis(
                posing, feats, force_descriptors=True, seeds=seeds
            )
        return forced[id(posing.model)]

    for c in _first_posed(_shortlist(ranked, ctx, cut), partial, cfg.features.large)[
        : cfg.candidates
    ]:
        posing = _posing(ci, c.model, c.distance, c.extent, sub, ctx, cut, partial())
        h = _hypothesis(posing, feats, partial=partial, seeds=seeds)
        if (
            h is not None
            and not h.from_descriptors
            and h.fitness >= cfg.verify.min_fitness
            and not accept(h, cfg.verify)
        ):  # it explains the cluster but not closely: the footprint's start may be a local
            # minimum (a mango at an angle, 2.4 mm); the descriptor start may not be
            again = from_descriptors(posing)
            if again is not None and again.rmse < h.rmse and _clear(again, ctx):
                h = again
        if h is not None and accept(h, cfg.verify):
            size = instance_size(h, c.extent, ctx)
            expect = expected_height(h, size, ctx)
            kept.append(
                Verified(
                    score(h, c.delta_e, size, box.height, cfg.verify, expect, cut),
                    h,
                    c.extent,
                    c.color_name,
                    unusual(h, size, cfg.verify, partial()),
                )
            )
    clock.lap("pose")
    if not kept:
        return rejected
    best = _chosen(kept, partial(), cfg.verify)
    h, ext = best.hypothesis, best.extent
    refine = h.model.shape != "sphere" and h.model.size < cfg.features.large
    if refine and not h.from_descriptors:  # the chosen one: its descriptor pose (eqs. 9-10)
        posing = _posing(ci, h.model, h.distance, ext, sub, ctx, cut, partial())
        better = from_descriptors(posing)
        if (
            better is not None
            and accept(better, cfg.verify)
            and better.rmse < h.rmse
            and _clear(better, ctx)  # never a pose the camera sees through for a closer fit
        ):
            h = better
    m = h.model
    size, centre = calibrated(ext, m)
    if cfg.size_from_model:  # the posed, scaled model: its whole extent, its own origin
        size = instance_size(h, ext, ctx)
        pose = given(h.pose, "a hypothesis's pose")
        if m.shape != "sphere" and cfg.center_from_model:
            centre = (float(pose.t[0]), float(pose.t[1]), float(pose.t[2]))
    det = Detection(
        (ci,),
        m.label,
        m.shape,
        best.color_name if m.rgb else color,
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
    return replace(det, keypoints=rejected.keypoints)


def _chosen(
    kept: Sequence[Verified], in_part: bool = False, vp: VerifyParams | None = None
) -> Verified:
    """Of verified hypotheses, each class's best by score (a class's sizes are alike to it),
    then of those the one whose score with its size's ``unusual``ness is lowest: a size
    beyond those its class usually comes in is believed when no other class explains the
    cluster as closely at a size it comes in. Of a cluster seen whole, within a class the
    size in view is pinned: a model scaled more than ``vp.own_band_slack`` beyond its own
    band counts the rest of the way (a 4.2 cm egg fitted by the 5.2 cm model shrunk to 4.6,
    9 % below its band, is less an egg of that size than the 4.3 cm model fitted at 4.5: a
    model's views are of its own size, and the scaled ICP stops short of the size it is
    drawn to). Of a cluster seen only in part (``in_part``) the view does not pin the size, so
    within a class its ``unusual``ness counts: a banana half hidden behind a can is not a
    small one that fits the half in view, when one of its usual size, its hidden end behind
    the can, explains it as closely. The first of equals."""
    vp = vp or VerifyParams()

    def rank(k: Verified) -> float:
        if in_part:
            return k.score + k.unusual
        h = k.hypothesis
        beyond = max(0.0, _off_band(h.model, h.size) - vp.own_band_slack)
        return k.score + vp.weights[1] * 100.0 * beyond

    best: dict[str, Verified] = {}
    for k in kept:
        label = k.hypothesis.model.label
        if label not in best or rank(k) < rank(best[label]):
            best[label] = k
    return min(best.values(), key=lambda k: k.score + k.unusual)


def _candidates(
    feats: Features,
    box: Extent,
    sph: Extent | None,
    median: npt.NDArray[np.uint8],
    color: str,
    ctx: Context,
    partial: Callable[[], bool],
) -> list[Candidate]:
    """The models whose colour and size band fit the cluster, nearest by eq. 6 first."""
    scene_stats = set_stats(feats.descriptors)
    cl, ca, cb = lab(median).reshape(-1)[:3].tolist()
    vp = ctx.config.verify
    table = model_table(ctx.models)  # every model's colour and size at once (verify.plausible)
    de, which = table.color_matches((float(cl), float(ca), float(cb)), color)
    sizes = np.where(table.sphere, box.size if sph is None else sph.size, box.size) * table.scale
    colored = ~(de > vp.max_color_de) if vp.check_color else np.ones(len(de), dtype=np.bool_)
    tolerance = 100.0 * vp.size_tolerance
    sure = colored & (table.size_outside(sizes) <= tolerance)
    maybe = colored & ~sure & (table.size_outside(sizes, True) <= tolerance)
    if maybe.any() and partial():  # a size below the band, of a cluster part of which is hidden
        sure |= maybe
    ranked = []
    plain = set(table.plain)
    chosen = np.flatnonzero(sure).tolist()
    # a model's eq. 7 statistics are computed the first time a cluster may be it
    distances = set_distances(scene_stats, [table.models[i].stats() for i in chosen])
    for i, distance in zip(chosen, distances, strict=True):
        m = table.models[i]
        ext = sph if (m.shape == "sphere" and sph is not None) else box
        cname = color if i in plain else m.colors[int(which[i])]
        ranked.append(Candidate(distance, m, ext, float(de[i]), cname))
    ranked.sort(key=lambda c: c.distance)
    return _bands_posed(ranked, partial, vp)


def set_distances(a: SetStats, others: Sequence[SetStats]) -> list[float]:
    """Eq. 6's D(A, B) to each set of ``others`` at once, each the number
    :func:`~sortbot.perception.matching.set_distance` gives (a row's sum is summed as one
    array's: the same additions in the same order), without a pair of numpy calls per model.

    >>> from sortbot.perception.matching import set_distance
    >>> a = SetStats(np.array([1.0, 2.0]), np.array([0.5, 0.5]), 3)
    >>> b = SetStats(np.array([0.0, 4.0]), np.array([0.5, 1.5]), 2)
    >>> set_distances(a, [b, a]) == [set_distance(a, b), 0.0]
    True
    """
    if not others:
        return []
    centroids = np.stack([np.asarray(o.centroid, dtype=np.float64) for o in others])
    stds = np.stack([np.asarray(o.std, dtype=np.float64) for o in others])
    centroids -= np.asarray(a.centroid, dtype=np.float64)
    stds -= np.asarray(a.std, dtype=np.float64)
    d = np.abs(centroids, out=centroids).sum(axis=1) + np.abs(stds, out=stds).sum(axis=1)
    out: list[float] = d.tolist()
    return out


def _bands_posed(
    ranked: Sequence[Candidate], partial: Callable[[], bool], vp: VerifyParams
) -> list[Candidate]:
    """Of each class's candidate models (its size bands: models.py), the ``vp.bands_posed``
    whose bands lie nearest the measured size, in eq. 6's order: a class modelled at five
    sizes does not fill the models posed per cluster. Of a cluster seen only in part
    (``partial``) the size in view is a lower bound: every band reaching up to it (within
    ``vp.lower_bound_slack``; else the largest) may be it, never a smaller one its visible
    part would fit (a big banana in a basket as a small one)."""
    by_label: dict[str, list[Candidate]] = {}
    for c in ranked:
        by_label.setdefault(c.model.label, []).append(c)
    if all(len(cs) <= 1 for cs in by_label.values()):
        return list(ranked)
    keep: set[int] = set()
    for cs in by_label.values():
        if len(cs) > 1 and partial():  # every band it may be, none it cannot
            largest = max(cs, key=lambda c: c.model.sizes[1])
            keep.update(id(c) for c in cs if _reaches(c, vp.lower_bound_slack))
            keep.add(id(largest))
            continue
        near = sorted(cs, key=lambda c: _off_band(c.model, c.extent.size * c.model.size_scale))
        keep.update(id(c) for c in near[: vp.bands_posed])
    return [c for c in ranked if id(c) in keep]


def _first_posed(
    short: Sequence[Candidate], partial: Callable[[], bool], large: float
) -> list[Candidate]:
    """The shortlist in the order its models are posed: of a cluster seen only in part, a
    container's models (``large``) at the sizes it usually comes in before its bands above
    them (``_chosen`` believes a size beyond them only when it explains the cluster better by
    its ``unusual``ness). A container is modelled at four narrow bands above its own
    (bands.py), every band reaching up to the part in view may be it, and in eq. 6's order
    they left a box the image border cuts with its own band unposed."""
    if not partial():
        return list(short)
    late = [c for c in short if c.model.size >= large and not c.model.usual]
    return [c for c in short if c not in late] + late


def _off_band(m: ObjectModel, size: float) -> float:
    """How far (relative) a size lies outside the model's own band (0: inside it)."""
    lo, hi = m.sizes
    return max(0.0, lo - size, size - hi) / size


def _reaches(c: Candidate, slack: float) -> bool:
    """Whether the candidate's band reaches up to the cluster's measured size."""
    return c.extent.size * c.model.size_scale <= c.model.sizes[1] * (1.0 + slack)


def _shortlist(ranked: Sequence[Candidate], ctx: Context, cut: bool = False) -> list[Candidate]:
    """eq. 6 shortlists the models; of those, the ones whose colour and size are near the
    best's are posed (verification then picks the one that explains the cluster best), in
    the order of colour and size, or, of an object the image border ``cut``s, in eq. 6's.
    A model at a size its class usually comes in (``ObjectModel.usual``) is shortlisted
    against the nearest such model: one at a size beyond them nearer still (a 4.3 cm apple
    nearer the top of a pear than the pear) does not push it out."""
    vp = ctx.config.verify
    usual = [c.distance for c in ranked if c.model.usual]
    near = {True: min(usual, default=ranked[0].distance), False: ranked[0].distance}
    short = [c for c in ranked if c.distance <= vp.shortlist * near[c.model.usual]]
    w_color, w_size, _ = vp.weights

    def cheap(c: Candidate) -> float:
        # the measured size only hints (part of an object may be hidden): the pose decides;
        # of a cut one only a size above the band counts (a banana's end is a banana)
        size = c.extent.size * c.model.size_scale
        size_hint = vp.w_cheap_size * size_outside(c.model, size, cut)
        return w_color * c.delta_e + w_size * size_hint

    short.sort(key=cheap)
    gated = [c for c in short if cheap(c) <= cheap(short[0]) + vp.gate]
    if cut:  # the size of a part says little: of the models its colour admits, shape first
        gated.sort(key=lambda c: c.distance)
    return gated


@dataclass(frozen=True, eq=False)
class Posing:
    """One model being posed on one cluster: what every pose hypothesis of it shares."""

    cluster: int  # the cluster's index in the frame
    model: ObjectModel
    distance: float  # eq. 6, carried into the hypothesis
    extent: Extent  # the cluster's measured extent the model is compared with
    sub: Points  # the cluster's points the fits are measured on (a subsample)
    ctx: Context
    #: How far the fitted scale may go from the model's (relative): of an object the image
    #: border cuts, only within the model's size band (the part in view does not pin the
    #: size: the scaled ICP shrank a banana whose end was in view to fit it)
    max_scale: float = 0.2
    #: The scale the scaled ICP starts from (``_posing``): of a container seen whole its
    #: measured size over the model's (from 1 its ten steps stopped short of a 0.22 m tray's
    #: 0.83: the 0.27 m model came out 0.256 and fitted a fifth of the tray loosely); else 1.
    scale: float = 1.0

    def best(self, poses: Sequence[Pose]) -> Trial:
        """Of start poses, the one that explains most of the cluster's points, then fits
        them closest (the first such), with how well it does: one kernel call for all."""
        reach = 2 * self.ctx.config.pose_threshold
        k, fitness, rmse = best_start(self.model.grid, self.sub, list(poses), reach)
        return Trial(fitness, rmse, poses[k])

    def refine(self, start: Pose, from_descriptors: bool = False) -> Hypothesis:
        """The scaled ICP (Umeyama) fit from ``start``, as a hypothesis."""
        m, ctx = self.model, self.ctx
        pose, scale, fit, rmse = scaled_icp(
            m.cloud,
            self.sub,
            start,
            ctx.config.pose_threshold,
            10,
            m.grid,
            max_scale=self.max_scale,
            floor=ctx.plane,
            scale=self.scale,
        )
        return Hypothesis(
            (self.cluster,), m, pose, self.distance, fit, rmse, scale, from_descriptors
        )


def _posing(
    ci: int,
    m: ObjectModel,
    distance: float,
    ext: Extent,
    sub: Points,
    ctx: Context,
    cut: bool,
    partial: bool,
) -> Posing:
    """``m`` posed on cluster ``ci``: of one the border ``cut``s scaled within its band only;
    a container's (a model as large as ``features.large``) on one seen whole (not
    ``partial``) from its measured size: a scale 15 % off moves its walls 2-3 cm, beyond
    what the ICP's correspondences reach (``pose_threshold``), where a loose object's few
    millimetres are within it (and its measured size is less sure: the tip of a carrot
    lying flat is under the table's band)."""
    whole_container = not partial and m.size >= ctx.config.features.large
    scale = calibrated(ext, m)[0] / m.size if whole_container else 1.0
    return Posing(ci, m, distance, ext, sub, ctx, _band(m) if cut else 0.2, scale)


def _band(m: ObjectModel) -> float:
    """The relative scale either way that keeps an instance of ``m`` inside its size band."""
    lo, hi = m.sizes
    return max(hi - m.size, m.size - lo) / m.size


@dataclass(frozen=True)
class Trial:
    """A start pose and how well the model, posed there, explains the cluster's points."""

    fitness: float  # of the points within reach of the posed model
    rmse: float
    start: Pose

    @property
    def rank(self) -> tuple[float, float]:
        """Most explained first, then closest."""
        return (self.fitness, -self.rmse)


def _hypothesis(
    posing: Posing,
    feats: Features,
    force_descriptors: bool = False,
    partial: Callable[[], bool] = never,
    seeds: dict[int, Pose | None] | None = None,
) -> Hypothesis | None:
    """Pose the model on the cluster (footprint and descriptor hypotheses, ICP-refined).
    ``seeds``: the descriptor starts (:func:`_descriptor_start`) already found for this
    cluster, by model (filled in)."""
    m, ext, ctx = posing.model, posing.extent, posing.ctx
    cfg = ctx.config
    inits = [Pose(r, t) for r, t in standing_poses(ext)]  # hypotheses from the footprint
    if m.shape == "sphere":
        inits = inits[:1]  # a round thing: its yaw does not change the fit
    lying = [] if m.shape == "sphere" else resting_poses(ext, m)  # in each of its other rests
    # how much of the model's footprint, along and across, the camera may not see
    hidden = (m.size - ext.length, m.width - ext.width)
    elongated = m.shape != "sphere" and max(hidden) > cfg.pose_threshold
    if elongated and ctx.view is not None and partial():
        return _hidden_end(posing, inits, hidden)
    best: Trial | None = None
    used = force_descriptors  # forced: the footprint starts are not wanted, nor scored
    if not force_descriptors:
        best = posing.best(inits)
        rested = [posing.best(lying[k : k + 4]) for k in range(0, len(lying), 4)]
        if rested:  # upright or lying: each way's best start refined, the one that fits kept
            return _either_way(posing, [best, *rested])
        used = best.fitness < cfg.good_start
    if used:
        # ... and, when the footprint does not place it, from descriptor correspondences
        memo = {} if seeds is None else seeds
        if id(m) not in memo:
            memo[id(m)] = _descriptor_start(feats, m, cfg.pose_threshold)
        p0 = memo[id(m)]
        if p0 is not None:
            seeded = posing.best([p0])
            if best is None or seeded.rank > best.rank:  # ties: the footprint's, scored first
                best = seeded
    if best is None:
        return None
    return posing.refine(best.start, used)


def _descriptor_start(feats: Features, m: ObjectModel, threshold: float) -> Pose | None:
    """The model's pose from its descriptor correspondences with the cluster's: RANSAC over
    them, Arun's fit (eqs. 9-10); None when there are too few or no consistent pose."""
    i, j, _ = nearest_descriptors(
        feats.descriptors, m.supported, norms2=m.norms2, columns=m.support
    )
    if len(i) < 3:
        return None
    scene_kp = feats.points[feats.keypoints[i]]
    try:
        return ransac_pose(m.keypoints[j], scene_kp, threshold)[0]
    except PerceptionError:
        return None


def resting_poses(ext: Extent, m: ObjectModel) -> list[Pose]:
    """Pose hypotheses of the model lying in each of its rests (``ObjectModel.rests``) on the
    cluster's footprint: the rested footprint's long side along the cluster's, each of the four
    quarter turns, the origin where the rest puts it above the table."""
    n, a = np.array(ext.normal), np.array(ext.axis)
    table = np.stack([a, np.cross(n, a), n], axis=1)  # table frame -> cloud frame
    base = np.array(ext.center) - n * ext.height / 2  # the footprint's centre, on the table
    out = []
    for rest in m.rests:
        ox, oy, oz = rest.origin
        for k in range(4):
            c, s = _QUARTER[k]
            turn = table @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
            out.append(Pose(turn @ rest.rotation, base + turn @ np.array([ox, oy, oz])))
    return out


_QUARTER = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))  # cos, sin of k quarter turns


def expected_height(h: Hypothesis, size: float, ctx: Context) -> float:
    """The height above the table the model, posed as ``h`` and of ``size``, would show: its
    upright height, or that of the rest the pose is nearest (0: unknown)."""
    m = h.model
    rest = None if h.pose is None else m.rest_of(h.pose.R, ctx.plane.normal)
    height = m.height if rest is None else rest.height
    return height * size / m.size


def _either_way(posing: Posing, firsts: Sequence[Trial]) -> Hypothesis | None:
    """Of the model standing and lying in each of its rests (the best of a group of start
    poses each, ``Posing.best``), the ICP-refined best start of each way that explains about as much of the cluster as the best
    way does; kept: the one the camera does not see through, explaining the cluster, nearest
    in residual and in the height it shows above the table (an egg on its side or flat)."""
    ctx, ext = posing.ctx, posing.extent
    cfg = ctx.config
    top = max(f.fitness for f in firsts)
    options: list[Ranked] = []
    for first in firsts:
        if first.fitness < top - 0.15:
            continue
        h = posing.refine(first.start)
        expect = expected_height(h, h.size, ctx)
        off = 100.0 * abs(ext.height - expect) / expect if expect > 0 else 0.0
        key = (accept(h, cfg.verify), -(h.rmse / 1e-4 + cfg.verify.w_height * off))
        options.append((key, h))
    return _clearest(options, ctx)


def _clear(h: Hypothesis, ctx: Context) -> bool:
    """Whether the camera does not see through the posed model (free space)."""
    pose = given(h.pose, "a hypothesis's pose")
    return ctx.sees_posed(h.model, pose, h.scale) <= ctx.config.max_free_space


#: A hypothesis and its rank among others (compared as a tuple: higher is better).
Ranked = tuple[tuple[float, float], Hypothesis]


def _clearest(options: Sequence[Ranked], ctx: Context) -> Hypothesis | None:
    """Of hypotheses each with its rank (higher is better), the best one the camera does not
    see through (free space), else the best one; the first of equals. Free space is checked
    from the best rank down, only until a hypothesis passes it (a posed model's check
    transforms and projects all its points): the choice is that of checking every one."""
    order = sorted(range(len(options)), key=lambda k: options[k][0], reverse=True)  # stable
    for k in order:
        if _clear(options[k][1], ctx):
            return options[k][1]
    return options[order[0]][1] if order else None


def _hidden_end(
    posing: Posing, inits: Sequence[Pose], hidden: tuple[float, float]
) -> Hypothesis | None:
    """A partly hidden object: its visible part may be either end or side of it (the image
    border cuts a banana's end, a cube's side), so the model is also posed shifted by half the
    ``hidden`` length (along the footprint, across it) either way; of the ICP-refined poses
    the one the camera does not see through (free space), then the best fit, is kept."""
    axis = np.array(posing.extent.axis)
    across = np.cross(np.array(posing.extent.normal), axis)
    steps = [0.0 * axis]
    for length, direction in zip(hidden, (axis, across), strict=True):
        if length > posing.ctx.config.pose_threshold:
            steps += [length / 2 * direction, -length / 2 * direction]
    options: list[Ranked] = []
    for step in steps:
        moved = [Pose(p.R, p.t + step) for p in inits]
        h = posing.refine(posing.best(moved).start)
        options.append(((h.fitness, -h.rmse), h))
    return _clearest(options, posing.ctx)


def instance_size(h: Hypothesis, ext: Extent, ctx: Context) -> float:
    """The object's size: a round one's from its sphere fit (calibrated on the model's views),
    any other from the scaled model fitted to it."""
    if h.model.shape == "sphere" or not ctx.config.size_from_model:
        return ext.size * h.model.size_scale
    return h.size
