"""Hypothesis generation and verification (Section IV-B-2's optional post-processing).

A hypothesis says "this cluster is an instance of that model, at that pose". It is kept only
when the cluster's own colour is one the model comes in, its measured size is near the
model's, and the posed model cloud explains the cluster (ICP fitness and residual). Clusters
whose accepted hypotheses name the same label and overlap in space are one object: merged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.kernels import kernel
from sortbot.perception.models import ObjectModel
from sortbot.perception.pinhole import near_border, pixels
from sortbot.perception.pose import Pose
from sortbot.perception.shot import rgb_to_lab
from sortbot.perception.unionfind import sets_joined_by


@dataclass(frozen=True)
class VerifyParams:
    size_tolerance: float = 0.25  # relative slack around a model's band before any pose work
    shortlist: float = 1.5  # models within this factor of the best eq. 6 distance are tried
    max_color_de: float = 15.0  # CIELab ΔE from a model's nearest colour to be plausible
    #: Weights of the choice among verified hypotheses: ΔE units, size outside the band in
    #: percent, ICP residual in units of 0.1 mm.
    weights: tuple[float, float, float] = (0.5, 1.0, 1.0)
    w_height: float = 0.5
    gate: float = 3.0
    w_cheap_size: float = 0.3  # weight of the measured size before posing (partly hidden!)  # models whose colour-and-size score is this much worse are not posed
    #: Of each class's models that fit colour and size, this many are posed: those whose size
    #: bands lie nearest the cluster's measured size (recognise._bands_posed).
    bands_posed: int = 2
    #: Of a cluster seen only in part, the measured size is a lower bound: a model whose band
    #: ends more than this (relative) below it is not posed.
    lower_bound_slack: float = 0.05
    #: Of a cluster seen whole, how far (percent) a size beyond the usual ones counts at most
    #: against another class's (verify.unusual): a class is supported at every size it comes
    #: in, so once a size is unusual the shape in view decides (a 6 cm cup is no cube).
    unusual_cap: float = 10.0
    #: Of a cluster seen whole, a model scaled more than this (relative) beyond its own band
    #: counts the rest against its class's other bands (recognise._chosen): its views are of
    #: its own size, and the scaled ICP stops short of the size it is drawn to.
    own_band_slack: float = 0.05
    min_fitness: float = 0.85  # fraction of cluster points near the posed model
    max_rmse: float = 0.003  # m, for objects described at the base resolution (2x for big ones)
    check_color: bool = True


@dataclass(frozen=True, eq=False)
class Hypothesis:
    clusters: tuple[int, ...]
    model: ObjectModel
    pose: Pose | None
    distance: float  # eq. 6
    fitness: float
    rmse: float
    scale: float = 1.0  # the instance's size over the model's (scaled ICP)
    from_descriptors: bool = False  # whether descriptor correspondences proposed a pose

    @property
    def size(self) -> float:
        return self.model.size * self.scale


def lab(rgb: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """CIELab (L 0-100, a and b about -120-120) of sRGB colours (N, 3)."""
    n = rgb_to_lab(np.asarray(rgb, dtype=np.uint8).reshape(-1, 3)).astype(np.float64)
    out: npt.NDArray[np.float64] = n * np.array([100.0, 120.0, 120.0])
    return out


def color_match(
    model: ObjectModel,
    rgb: npt.ArrayLike,
    name: str,
    cielab: npt.ArrayLike | tuple[float, float, float] | None = None,
) -> tuple[float, str]:
    """(ΔE, colour name) of the model's colour nearest a cluster's median colour (``cielab``:
    its :func:`lab`, when the caller has it already, as an array or three plain numbers); a
    model without colour values matches by name only (ΔE 0 or infinite)."""
    if not model.rgb:
        return (0.0, name) if (not model.colors or name in model.colors) else (np.inf, name)
    if isinstance(cielab, tuple):  # a cluster's, matched against every model: no arrays
        cl, ca, cb = cielab
    else:
        c = lab(rgb) if cielab is None else np.asarray(cielab, dtype=np.float64)
        cl, ca, cb = c.reshape(-1)[:3].tolist()
    # a model has one to three colours: plain floats, not arrays (called per model per cluster)
    best, name = math.inf, model.colors[0]
    for (ml, ma, mb), cname in zip(model.lab_values, model.colors, strict=True):
        dl, da, db = ml - cl, ma - ca, mb - cb  # squared by products (as numpy squares them)
        d = math.sqrt(dl * dl + da * da + db * db)
        if d < best:
            best, name = d, cname
    return best, name


def size_outside(model: ObjectModel, size: float, partial: bool = False) -> float:
    """How far (percent of the size) a measured size lies outside the sizes the model's class
    comes in (``ObjectModel.class_sizes``: a 7 cm tomato, between the bands its models were
    built at, is as much a tomato as a 6 or an 8 cm one); of a ``partial`` view (part of the
    object hidden) only a size above them counts."""
    lo, hi = model.class_sizes
    return 100.0 * max(0.0, 0.0 if partial else lo - size, size - hi) / size


def plausible(
    model: ObjectModel, delta_e: float, size: float, params: VerifyParams, partial: bool = False
) -> bool:
    """Colour and size consistency of a cluster with a model (before any pose work); ``size``
    is the cluster's measured size calibrated for this model."""
    if params.check_color and delta_e > params.max_color_de:
        return False
    return size_outside(model, size, partial) <= 100.0 * params.size_tolerance


