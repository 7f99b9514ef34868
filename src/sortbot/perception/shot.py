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


@kernel
def _vote(
    h: npt.NDArray[np.float64],
    offset: int,
    stride: int,
    nbins: int,
    binpos: float,
    v: int,
    d: float,
    radius: float,
    incl: float,
    z: float,
    az: float,
    has_az: bool,
) -> None:
    """One neighbour's quadrilinear vote into one channel (shape or colour) of ``h``."""
    r12, r14, r34 = radius / 2.0, radius / 4.0, radius * 3.0 / 4.0
    step = math.floor(binpos + 0.5)
    frac = binpos - step
    w = 1.0 - abs(frac)
    base = offset + v * stride
    if frac > 0:  # adjacent histogram bin (PCL wraps it around the first nbins)
        h[base + (step + 1) % nbins] += frac
    else:
        h[base + (step - 1 + nbins) % nbins] -= frac
    if d > r12:  # adjacent shell
        rd = (d - r34) / r12
        if d > r34:
            w += 1.0 - rd
        else:
            w += 1.0 + rd
            h[offset + (v - 2) * stride + step] -= rd
    else:
        rd = (d - r14) / r12
        if d < r14:
            w += 1.0 + rd
        else:
            w += 1.0 - rd
            h[offset + (v + 2) * stride + step] += rd
    half_pi = math.pi / 2.0
    if incl > half_pi or (abs(incl - half_pi) < 1e-30 and z <= 0):  # adjacent elevation
        idist = (incl - 3.0 * math.pi / 4.0) / half_pi
        if incl > 3.0 * math.pi / 4.0:
            w += 1.0 - idist
        else:
            w += 1.0 + idist
            h[offset + (v + 1) * stride + step] -= idist
    else:
        idist = (incl - math.pi / 4.0) / half_pi
        if incl < math.pi / 4.0:
            w += 1.0 + idist
        else:
            w += 1.0 - idist
            h[offset + (v - 1) * stride + step] += idist
    if has_az:  # adjacent azimuth sector
        sel = v >> 2
        adist = (az - (-7.0 * math.pi / 8.0 + sel * math.pi / 4.0)) / (math.pi / 4.0)
        adist = max(-0.5, min(adist, 0.5))
        if adist > 0:
            w += 1.0 - adist
            h[offset + ((v + 4) % VOLUMES) * stride + step] += adist
        else:
            w += 1.0 + adist
            h[offset + ((v - 4 + VOLUMES) % VOLUMES) * stride + step] -= adist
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
            incl = math.acos(min(max(z / d, -1.0), 1.0))
            has_az = y != 0.0 or x != 0.0
            az = math.atan2(y, x) if has_az else 0.0
            _vote(h, 0, SHAPE_BINS + 1, SHAPE_BINS, shape_pos, v, d, radius, incl, z, az, has_az)
            _vote(
                h,
                SHAPE_LEN,
                COLOR_BINS + 1,
                COLOR_BINS,
                color_pos,
                v,
                d,
                radius,
                incl,
                z,
                az,
                has_az,
            )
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
