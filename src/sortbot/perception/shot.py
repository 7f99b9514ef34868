"""CSHOT descriptors with PCL's semantics (``SHOTColorEstimation``, Tombari et al. 2011).

Around each keypoint (with its SHOT frame, :mod:`~sortbot.perception.lrf`), a sphere of radius
R split into 8 azimuth x 2 elevation x 2 radial volumes (32). In each volume, a histogram of
the cosine between the neighbour's normal and the frame's z (11 shape bins) and one of the
CIELab L1 distance between the neighbour's colour and the keypoint's (31 colour bins), each
vote spread over neighbouring bins, volumes, shells and sectors (quadrilinear interpolation).
The 352 + 992 = 1344 values are L2-normalised as a whole; PCL appends the 9 frame values.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points, as_colors, as_points, positive
from sortbot.perception.grid import CHUNKS, Cells, radius_neighbors, search_grid
from sortbot.perception.kernels import kernel, prange
from sortbot.perception.lrf import Frames, frame_buffers, frame_of
from sortbot.perception.neighbourhood import WEIGHTED, found_covariance, workspace

SHAPE_BINS = 10  # PCL's nr_shape_bins_: 11 slots per volume
COLOR_BINS = 30  # PCL's nr_color_bins_: 31 slots per volume
VOLUMES = 32
SHAPE_LEN = VOLUMES * (SHAPE_BINS + 1)  # 352
DESCRIPTOR_LEN = SHAPE_LEN + VOLUMES * (COLOR_BINS + 1)  # 1344


def _luts() -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float32]]:
    f = np.arange(256, dtype=np.float32) / np.float32(255.0)
    srgb = np.where(f > 0.04045, ((f + 0.055) / 1.055) ** 2.4, f / 12.92).astype(np.float32)
    g = np.arange(4000, dtype=np.float32) / np.float32(4000.0)
    cube = np.where(g > 0.008856, g ** np.float32(0.3333), 7.787 * g + 16.0 / 116.0)
    return srgb, cube.astype(np.float32)


_SRGB, _CUBE = _luts()


def rgb_to_lab(rgb: npt.ArrayLike) -> npt.NDArray[np.float32]:
    """CIELab (D65) of uint8 colours as PCL's CSHOT computes it (look-up tables, float32),
    normalised: L/100, a/120, b/120 (clamped as PCL clamps)."""
    c = np.asarray(rgb, dtype=np.uint8)
    lin = _SRGB[c.reshape(-1, 3)]
    m = np.array(
        [
            [0.412453, 0.357580, 0.180423],
            [0.212671, 0.715160, 0.072169],
            [0.019334, 0.119193, 0.950227],
        ],
        dtype=np.float32,
    )
    xyz = lin @ m.T
    xyz /= np.array([0.95047, 1.0, 1.08883], dtype=np.float32)
    # PCL indexes its table with int(v * 4000) (v = 1 would read past it: clamp)
    f = _CUBE[np.clip((xyz * np.float32(4000)).astype(np.int64), 0, 3999)]
    lab = np.empty_like(f)
    lab[:, 0] = np.minimum(116.0 * f[:, 1] - 16.0, 100.0) / 100.0
    lab[:, 1] = np.clip(500.0 * (f[:, 0] - f[:, 1]), -120.0, 120.0) / 120.0
    lab[:, 2] = np.clip(200.0 * (f[:, 1] - f[:, 2]), -120.0, 120.0) / 120.0
    return lab.reshape(c.shape).astype(np.float32)


@kernel
def _volume(x: float, y: float, z: float, d: float, half: float) -> int:
    # PCL's sector bits: azimuth sector * 4 + shell * 2 + (z > 0)
    bit4 = 1 if (y > 0) or (y == 0.0 and x < 0) else 0
    bit3 = 1 - bit4 if x > 0 or (x == 0.0 and y > 0) else bit4
    v = (bit4 << 4) + (bit3 << 3)
    if (x * y > 0) or (x == 0.0):
        v += 0 if abs(x) >= abs(y) else 4
    else:
        v += 4 if abs(x) > abs(y) else 0
    if z > 0:
        v += 1
    if d > half:
        v += 2
    return v


#: asin(x) = x + x^3 P(x^2) on [0, 0.5] and atan(u) = u + u^3 Q(u^2) on [0, 1]: least-squares
#: fits (numpy's ``polyfit`` on 48,000 points, Chebyshev-spaced and even), within 5e-13 rad of
#: ``math.asin`` / ``math.atan`` (``tests/perception/test_shot_trig.py``). CSHOT takes an
#: acos and an atan2 per neighbour; the library's were a third of its time.
_ASIN = (
    0.166666666667146,
    0.07499999964124524,
    0.04464289724589751,
    0.0303802551095595,
    0.02240729121706375,
    0.01694867325270198,
    0.016636149021938298,
    0.0016540331914545454,
    0.0277354209024937,
)
_ATAN = (
    -0.3333333333331432,
    0.19999999991288783,
    -0.14285713599151398,
    0.11111089611716571,
    -0.09090554402785732,
    0.07688755488137504,
    -0.06643180394919579,
    0.05774091665803509,
    -0.04901752675765773,
    0.03862531430079204,
    -0.026362918202364975,
    0.014381315996805817,
    -0.005704280299827633,
    0.001434310993605519,
    -0.0001696029020917542,
)


@kernel
def _asin_series(t: float) -> float:
    """P(t) of ``_ASIN`` (Estrin's scheme: four short chains, not one long one)."""
    c = _ASIN
    t2 = t * t
    t4 = t2 * t2
    low = (c[0] + c[1] * t) + t2 * (c[2] + c[3] * t)
    high = (c[4] + c[5] * t) + t2 * (c[6] + c[7] * t)
    return low + t4 * high + t4 * t4 * c[8]


@kernel
def _atan_series(t: float) -> float:
    """Q(t) of ``_ATAN`` (Estrin's scheme)."""
    c = _ATAN
    t2 = t * t
    t4 = t2 * t2
    a = (c[0] + c[1] * t) + t2 * (c[2] + c[3] * t)
    b = (c[4] + c[5] * t) + t2 * (c[6] + c[7] * t)
    e = (c[8] + c[9] * t) + t2 * (c[10] + c[11] * t)
    f = (c[12] + c[13] * t) + t2 * c[14]
    return (a + t4 * b) + t4 * t4 * (e + t4 * f)


@kernel
def fast_acos(c: float) -> float:
    """acos(c), c in [-1, 1], within 1e-12 rad: acos|c| = pi/2 - asin|c| up to 0.5, else
    2 asin(sqrt((1 - |c|) / 2)); acos(-c) = pi - acos(c). Selects, no unpredictable branch."""
    a = abs(c)
    big = a > 0.5
    x = math.sqrt((1.0 - a) * 0.5) if big else a
    t = x * x
    p = x + x * t * _asin_series(t)
    r = 2.0 * p if big else math.pi / 2.0 - p
    return math.pi - r if c < 0 else r


@kernel
def fast_atan2(y: float, x: float) -> float:
    """atan2(y, x), not both 0, within 1e-12 rad: atan of the smaller over the larger of |x|,
    |y|, then the octant and quadrant (``atan2(+0.0, x < 0)`` is pi, as the library's)."""
    ax, ay = abs(x), abs(y)
    steep = ay > ax
    u = (ax if steep else ay) / (ay if steep else ax)
    p = u + u * (u * u) * _atan_series(u * u)
    r = math.pi / 2.0 - p if steep else p
    r = math.pi - r if x < 0 else r
    return -r if y < 0 else r


@kernel
def _votes(
    h: npt.NDArray[np.float64],
    shape_pos: float,
    color_pos: float,
    v: int,
    d: float,
    radius: float,
    incl: float,
    z: float,
    az: float,
    has_az: bool,
) -> None:
    """One neighbour's quadrilinear votes into both channels of ``h`` (shape, then colour):
    the shell, elevation and azimuth weights found once for both, and each adjacent bin
    written whether or not the neighbour gives it anything (0.0 then: every vote is >= 0, so
    a bin's sum is the same to the bit) instead of branching on which side it falls."""
    r12, r14, r34 = radius / 2.0, radius / 4.0, radius * 3.0 / 4.0
    if d > r12:  # adjacent shell
        rd = (d - r34) / r12
        w_shell = 1.0 - rd if d > r34 else 1.0 + rd
        s_vote = 0.0 if d > r34 else -rd
        s_vol = v - 2
    else:
        rd = (d - r14) / r12
        w_shell = 1.0 + rd if d < r14 else 1.0 - rd
        s_vote = 0.0 if d < r14 else rd
        s_vol = v + 2
    half_pi = math.pi / 2.0
    if incl > half_pi or (abs(incl - half_pi) < 1e-30 and z <= 0):  # adjacent elevation
        idist = (incl - 3.0 * math.pi / 4.0) / half_pi
        w_el = 1.0 - idist if incl > 3.0 * math.pi / 4.0 else 1.0 + idist
        e_vote = 0.0 if incl > 3.0 * math.pi / 4.0 else -idist
        e_vol = v + 1
    else:
        idist = (incl - math.pi / 4.0) / half_pi
        w_el = 1.0 + idist if incl < math.pi / 4.0 else 1.0 - idist
        e_vote = 0.0 if incl < math.pi / 4.0 else idist
        e_vol = v - 1
    w_az, a_vote, a_vol = 0.0, 0.0, v
    if has_az:  # adjacent azimuth sector
        sel = v >> 2
        adist = (az - (-7.0 * math.pi / 8.0 + sel * math.pi / 4.0)) / (math.pi / 4.0)
        adist = max(-0.5, min(adist, 0.5))
        w_az = 1.0 - adist if adist > 0 else 1.0 + adist
        a_vote = adist if adist > 0 else -adist
        a_vol = (v + 4) % VOLUMES if adist > 0 else (v - 4 + VOLUMES) % VOLUMES
    for channel in range(2):
        if channel == 0:
            offset, stride, nbins, binpos = 0, SHAPE_BINS + 1, SHAPE_BINS, shape_pos
        else:
            offset, stride, nbins, binpos = SHAPE_LEN, COLOR_BINS + 1, COLOR_BINS, color_pos
        step = math.floor(binpos + 0.5)
        frac = binpos - step
        w = 1.0 - abs(frac)
        base = offset + v * stride
        # adjacent histogram bin (PCL wraps it around the first nbins)
        h[base + (step + 1) % nbins] += max(frac, 0.0)
        h[base + (step - 1 + nbins) % nbins] += max(-frac, 0.0)
        w += w_shell
        h[offset + s_vol * stride + step] += s_vote
        w += w_el
        h[offset + e_vol * stride + step] += e_vote
        if has_az:
            w += w_az
            h[offset + a_vol * stride + step] += a_vote
        h[base + step] += w


@kernel
def _cshot_range(
    pts: Points,
    normals: Points,
    lab: npt.NDArray[np.float32],
    cells: Cells,
    kps: Points,
    kp_lab: npt.NDArray[np.float32],
    frames: Frames,
    radius: float,
    own_frames: bool,
    out: npt.NDArray[np.float32],
    lo: int,
    hi: int,
) -> None:
    ws = workspace(pts.shape[0])
    idx, d2 = ws[0], ws[1]
    fb = frame_buffers(pts.shape[0])
    h = np.empty(DESCRIPTOR_LEN)
    for k in range(lo, hi):
        if own_frames:  # the frame from the neighbours the descriptor takes (one search)
            m = radius_neighbors(kps[k], pts, cells, radius, idx, d2)
            if m < 5:
                continue
            found_covariance(kps[k], pts, m, radius, WEIGHTED, ws)
            frame_of(kps[k], pts, m, ws, fb, frames[k])
        fr = frames[k]
        if not (np.isfinite(fr[0, 0]) and np.isfinite(fr[1, 0]) and np.isfinite(fr[2, 0])):
            continue
        if not own_frames:
            m = radius_neighbors(kps[k], pts, cells, radius, idx, d2)
            if m < 5:
                continue
        h[:] = 0.0
        lr, ar, br = kp_lab[k, 0], kp_lab[k, 1], kp_lab[k, 2]
        for t in range(m):
            p = idx[t]
            nx, ny, nz = normals[p, 0], normals[p, 1], normals[p, 2]
            if not (np.isfinite(nx) and np.isfinite(ny) and np.isfinite(nz)):
                continue
            d = math.sqrt(d2[t])
            if abs(d) < 1e-15:
                continue
            dx, dy, dz = pts[p, 0] - kps[k, 0], pts[p, 1] - kps[k, 1], pts[p, 2] - kps[k, 2]
            x = dx * fr[0, 0] + dy * fr[0, 1] + dz * fr[0, 2]
            y = dx * fr[1, 0] + dy * fr[1, 1] + dz * fr[1, 2]
            z = dx * fr[2, 0] + dy * fr[2, 1] + dz * fr[2, 2]
            if abs(x) < 1e-30:
                x = 0.0
            if abs(y) < 1e-30:
                y = 0.0
            if abs(z) < 1e-30:
                z = 0.0
            cosv = nx * fr[2, 0] + ny * fr[2, 1] + nz * fr[2, 2]
            cosv = min(max(cosv, -1.0), 1.0)
            shape_pos = (1.0 + cosv) * SHAPE_BINS / 2.0
            cdist = (abs(lr - lab[p, 0]) + (abs(ar - lab[p, 1]) + abs(br - lab[p, 2])) / 2.0) / 3.0
            cdist = min(max(cdist, 0.0), 1.0)
            color_pos = cdist * COLOR_BINS
            v = _volume(x, y, z, d, radius / 2.0)
            incl = fast_acos(min(max(z / d, -1.0), 1.0))
            has_az = y != 0.0 or x != 0.0
            az = fast_atan2(y, x) if has_az else 0.0
            _votes(h, shape_pos, color_pos, v, d, radius, incl, z, az, has_az)
        norm = 0.0
        for j in range(DESCRIPTOR_LEN):
            norm += h[j] * h[j]
        norm = math.sqrt(norm)
        if norm == 0.0:  # no usable neighbour (PCL divides by zero: NaN)
            continue
        for j in range(DESCRIPTOR_LEN):
            out[k, j] = h[j] / norm


@kernel(parallel=True)
def _cshot(
    pts: Points,
    normals: Points,
    lab: npt.NDArray[np.float32],
    cells: Cells,
    kps: Points,
    kp_lab: npt.NDArray[np.float32],
    frames: Frames,
    radius: float,
    own_frames: bool,
) -> npt.NDArray[np.float32]:
    """The descriptors at ``kps``; with ``own_frames``, their SHOT frames first, into
    ``frames`` (NaN on entry), from the same neighbourhoods."""
    n = kps.shape[0]
    out = np.full((n, DESCRIPTOR_LEN), np.nan, dtype=np.float32)
    chunks = min(CHUNKS, max(n, 1))
    for c in prange(chunks):  # on all cores: each chunk writes its own keypoints
        lo, hi = c * n // chunks, (c + 1) * n // chunks
        _cshot_range(
            pts,
            normals,
            lab,
            cells,
            kps,
            kp_lab,
            frames,
            radius,
            own_frames,
            out,
            lo,
            hi,
        )
    return out


def cshot(
    points: npt.ArrayLike,
    colors: npt.ArrayLike,
    normals: npt.ArrayLike,
    keypoints: Index,
    radius: float,
    frames: Frames | None = None,
) -> tuple[npt.NDArray[np.float32], Frames]:
    """CSHOT descriptors (K, 1344) and frames (K, 3, 3) at ``keypoints`` (indices into the cloud).

    ``frames`` defaults to the SHOT frames at the same radius
    (:func:`~sortbot.perception.lrf.shot_frames`), found in the same pass: each keypoint's
    neighbours are searched once for its frame and its descriptor.
    A keypoint with fewer than 5 neighbours or no frame gets a row of NaN, as in PCL.
    """
    pts = as_points(points)
    col = as_colors(colors, len(pts))
    nrm = as_points(normals, "normals", finite=False)
    if nrm.shape != pts.shape:
        raise ValueError(f"normals shape {nrm.shape} != points shape {pts.shape}")
    kp = np.asarray(keypoints, dtype=np.int64)
    if kp.ndim != 1 or (len(kp) and (kp.min() < 0 or kp.max() >= len(pts))):
        raise ValueError("keypoints must be indices into the cloud")
    radius = positive(radius, "radius")
    kps = pts[kp]
    own = frames is None  # found with the descriptors, from the same neighbour searches
    out = np.full((len(kp), 3, 3), np.nan) if frames is None else frames
    if len(kp) == 0 or len(pts) == 0:
        return np.zeros((len(kp), DESCRIPTOR_LEN), np.float32), out
    g = search_grid(pts, radius)
    lab = rgb_to_lab(col)
    desc = _cshot(pts, nrm, lab, g.cells, kps, lab[kp], out, radius, own)
    return desc, out