def score(
    h: Hypothesis,
    delta_e: float,
    size: float,
    height: float,
    params: VerifyParams,
    expect: float | None = None,
    cut: bool = False,
) -> float:
    """Lower is better: colour distance, size outside the band, ICP residual, and how far the
    measured height above the table is from the ``expect``ed one (default: the model's
    upright height scaled to the instance; 0: unknown), in %. Of an object the image border
    ``cut``s the top may be out of view too: only a height above the expected one counts."""
    w_color, w_size, w_fit = params.weights
    out = w_color * delta_e + w_size * size_outside(h.model, size) + w_fit * h.rmse / 1e-4
    if expect is None:
        expect = h.model.height * size / h.model.size
    if expect > 0:
        off = max(0.0, height - expect) if cut else abs(height - expect)
        out += params.w_height * 100.0 * off / expect
    return out


def unusual(h: Hypothesis, size: float, params: VerifyParams, partial: bool = True) -> float:
    """What an instance of ``size`` adds to ``score`` against another class's: how far (in
    the score's size units) it lies outside the sizes its class usually comes in
    (``ObjectModel.usual_sizes``): a 4 cm ball is believed when no class that comes in 4 cm
    explains the cluster as closely (a cube in a basket). Of a cluster seen whole (not
    ``partial``) the view pins the shape, so the size counts at most ``unusual_cap``: a
    6 cm cup, beyond the sizes cups usually come in, fits its cluster far closer than a 5 cm
    cube does and is a cup; and only beyond the smallest and largest of those sizes: a 7 cm
    ball, between the 6 and 10 cm balls usually seen, is as much a ball as they are, and its
    shape, not that gap, tells it from a 7 cm apple. Of one seen in part the shape in view
    says less (an apple the border cuts is a ball as well), and the size counts in full
    against each usual band."""
    bands = h.model.usual_sizes
    if not partial:  # seen whole: between two sizes its class comes in is as much that class
        bands = ((min(lo for lo, _ in bands), max(hi for _, hi in bands)),)
    off = 100.0 * min(max(0.0, lo - size, size - hi) for lo, hi in bands) / size
    if not partial:
        off = min(off, params.unusual_cap)
    return params.weights[1] * off


def accept(h: Hypothesis, params: VerifyParams, large: float = 0.22) -> bool:
    """Geometric verification of a posed hypothesis (big objects are modelled coarser)."""
    limit = params.max_rmse * (2.0 if h.model.size >= large else 1.0)  # coarser: noisier fit
    return h.fitness >= params.min_fitness and h.rmse <= limit


def merge_groups(
    labels: Sequence[str], centres: Sequence[np.ndarray], sizes: Sequence[float]
) -> list[list[int]]:
    """Groups of clusters that are one object: same label, centres closer than half its size."""
    n = len(labels)
    joined = [
        (i, j)
        for i in range(n)
        for j in range(i + 1, n)
        if labels[i] == labels[j]
        and np.linalg.norm(np.asarray(centres[i]) - np.asarray(centres[j]))
        < 0.5 * max(sizes[i], sizes[j])
    ]
    return sets_joined_by(n, joined)


