"""Touching objects: a cluster no model explains is split, recognised part by part, and kept
as objects only if known models explain all of it."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from sortbot.perception.arrays import Index, Points, unique
from sortbot.perception.cluster import (
    color_split,
    convex_segments,
    euclidean_clusters,
    merge_stacked,
)
from sortbot.perception.context import Context
from sortbot.perception.errors import given
from sortbot.perception.geometry import sphere_segments
from sortbot.perception.normals import estimate_normals
from sortbot.perception.plane import plane_basis
from sortbot.perception.recognise import recognise
from sortbot.perception.records import Detection
from sortbot.perception.resolve import covers, explains_part, free_space


@dataclass(frozen=True, eq=False)
class Part:
    """A piece of a split cluster recognised as an object: the object and its points."""

    detection: Detection
    points: Index


def split_rejected(
    raw: Sequence[Detection], clusters: Sequence[Index], ctx: Context
) -> tuple[list[Detection], list[Index]]:
    """Touching objects make one cluster that no model explains. Split it, in turn, at its
    concave creases, by colour, and into spheres; recognise the parts; what no model explains
    is joined again and handed to the next way of splitting. Returns the detections and the
    clusters they refer to: the given ones, then the parts that became objects."""
    out: list[Detection] = []
    parts_kept: list[Index] = list(clusters)
    known = [d for d in raw if d.label is not None]
    for det in raw:
        idx = clusters[det.clusters[0]]
        if det.label is not None or len(idx) < 2 * ctx.config.front.min_cluster:
            out.append(det)
            continue
        found = _explain_by_parts(idx, ctx, known)
        if found is None:
            out.append(det)
            continue
        for part in found:
            out.append(replace(part.detection, clusters=(len(parts_kept),)))
            parts_kept.append(part.points)
    return out, parts_kept


def join_pieces(
    raw: Sequence[Detection], clusters: Sequence[Index], ctx: Context
) -> list[Detection]:
    """One object the camera sees in pieces: a pear lying on its side hides part of itself,
    its neck and its bulb two clusters 16 mm apart, each posed as a pear the camera sees
    through and refused. Two refused clusters of one colour nearer each other than
    ``JOIN_GAP`` are recognised as one, and kept so (one detection of both clusters) when
    that is an object the camera does not see through. So is a refused piece and an object
    of its colour that near: one piece alone may pass for a smaller object (the bulb for an
    apple, the neck for a small pear) while the piece beside it, its neck or bulb, is
    refused or too small for any model; the object both pieces make replaces it."""
    out: list[Detection | None] = list(raw)
    pieces = [k for k, d in enumerate(raw) if d.label is None and len(d.clusters) == 1]
    refused = [k for k in pieces if raw[k].model is not None]
    sub: dict[tuple[int, ...], Points] = {}

    def gap(a: int, b: int) -> float:
        ends = []
        for k in (a, b):
            ids = given(out[k], "a piece").clusters
            if ids not in sub:
                sub[ids] = ctx.points[np.concatenate([clusters[c] for c in ids])][::4]
            ends.append(sub[ids])
        pa, pb = ends
        return float(np.sqrt(((pa[:, None, :] - pb[None, :, :]) ** 2).sum(axis=2)).min())

    def join(a: int, b: int) -> Detection:
        da, db = given(out[a], "a piece"), given(out[b], "a piece")
        ids = (*da.clusters, *db.clusters)
        idx = np.concatenate([clusters[c] for c in ids])
        joined = free_space(recognise(ids[0], ctx.points[idx], ctx.colors[idx], ctx), ctx)
        return replace(joined, clusters=ids)

    for n, a in enumerate(refused):
        for b in refused[n + 1 :]:
            da, db = out[a], out[b]
            if da is None or db is None or da.label is not None or da.color != db.color:
                continue  # already joined to another, or not one colour
            if gap(a, b) > JOIN_GAP:
                continue
            joined = join(a, b)
            if joined.label is not None:
                out[a], out[b] = joined, None
    for k in pieces:
        for j, dj in enumerate(out):
            dk = out[k]
            if dk is None or dk.label is not None:
                break  # joined meanwhile
            if dj is None or dj.label is None or dj.color != dk.color or _container(dj, ctx):
                continue  # a piece in a basket of its colour is no part of the basket
            reach = (dj.size + dk.size) / 2 + JOIN_GAP  # their centres, before every point
            if np.linalg.norm(np.subtract(dj.center, dk.center)) > reach or gap(j, k) > JOIN_GAP:
                continue
            joined = join(j, k)
            if joined.label is not None:
                out[j], out[k] = joined, None
    return [d for d in out if d is not None]


def _container(d: Detection, ctx: Context) -> bool:
    """Whether ``d`` is a container (its model as large as one)."""
    return d.model is not None and d.model.size >= ctx.config.features.large


#: How far apart (m) two pieces of one object the camera sees may be: its self-occlusion
#: gap (a lying pear's neck behind its bulb: 16 mm), twice the clustering's 8 mm and more.
JOIN_GAP = 0.02


def _explain_by_parts(idx: Index, ctx: Context, known: Sequence[Detection]) -> list[Part] | None:
    """The objects a rejected cluster is made of, or None unless they explain all of it."""
    cfg = ctx.config
    pts = ctx.points
    tol, min_cluster = cfg.front.cluster_tolerance, cfg.front.min_cluster
    found: list[Part] = []

    def attempt(part: Index) -> bool:
        d = recognise(-1, pts[part], ctx.colors[part], ctx)
        if d.label is not None:
            found.append(Part(d, part))
        return d.label is not None

    def regroup(rest: Index) -> list[Index]:
        """Cluster ``rest`` again and recognise each part: the unrecognised are returned."""
        return [
            rest[c] for c in euclidean_clusters(pts[rest], tol, min_cluster) if not attempt(rest[c])
        ]

    pending = [idx]
    for split in _splitters(ctx):
        still: list[Index] = []
        for group in pending:
            parts = split(group)
            if len(parts) >= 2:  # a pear's bulb and top are still one pear
                parts = merge_stacked(pts, parts, plane_basis(ctx.plane))
            if len(parts) < 2:
                still.append(group)
                continue
            leftover = [part for part in parts if not attempt(part)]
            if leftover:
                still += regroup(np.concatenate(leftover))
        pending = still
    _give_back(
        found, ctx, recognise_part=lambda part: recognise(-1, pts[part], ctx.colors[part], ctx)
    )
    if found:  # what the objects found explain is theirs: the rest may be one more object
        still = []
        for group in pending:
            taken = np.zeros(len(group), dtype=bool)
            for f in list(found):
                taken |= covers(f.detection, pts[group], cfg)
            still += regroup(group[~taken])
        pending = still
    ctx.clock.lap("split")
    # All or nothing: touching objects are explained entirely by known models; a cluster
    # with a sizeable unexplained part is something unknown, and pieces of it that happen
    # to fit a model are not objects. A part may belong to an object recognised in
    # another cluster (a pear's bulb cut from its top): that object explains it.
    explaining = list(known) + [f.detection for f in found]
    unexplained = [
        g
        for g in pending
        if len(g) >= min_cluster and not any(explains_part(d, pts[g], cfg) for d in explaining)
    ]
    return found if found and not unexplained else None


def _give_back(
    found: list[Part], ctx: Context, recognise_part: Callable[[Index], Detection]
) -> None:
    """A split cuts where the objects' shapes suggest, not where they meet: a sphere's ball
    around a cube takes the side of the can it touches. Points of a part that another object
    found explains are that object's; the rest of the part is recognised again, and replaces
    the part if it is still an object (in place, in order: an object found again no longer
    claims its neighbour's points)."""
    cfg = ctx.config
    pts = ctx.points
    min_part = cfg.front.min_cluster
    for k, f in enumerate(found):
        others = [g.detection for j, g in enumerate(found) if j != k]
        if not others:
            return
        theirs = np.zeros(len(f.points), dtype=bool)
        for d in others:
            theirs |= covers(d, pts[f.points], cfg)
        if theirs.sum() < min_part // 2 or (~theirs).sum() < min_part:
            continue
        rest = f.points[~theirs]
        d = recognise_part(rest)
        if d.label is not None:
            found[k] = Part(d, rest)


def _splitters(ctx: Context) -> tuple[Callable[[Index], list[Index]], ...]:
    """The ways of splitting a cluster, in the order they are tried."""
    cfg = ctx.config
    pts, col = ctx.points, ctx.colors
    tol, half = cfg.front.cluster_tolerance, cfg.front.min_cluster // 2

    def by_crease(idx: Index) -> list[Index]:
        normals = estimate_normals(pts[idx], cfg.features.normal_radius)
        return [idx[p] for p in convex_segments(pts[idx], normals, tol, cfg.concavity, half)]

    def by_colour(idx: Index) -> list[Index]:
        labels = color_split(col[idx])
        if labels is None:
            return []
        parts = []
        for side in (0, 1):
            sel = idx[labels == side]
            parts += [sel[c] for c in euclidean_clusters(pts[sel], tol, half)]
        return parts

    def by_sphere(idx: Index) -> list[Index]:
        parts = [idx[p] for p in sphere_segments(pts[idx], min_inliers=half)]
        taken = np.concatenate(parts) if parts else np.zeros(0, np.int64)
        kept = unique(idx)  # np.setdiff1d's result, without numpy.ma (arrays.unique)
        rest = kept[~np.isin(kept, taken)]
        return parts + [rest[c] for c in euclidean_clusters(pts[rest], tol, half)]

    return by_crease, by_colour, by_sphere
