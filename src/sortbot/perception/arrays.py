"""Shape checks at the boundary of every perception stage."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from sortbot.perception.errors import PerceptionError

Points = npt.NDArray[np.float64]  # (N, 3)
Colors = npt.NDArray[np.uint8]  # (N, 3)
Mask = npt.NDArray[np.bool_]
Index = npt.NDArray[np.int64]


def as_points(pts: npt.ArrayLike, name: str = "points", finite: bool = True) -> Points:
    """``pts`` as a contiguous (N, 3) float64 array; NaN/inf are refused when ``finite``."""
    a = np.ascontiguousarray(pts, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 3:
        raise PerceptionError(f"{name} must have shape (N, 3), got {a.shape}")
    if finite and not np.isfinite(a).all():
        raise PerceptionError(f"{name} contains NaN or infinite coordinates")
    return a


def as_colors(rgb: npt.ArrayLike, n: int, name: str = "colors") -> Colors:
    a = np.ascontiguousarray(rgb)
    if a.shape != (n, 3) or a.dtype != np.uint8:
        raise PerceptionError(f"{name} must be ({n}, 3) uint8, got {a.shape} {a.dtype}")
    return a


def positive(value: float, name: str) -> float:
    if not (np.isfinite(value) and value > 0):
        raise PerceptionError(f"{name} must be a positive number, got {value}")
    return float(value)


def unique(values: npt.ArrayLike) -> npt.NDArray[Any]:
    """The sorted distinct values of a 1-D array without NaN: ``np.unique``'s, which asks
    numpy.ma whether the array is masked, importing it (~40 ms of a fresh process's first
    frame); this sorts and keeps each first of equal neighbours, as ``np.unique`` does.

    >>> unique([3, 1, 3, 2]).tolist()
    [1, 2, 3]
    """
    s = np.sort(np.asarray(values).ravel())
    keep = np.ones(len(s), dtype=np.bool_)
    np.not_equal(s[1:], s[:-1], out=keep[1:])
    out: npt.NDArray[Any] = s[keep]
    return out


def percentile(values: npt.ArrayLike, q: float) -> float:
    """``np.percentile(values, q)`` (linear, its default) of a non-empty finite array, by one
    ``np.partition`` at the two ranks around it and numpy's own interpolation: the same value,
    without ``np.percentile``'s generality (~4x faster on a cluster's 3000 heights).

    >>> percentile([4.0, 1.0, 3.0, 2.0], 50.0)
    2.5
    """
    a = np.asarray(values, dtype=np.float64).ravel()
    n = len(a)
    at = (n - 1) * (float(q) / 100.0)
    lo = int(np.floor(at))
    hi = min(lo + 1, n - 1)
    part = np.partition(a, [lo, hi] if hi != lo else [lo])
    below, above = float(part[lo]), float(part[hi])
    gamma = at - lo
    step = above - below  # numpy's _lerp: from the nearer end
    return above - step * (1.0 - gamma) if gamma >= 0.5 else below + step * gamma


def median_rows(values: npt.ArrayLike) -> npt.NDArray[Any]:
    """``np.median(values, axis=0)`` of a non-empty (N, K) array without NaN, as np.median
    computes it (the mean of the middle one or two values of each column, from one
    ``np.partition``; float64 of integers, the input's own float type of floats), without its
    asking numpy.ma whether the result is masked (importing it in a fresh process).

    >>> median_rows([[1, 4], [3, 2], [2, 9], [8, 1]]).tolist()
    [2.5, 3.0]
    """
    a = np.asarray(values)
    mid = a.shape[0] // 2
    if a.shape[0] % 2:
        return np.asarray(np.partition(a, mid, axis=0)[mid : mid + 1].mean(axis=0))
    part = np.partition(a, [mid - 1, mid], axis=0)
    return np.asarray(part[mid - 1 : mid + 1].mean(axis=0))
