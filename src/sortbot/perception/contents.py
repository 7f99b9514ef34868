"""What lies in a container: its floor is not the table. An object in a basket stands on the
basket's floor (8-10 mm above the table), so the height it shows, the band of points cut above
what it stands on and the floor the ICP may not sink into are the floor's; and one of a colour
near the container's may be one cluster with it."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from sortbot.perception.arrays import Index, Points, median_rows
from sortbot.perception.cluster import euclidean_clusters
from sortbot.perception.context import Context
from sortbot.perception.errors import given
from sortbot.perception.plane import Plane
from sortbot.perception.pose import covered
from sortbot.perception.recognise import recognise
from sortbot.perception.records import Detection
from sortbot.perception.resolve import free_space


def is_container(d: Detection, ctx: Context) -> bool:
    """Whether ``d`` is an accepted container (its model as large as one)."""
    return (
        d.label is not None
        and d.pose is not None
        and d.model is not None
        and d.model.size >= ctx.config.features.large
    )


def floor_of(container: Detection, ctx: Context, seen: Points | None = None) -> Plane:
    """The plane a posed container's contents stand on: the table's, raised to the floor's
    height: the median height of ``seen`` (the container's cluster) where it lies inside the
    walls below the floor's height in the posed model (the model's points about its centre,
    ``FLOOR_REACH``), else that model height. The model's floor comes out 8.4-11 mm above
    the table for the simulator's 8 mm floors (as the container's pose tilts it), the floor
    seen 9.0-9.3 mm (the table's band cuts its noisy points below 8 mm)."""
    model = given(container.model, "a container's model")
    pose = given(container.pose, "a container's pose")
    posed = pose.apply(model.cloud * container.scale)
    normal = np.array(ctx.plane.normal)
    off = posed - pose.t
    across = off - np.outer(off @ normal, normal)  # along the table, from its centre
    central = (across**2).sum(axis=1) < (FLOOR_REACH * model.width * container.scale) ** 2
    if central.sum() < 10:
        return ctx.plane
    lift = float(median_rows(ctx.plane.heights(posed[central])))  # np.median's, no numpy.ma
    if seen is not None and len(seen):
        local = (seen - pose.t) @ pose.R / container.scale  # in the container's own frame
        hx, hy = model.half_footprint
        inner = (np.abs(local[:, 0]) < hx - FLOOR_MARGIN) & (
            np.abs(local[:, 1]) < hy - FLOOR_MARGIN
        )
        heights = ctx.plane.heights(seen[inner])
        low = heights[heights < lift + ctx.config.front.min_height]
        if len(low) >= ctx.config.front.min_cluster:
            lift = float(median_rows(low))
    return Plane(ctx.plane.normal, ctx.plane.d - max(lift, 0.0))


#: How far inside a container's outline its floor is looked for (m): past its walls.
FLOOR_MARGIN = 0.02
#: Of a container's footprint, the share about its centre that is floor (a quarter of its
#: width either way: clear of the walls of the widest and the narrowest).
FLOOR_REACH = 0.25


def holder(pts: Points, containers: Sequence[Detection]) -> int | None:
    """Which of the ``containers`` holds these points' centre within its walls (in its
    model's footprint), or None."""
    centre = pts.mean(axis=0)
    for k, c in enumerate(containers):
        model, pose = given(c.model, "a container's model"), given(c.pose, "a container's pose")
        local = pose.R.T @ (centre - pose.t) / c.scale  # in the container's own frame
        hx, hy = model.half_footprint  # its origin: its box's centre
        if abs(local[0]) < hx and abs(local[1]) < hy:
            return k
    return None


def on_floor(idx: Index, floor: Plane, ctx: Context) -> Index:
    """The points of ``idx`` above a container's floor by the band the table's are above the
    table (``FrontParams.min_height``): what the models were built from."""
    return idx[floor.heights(ctx.points[idx]) >= ctx.config.front.min_height]


def recognise_inside(
    ci: int, idx: Index, container: Detection, ctx: Context, floor: Plane | None = None
) -> Detection:
    """Recognise the cluster ``idx`` (index ``ci``) lying in ``container``: on its ``floor``
    (``floor_of`` when not given), of its points those above the floor's band (all of them
    when too few are)."""
    floor = floor or floor_of(container, ctx)
    kept = on_floor(idx, floor, ctx)
    if len(kept) < ctx.config.front.min_cluster:
        kept = idx
    inside = replace(ctx, plane=floor)
    found = recognise(ci, ctx.points[kept], ctx.colors[kept], inside, ctx.partial(kept))
    return free_space(found, inside)


def container_contents(
    detections: Sequence[Detection], clusters: Sequence[Index], ctx: Context
) -> tuple[list[Detection], list[Index]]:
    """What lies in a container may be one cluster with it: where a silver can meets a gray
    bin, a banana a brown box or a plum a brown basket, the voxels blend the two colours and
    the colour-conditional clustering joins them through those. The container's posed model
    still explains most of the cluster and is accepted, and its contents would be lost. So
    the points of an accepted container's clusters its posed model does not cover (farther
    from it than the clustering's reach: above its floor, inside its walls) are clustered
    again and each part recognised on the container's floor (``recognise_inside``); the
    objects found, none a container, are kept. Returns the detections and the clusters they
    refer to: the given ones, then the parts found."""
    cfg = ctx.config
    pts = ctx.points
    tol, min_cluster = cfg.front.cluster_tolerance, cfg.front.min_cluster
    out = list(detections)
    kept = list(clusters)
    for det in detections:
        if not is_container(det, ctx):
            continue
        model, pose = given(det.model, "a container's model"), given(det.pose, "its pose")
        idx = np.concatenate([clusters[c] for c in det.clusters])
        rest = idx[~covered(model.grid, pts[idx], pose, tol, det.scale)]
        if len(rest) < min_cluster:
            continue
        floor = floor_of(det, ctx, pts[idx[~np.isin(idx, rest)]])
        for c in euclidean_clusters(pts[rest], tol, min_cluster):
            part = rest[c]
            found = recognise_inside(len(kept), part, det, ctx, floor)
            if found.label is not None and not is_container(found, ctx):
                out.append(replace(found, clusters=(len(kept),)))
                kept.append(part)
    ctx.clock.lap("split")
    return out, kept