def same_place(
    centres: Sequence[npt.ArrayLike], widths: Sequence[float], normal: npt.ArrayLike
) -> list[tuple[int, int]]:
    """Pairs of detections that claim one place on the table: footprint centres (the centres
    projected along the table ``normal``) closer than half the narrower footprint's width.
    Nothing on a table stands inside another object, so only one of each pair can be there
    (the caller leaves out containers: what lies in a basket shares its footprint). Nearest
    first.

    >>> same_place([(0, 0, 0), (0.01, 0, 0.02), (0.2, 0, 0)], [0.07, 0.06, 0.06], (0, 0, 1))
    [(0, 1)]
    """
    n = np.asarray(normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    c = np.array([np.asarray(x, dtype=np.float64) for x in centres]).reshape(-1, 3)
    flat = c - np.outer(c @ n, n)
    pairs = []
    for i in range(len(c)):
        for j in range(i + 1, len(c)):
            d = float(np.linalg.norm(flat[i] - flat[j]))
            if d < 0.5 * min(widths[i], widths[j]):
                pairs.append((d, i, j))
    return [(i, j) for _, i, j in sorted(pairs)]


@kernel
def _seen_through(
    depth: npt.NDArray[np.floating],
    u: npt.NDArray[np.int64],
    v: npt.NDArray[np.int64],
    z: npt.NDArray[np.float64],
    half: int,
    margin: float,
) -> tuple[int, int]:
    """Of the pixels (u, v) the points of depth ``z`` fall in (all inside the image), with
    the front-most point of each: how many show a valid depth within a (2 half + 1)^2 window,
    and at how many even the nearest of those is more than ``margin`` beyond the point."""
    u0, u1, v0, v1 = u.min(), u.max(), v.min(), v.max()
    front = np.full((v1 - v0 + 1, u1 - u0 + 1), np.inf)  # a z-buffer over the points' box
    for k in range(len(z)):
        i, j = v[k] - v0, u[k] - u0
        if z[k] < front[i, j]:
            front[i, j] = z[k]
    h, w = depth.shape
    known = beyond = 0
    for i in range(front.shape[0]):
        for j in range(front.shape[1]):
            zf = front[i, j]
            if zf == np.inf:
                continue
            r, c = i + v0, j + u0
            best = np.inf
            for a in range(max(r - half, 0), min(r + half, h - 1) + 1):
                for b in range(max(c - half, 0), min(c + half, w - 1) + 1):
                    d = depth[a, b]
                    if d > 0 and d < best:  # NaN compares false: invalid pixels drop out
                        best = d
            if best < np.inf:
                known += 1
                if best > zf + margin:
                    beyond += 1
    return known, beyond


def _image(depth: npt.NDArray[np.floating]) -> npt.NDArray[np.floating]:
    """The depth image as the kernels take it: as it is when it is float32 or float64 (a
    frame's is float32: converting the whole image for each posed model cost ~1 ms a check)."""
    if depth.dtype in (np.float32, np.float64) and depth.flags.c_contiguous:
        return depth
    return np.ascontiguousarray(depth, dtype=np.float64)


def free_space_violation(
    points_camera: npt.ArrayLike,
    depth: npt.NDArray[np.floating],
    K: npt.NDArray[np.float64],
    margin: float = 0.01,
    min_in_view: float = 0.5,
    window: int = 5,
) -> float:
    """Fraction of a posed model's visible points the camera saw through (free-space
    violation): the model's front-most point at each pixel, where even the nearest valid
    depth in a ``window`` around it is more than ``margin`` beyond it. A model stuck onto part
    of something else sticks out where the camera sees the table or the floor behind. A model
    is verified by its points inside the image (the border may cut an object: what is in view
    tells what it is, the model completes it), but one less than ``min_in_view`` inside counts
    as violating entirely: too little of it is seen to verify it by."""
    p = np.asarray(points_camera, dtype=np.float64)
    p = p[p[:, 2] > 1e-3]
    if len(p) == 0:
        return 0.0
    h, w = depth.shape
    u, v = pixels(p, K)
    inside = (u >= 0) & (u < w) & (v >= 0) & (v < h)
    if inside.mean() < min_in_view:
        return 1.0  # mostly out of the picture: nothing to verify it by
    known, beyond = _seen_through(
        _image(depth), u[inside], v[inside], p[inside, 2], window // 2, float(margin)
    )
    return beyond / known if known else 0.0


def occluded(
    points_camera: npt.ArrayLike,
    depth: npt.NDArray[np.floating],
    K: npt.NDArray[np.float64],
    margin: float = 0.02,
    ring: int = 3,
    min_share: float = 0.05,
) -> bool:
    """Whether part of a cluster may be hidden: in the image, at least ``min_share`` of the
    pixels in a ``ring`` around it show something nearer the camera than the cluster there
    (by ``margin``), or the cluster touches the image border. Its measured size is then only
    a lower bound."""
    p = np.asarray(points_camera, dtype=np.float64).reshape(-1, 3)
    p = p[p[:, 2] > 0]
    if len(p) == 0:
        return False
    u, v = pixels(p, K)
    if near_border(u, v, depth.shape):
        return True  # cut off by the image border
    valid, nearer = _ring_nearer(_image(depth), u, v, np.ascontiguousarray(p[:, 2]), ring, margin)
    if valid == 0:
        return False
    return bool(nearer / valid >= min_share)


@kernel
def _ring_nearer(
    depth: npt.NDArray[np.floating],
    u: npt.NDArray[np.int64],
    v: npt.NDArray[np.int64],
    z: npt.NDArray[np.float64],
    ring: int,
    margin: float,
) -> tuple[int, int]:
    """Of the pixels in a ``ring`` around a cluster's pixels (u, v; depth ``z``, the ring
    inside the image): how many show a valid depth, and at how many it is nearer the camera
    by ``margin`` than the cluster's nearest depth within the ring's reach. A pixel is of the
    ring when no point falls in it or next to it (the voxel grid thins the cluster: its own
    pixels have gaps, and a gap is not the ring) and one falls within ``ring`` of it."""
    u0, u1, v0, v1 = u.min() - ring, u.max() + ring, v.min() - ring, v.max() + ring
    own = np.full((v1 - v0 + 1, u1 - u0 + 1), np.inf)  # a z-buffer over the points' box
    for k in range(len(z)):
        i, j = v[k] - v0, u[k] - u0
        if z[k] < own[i, j]:
            own[i, j] = z[k]
    local = _window_min(own, ring)
    touched = _window_min(own, 1)
    h, w = depth.shape
    valid = nearer = 0
    for i in range(max(0, -v0), min(own.shape[0], h - v0)):  # the ring's part in the image
        for j in range(max(0, -u0), min(own.shape[1], w - u0)):
            if local[i, j] == np.inf or touched[i, j] < np.inf:
                continue
            seen = np.float64(depth[i + v0, j + u0])
            if seen > 0 and seen < np.inf:  # NaN compares false: invalid pixels drop out
                valid += 1
                if seen < local[i, j] - margin:
                    nearer += 1
    return valid, nearer


@kernel
def _window_min(image: npt.NDArray[np.float64], r: int) -> npt.NDArray[np.float64]:
    """The minimum over each pixel's (2 r + 1)^2 window, +inf outside the image
    (scipy.ndimage's ``minimum_filter`` with ``mode="constant", cval=inf``), row then column."""
    h, w = image.shape
    rows = np.full((h, w), np.inf)
    for i in range(h):
        for j in range(w):
            best = np.inf
            for b in range(max(j - r, 0), min(j + r, w - 1) + 1):
                if image[i, b] < best:
                    best = image[i, b]
            rows[i, j] = best
    out = np.full((h, w), np.inf)
    for i in range(h):
        for j in range(w):
            best = np.inf
            for a in range(max(i - r, 0), min(i + r, h - 1) + 1):
                if rows[a, j] < best:
                    best = rows[a, j]
            out[i, j] = best
    return out


def intrinsics_from_cloud(xyz: npt.NDArray[np.floating]) -> npt.NDArray[np.float64] | None:
    """Pinhole intrinsics of an organized cloud (H, W, 3), fitted to its own pixels."""
    h, w, _ = xyz.shape
    v, u = np.mgrid[0:h, 0:w]
    ok = np.isfinite(xyz).all(axis=2) & (xyz[..., 2] > 0)
    if ok.sum() < 100:
        return None
    x = xyz[..., 0][ok] / xyz[..., 2][ok]
    y = xyz[..., 1][ok] / xyz[..., 2][ok]
    fx, cx = np.polyfit(x, u[ok], 1)  # u = fx x/z + cx
    fy, cy = np.polyfit(y, v[ok], 1)
    return np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
