"""Kinect v1 depth noise (Nguyen, Izadi and Lovell 2012), as pure functions of a depth image.

Axial noise ``σz(z, θ) = 0.0012 + 0.0019 (z - 0.4)² + 0.0001/√z · θ²/(π/2 - θ)²`` m, lateral
noise ``σL(θ) = 0.8 + 0.035 θ/(π/2 - θ)`` px, disparity quantised to 1/8 px (f ≈ 580 px,
baseline 0.075 m: steps of ~2.9 mm at 1 m), and dropouts out of range and at grazing angles.
``θ`` is the angle between the surface normal and the viewing ray.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class KinectNoise:
    """Parameters of the noise model; the defaults are a Kinect v1's."""

    focal_px: float = 580.0  # IR camera focal length (disparity is measured there)
    baseline_m: float = 0.075
    subpixel: int = 8  # disparity steps per pixel
    min_range: float = 0.5
    max_range: float = 4.0
    lateral_px: float = 0.8
    grazing_start: float = math.radians(70.0)  # dropout probability ramps up from here...
    grazing_full: float = math.radians(84.0)  # ...to certain loss here

    def step_at(self, z: float) -> float:
        """Depth quantisation step at distance ``z`` (m).

        >>> round(KinectNoise().step_at(1.0) * 1000, 2)
        2.87
        """
        return z * z / (self.focal_px * self.baseline_m * self.subpixel)


def axial_sigma(z: npt.ArrayLike, theta: npt.ArrayLike = 0.0) -> FloatArray:
    """Nguyen et al.'s axial standard deviation (m) at depth ``z`` and incidence ``theta``.

    >>> round(float(axial_sigma(1.0)), 5)
    0.00188
    """
    zz = np.asarray(z, dtype=np.float64)
    th = np.clip(np.asarray(theta, dtype=np.float64), 0.0, math.radians(85.0))
    grazing = 0.0001 / np.sqrt(np.maximum(zz, 1e-3)) * th**2 / (math.pi / 2.0 - th) ** 2
    return np.asarray(0.0012 + 0.0019 * (zz - 0.4) ** 2 + grazing)


def lateral_sigma(theta: npt.ArrayLike, base_px: float = 0.8) -> FloatArray:
    """Nguyen et al.'s lateral standard deviation (px) at incidence ``theta``."""
    th = np.clip(np.asarray(theta, dtype=np.float64), 0.0, math.radians(85.0))
    return np.asarray(base_px + 0.035 * th / (math.pi / 2.0 - th))


def quantize(z: npt.ArrayLike, noise: KinectNoise = KinectNoise()) -> FloatArray:
    """Round depth to the nearest 1/``subpixel`` disparity step (0 stays 0)."""
    zz = np.asarray(z, dtype=np.float64)
    fb = noise.focal_px * noise.baseline_m
    with np.errstate(divide="ignore", invalid="ignore"):
        steps = np.round(fb * noise.subpixel / zz)
        out = np.where((zz > 0) & (steps > 0), fb * noise.subpixel / steps, 0.0)
    return np.asarray(out)


def incidence_angles(depth: npt.ArrayLike, K: npt.ArrayLike) -> FloatArray:
    """Angle (rad) between each pixel's surface normal and its viewing ray; π/2 where unknown.

    The normal comes from the neighbours on the same surface: of the two one-sided
    differences along each image axis, the one with the smaller depth jump is used.
    """
    z = np.asarray(depth, dtype=np.float64)
    k = np.asarray(K, dtype=np.float64)
    h, w = z.shape
    u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    rays = np.stack(((u - k[0, 2]) / k[0, 0], (v - k[1, 2]) / k[1, 1], np.ones_like(u)), axis=-1)
    pts = rays * z[..., None]
    du = _one_sided(pts, axis=1)
    dv = _one_sided(pts, axis=0)
    normal = np.cross(du, dv)
    norm = np.linalg.norm(normal, axis=-1) * np.linalg.norm(rays, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        cos = np.abs(np.einsum("ijk,ijk->ij", normal, rays)) / norm
    theta = np.arccos(np.clip(np.nan_to_num(cos, nan=0.0), 0.0, 1.0))
    return np.asarray(np.where(z > 0, theta, math.pi / 2.0))


def _one_sided(pts: FloatArray, axis: int) -> FloatArray:
    fwd = np.diff(pts, axis=axis, append=np.take(pts, [-1], axis=axis))
    bwd = np.diff(pts, axis=axis, prepend=np.take(pts, [0], axis=axis))
    # At the image border one of the two is zero; prefer the other one there.
    fwd_jump = np.where(np.all(fwd == 0, axis=-1), np.inf, np.abs(fwd[..., 2]))
    bwd_jump = np.where(np.all(bwd == 0, axis=-1), np.inf, np.abs(bwd[..., 2]))
    return np.where((fwd_jump <= bwd_jump)[..., None], fwd, bwd)


def corrupt(
    depth: npt.ArrayLike,
    K: npt.ArrayLike,
    rng: np.random.Generator,
    noise: KinectNoise = KinectNoise(),
    theta: npt.ArrayLike | None = None,
) -> npt.NDArray[np.float32]:
    """A clean metric depth image (0 = nothing seen) as a Kinect v1 would report it.

    Lateral jitter, axial noise, disparity quantisation, then dropouts (0) out of range and at
    grazing angles. The axial noise is drawn so that the total spread after quantisation is
    Nguyen's ``σz`` (his figures were measured on quantised output).
    """
    clean = np.asarray(depth, dtype=np.float64)
    h, w = clean.shape
    th = incidence_angles(clean, K) if theta is None else np.asarray(theta, dtype=np.float64)
    # Lateral: each pixel reports the depth seen a little off its own ray.
    sig_l = lateral_sigma(th, noise.lateral_px)
    rows = np.arange(h)[:, None] + np.rint(rng.normal(0.0, 1.0, (h, w)) * sig_l).astype(np.int64)
    cols = np.arange(w)[None, :] + np.rint(rng.normal(0.0, 1.0, (h, w)) * sig_l).astype(np.int64)
    rows, cols = np.clip(rows, 0, h - 1), np.clip(cols, 0, w - 1)
    z, th = clean[rows, cols], th[rows, cols]
    # Axial, with the quantisation's own spread (step²/12) taken out of the budget.
    step = z * z / (noise.focal_px * noise.baseline_m * noise.subpixel)
    sigma = np.sqrt(np.maximum(axial_sigma(z, th) ** 2 - step**2 / 12.0, 0.0))
    z = np.where(z > 0, z + rng.normal(0.0, 1.0, (h, w)) * sigma, 0.0)
    z = quantize(z, noise)
    # Dropouts: out of range, and ever more likely towards grazing incidence.
    ramp = (th - noise.grazing_start) / max(noise.grazing_full - noise.grazing_start, 1e-9)
    lost = rng.random((h, w)) < np.clip(ramp, 0.0, 1.0)
    lost |= (z < noise.min_range) | (z > noise.max_range)
    return np.where(lost, 0.0, z).astype(np.float32)
