"""The descriptor stage shared by modelling and recognition (Fig. 9): normals, ISS keypoints
plus a uniform subsample, CSHOT at each."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Index, Points, as_colors, as_points, unique
from sortbot.perception.errors import given
from sortbot.perception.iss import ISSParams, iss_keypoints, uniform_keypoints
from sortbot.perception.lrf import Frames
from sortbot.perception.normals import estimate_normals
from sortbot.perception.preprocess import voxel_grid
from sortbot.perception.shot import cshot


@dataclass(frozen=True)
class FeatureParams:
    resolution: float = 0.003  # voxel leaf of the object clouds (m)
    normal_radius: float = 0.01
    shot_radius: float = 0.03
    uniform_spacing: float = 0.012  # extra keypoints so eq. 6's statistics have enough samples
    max_keypoints: int = 160  # per cloud: big objects get a random subset (time and eq. 6 alike)
    large: float = 0.22  # objects at least this big (containers) are described at 3x the scale
    #: ISS looks for keypoints on the cloud's voxel grid of this leaf (0: on the cloud itself),
    #: its radii unchanged (6x and 4x ``resolution``); a keypoint is the cloud's point nearest
    #: the coarse one. At 2x the leaf a quarter of the points, each with a quarter of the
    #: neighbours: ISS took a third of the descriptor stage and gives ~1 keypoint in 6.
    iss_leaf: float = 0.006

    def for_size(self, size: float) -> FeatureParams:
        """The parameters for an object of this size (the same rule for models and scenes)."""
        if size < self.large:
            return self
        k = 3.0  # ~1/9 of the points: the detail a container needs
        return FeatureParams(
            k * self.resolution,
            k * self.normal_radius,
            k * self.shot_radius,
            k * self.uniform_spacing,
            self.max_keypoints // 2,  # a container fills any cap; half still gives eq. 6 enough
            self.large,
            k * self.iss_leaf,
        )


@dataclass(frozen=True, eq=False)
class Features:
    keypoints: Index  # indices into ``points``
    descriptors: npt.NDArray[np.float32]  # (K, 1344), rows with NaN dropped
    frames: Frames  # (K, 3, 3)
    points: Points  # the cloud described (the input, or its coarser voxel grid)


def describe(
    points: npt.ArrayLike,
    colors: npt.ArrayLike,
    params: FeatureParams = FeatureParams(),
    normals: Points | None = None,
) -> Features:
    """Keypoints (ISS with PCL's semantics + uniform) and their CSHOT descriptors."""
    pts = as_points(points)
    col = as_colors(colors, len(pts))
    if normals is None and params.resolution > FeatureParams().resolution:
        vp, vc = voxel_grid(pts, col, params.resolution)  # coarser scale for big objects
        pts, col = vp, given(vc, "the colours of the downsampled points")
    nrm = estimate_normals(pts, params.normal_radius) if normals is None else normals
    iss = _iss(pts, params)
    kp = unique(np.concatenate([iss, uniform_keypoints(pts, params.uniform_spacing)]))
    kp = kp.astype(np.int64)
    if len(kp) > params.max_keypoints:
        rng = np.random.default_rng(len(pts))  # deterministic per cloud
        kp = np.sort(rng.choice(kp, params.max_keypoints, replace=False))
    desc, frames = cshot(pts, col, nrm, kp, params.shot_radius)
    ok = np.isfinite(desc).all(axis=1)
    return Features(kp[ok], desc[ok], frames[ok], pts)


def _iss(pts: Points, params: FeatureParams) -> Index:
    """ISS keypoints (indices into ``pts``), found on the coarser grid ``params.iss_leaf``."""
    iss_params = ISSParams.for_resolution(params.resolution)
    if params.iss_leaf <= params.resolution or len(pts) == 0:
        return iss_keypoints(pts, iss_params)
    coarse, _ = voxel_grid(pts, None, params.iss_leaf)
    found = coarse[iss_keypoints(coarse, iss_params)]
    if len(found) == 0:
        return np.zeros(0, dtype=np.int64)
    # the cloud's point nearest each (a handful per object: a dense distance table is cheap)
    d2 = (found * found).sum(1)[:, None] - 2.0 * found @ pts.T + (pts * pts).sum(1)[None, :]
    return unique(np.argmin(d2, axis=1)).astype(np.int64)
