"""Resolving the detections of one frame against each other and the camera's view: clusters
of one object merged, models the camera sees through refused, one object per place."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points
from sortbot.perception.color import median_color
from sortbot.perception.config import PerceptionConfig
from sortbot.perception.context import Context
from sortbot.perception.errors import given
from sortbot.perception.pose import covered, residual
from sortbot.perception.recognise import calibrated, extents
from sortbot.perception.records import Detection
from sortbot.perception.verify import color_match, merge_groups, same_place


def explains(d: Detection, points: Points, cfg: PerceptionConfig) -> tuple[float, float]:
    """How well a detection's posed model explains ``points``: (fitness, -rmse)."""
    model, pose = given(d.model, "a detection's model"), given(d.pose, "a detection's pose")
    fit, rmse = residual(model.grid, points, pose, 2 * cfg.pose_threshold, d.scale)
    return fit, -rmse


def covers(d: Detection, points: Points, cfg: PerceptionConfig) -> npt.NDArray[np.bool_]:
    """Mask of the points a detection's posed model covers."""
    model, pose = given(d.model, "a detection's model"), given(d.pose, "a detection's pose")
    return covered(model.grid, points, pose, 2 * cfg.pose_threshold, d.scale)


def explains_part(d: Detection, points: Points, cfg: PerceptionConfig) -> bool:
    """Whether a detection's posed model covers these points (they are part of it)."""
    if d.model is None or d.pose is None:
        return False
    sub = points[:: max(1, len(points) // 200)]
    return explains(d, sub, cfg)[0] >= cfg.verify.min_fitness


def merge(raw: Sequence[Detection], clusters: Sequence[Index], ctx: Context) -> list[Detection]:
    """Clusters of one object (same label, overlapping, and one of their posed models explains
    them all) become one detection, posed as the member whose posed model explains them all
    best: a piece of the object split from a neighbour's cluster may fit the model nearer in
    eq. 6 (a pear's side cut from the apple it touched, posed as a pear the camera sees
    through) while the pear's own cluster, posed whole, explains both. A round one's size and
    centre are its sphere fit to them all; any other's its posed model's, as ``recognise``
    gives them (the footprint of a pear's cluster and a side of it put the centre 9 mm off)."""
    pts, cfg = ctx.points, ctx.config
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
        if not any(explains_part(d, pts[idx], cfg) for d in members):
            out += members  # two of a kind side by side, not one object in pieces
            continue
        sub = pts[idx[:: max(1, len(idx) // 400)]]
        best = max(members, key=lambda d: (*explains(d, sub, cfg), -d.distance))
        box, sph = extents(pts[idx], ctx.plane)
        ext = sph if (best.shape == "sphere" and sph is not None) else box
        model = given(best.model, "a detection's model")
        size, centre = calibrated(ext, model)
        if best.shape != "sphere" and cfg.size_from_model:  # as recognise: its posed model's
            size = best.size
            centre = best.center if cfg.center_from_model else centre
        color = color_match(model, median_color(ctx.colors[idx]), best.color)[1]
        clusters_of = tuple(c for d in members for c in d.clusters)
        # its fitted scale stays: the camera must not see through the model as it was posed
        out.append(replace(best, clusters=clusters_of, color=color, size=size, center=centre))
    return out


def free_space(det: Detection, ctx: Context) -> Detection:
    """A model the camera sees through is not there: the detection is rejected."""
    if ctx.view is None or det.label is None or det.pose is None or det.model is None:
        return det
    if ctx.sees_posed(det.model, det.pose, det.scale) <= ctx.config.max_free_space:
        return det
    return replace(det, label=None)


def _width(d: Detection) -> float:
    """The narrower side of a detection's footprint: its posed model's, scaled."""
    return d.size if d.model is None else d.model.width * d.scale


def one_per_place(
    detections: Sequence[Detection], clusters: Sequence[Index], ctx: Context
) -> list[Detection]:
    """Two accepted objects in one place (a pear's bulb taken for an apple below the pear):
    the one whose posed model explains more of both clusters' points stays and takes the
    other's clusters; the other is rejected."""
    cfg = ctx.config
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
    pairs = same_place([out[k].center for k in live], widths, ctx.plane.normal)
    for a, b in pairs:
        i, j = live[a], live[b]
        if out[i].label is None or out[j].label is None:
            continue  # already resolved against another
        both = np.concatenate([clusters[c] for k in (i, j) for c in out[k].clusters])
        sub = ctx.points[both[:: max(1, len(both) // 400)]]
        better = explains(out[i], sub, cfg) >= explains(out[j], sub, cfg)
        keep, drop = (i, j) if better else (j, i)
        out[keep] = replace(out[keep], clusters=out[keep].clusters + out[drop].clusters)
        out[drop] = replace(out[drop], label=None)
    return out
