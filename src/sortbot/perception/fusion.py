"""Several frames of a still scene made into one: the per-pixel median of the valid depths and
of the colours. The Kinect's depth noise is independent from frame to frame, so the median of
3-5 frames keeps an object whose points one noisy frame breaks up, and drops the speckles a
single frame makes up; a pixel valid in fewer than half the frames stays invalid."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TypeVar

import numpy as np
import numpy.typing as npt

from sortbot.perception.errors import PerceptionError
from sortbot.sensor import RGBDFrame

T = TypeVar("T", bound=np.generic)


def fuse(frames: Sequence[RGBDFrame]) -> RGBDFrame:
    """The median frame of ``frames`` (same camera, same mount, same size)."""
    if not frames:
        raise PerceptionError("no frames to fuse")
    first = frames[0]
    for f in frames[1:]:
        if f.depth.shape != first.depth.shape or not np.array_equal(f.K, first.K):
            raise PerceptionError("frames to fuse must come from one camera (size, intrinsics)")
        if f.mount != first.mount:
            raise PerceptionError("frames to fuse must come from one camera mount")
    if len(frames) == 1:
        return first
    layers = []
    for f in frames:
        d = f.depth.astype(np.float32)
        layers.append(np.where(np.isfinite(d) & (d > 0), d, np.float32(np.inf)))
    count = sum((d < np.inf).astype(np.int64) for d in layers)
    ordered = np.stack(_sorted(layers))  # invalid (inf) after every valid depth
    lo = np.maximum(count - 1, 0) // 2  # the middle valid depth(s) of each pixel
    hi = np.minimum(count // 2, len(frames) - 1)
    mid = 0.5 * (
        np.take_along_axis(ordered, lo[None], axis=0)[0]
        + np.take_along_axis(ordered, hi[None], axis=0)[0]
    )
    fused = np.where((count * 2 >= len(frames)) & (count > 0), mid, 0.0).astype(np.float32)
    rgb = _sorted([f.rgb for f in frames])[len(frames) // 2]
    return RGBDFrame(rgb=rgb, depth=fused, K=first.K, mount=first.mount)


def _sorted(layers: Sequence[npt.NDArray[T]]) -> list[npt.NDArray[T]]:
    """The arrays sorted element by element (odd-even transposition: n passes of min/max,
    ~20x faster than ``np.sort`` along a short first axis)."""
    out = list(layers)
    for step in range(len(out)):
        for i in range(step % 2, len(out) - 1, 2):
            out[i], out[i + 1] = np.minimum(out[i], out[i + 1]), np.maximum(out[i], out[i + 1])
    return out
