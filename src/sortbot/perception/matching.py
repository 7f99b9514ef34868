"""Recognition by the set distance of eqs. 6-8, and descriptor correspondences for the pose.

A set of descriptors is summarised by its centroid and per-dimension standard deviation
(eq. 7); two sets are as far apart as the L1 distance (eq. 8) of their centroids plus that of
their deviations (eq. 6). Only the 1344 CSHOT values enter: the 9 frame values depend on the pose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.errors import PerceptionError
from sortbot.perception.kernels import kernel
from sortbot.perception.shot import DESCRIPTOR_LEN

Descriptors = npt.NDArray[np.float32]


@dataclass(frozen=True, eq=False)
class SetStats:
    centroid: npt.NDArray[np.float64]
    std: npt.NDArray[np.float64]
    count: int


def set_stats(descriptors: npt.ArrayLike) -> SetStats:
    """Centroid and per-dimension standard deviation of a descriptor set (eq. 7)."""
    d = np.asarray(descriptors)
    if d.ndim != 2 or d.shape[1] != DESCRIPTOR_LEN or len(d) == 0:
        raise PerceptionError(f"descriptor set must be (K>0, {DESCRIPTOR_LEN}), got {d.shape}")
    d = np.ascontiguousarray(d, dtype=np.float32 if d.dtype == np.float32 else np.float64)
    c, std = _moments(d)
    return SetStats(c, std, len(d))


@kernel
def _moments(
    d: npt.NDArray[np.floating],
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Per column, the mean and the standard deviation about it (eq. 7: 1/|A|, not
    1/(|A|-1)), in float64: numpy's ``mean(axis=0)`` of the rows, to the bit (each column's
    sum from 0.0, row after row, over the count), without its (K, 1344) temporaries."""
    k, m = d.shape
    c = np.zeros(m)
    dev = np.zeros(m)
    for i in range(k):
        for j in range(m):
            c[j] += np.float64(d[i, j])
    for j in range(m):
        c[j] /= k
    for i in range(k):
        for j in range(m):
            e = np.float64(d[i, j]) - c[j]
            dev[j] += e * e
    for j in range(m):
        dev[j] = math.sqrt(dev[j] / k)
    return c, dev


def l1(a: npt.ArrayLike, b: npt.ArrayLike) -> float:
    """L1 distance (eq. 8).

    >>> l1([1.0, 2.0], [0.0, 4.0])
    3.0
    """
    return float(np.abs(np.asarray(a, np.float64) - np.asarray(b, np.float64)).sum())


def set_distance(a: SetStats, b: SetStats) -> float:
    """D(A, B) = L1(C_A, C_B) + L1(std_A, std_B) (eq. 6)."""
    return l1(a.centroid, b.centroid) + l1(a.std, b.std)


def squared_norms(descriptors: npt.ArrayLike) -> npt.NDArray[np.float32]:
    """Each descriptor's squared L2 norm (float32), as :func:`nearest_descriptors` uses it."""
    d = np.asarray(descriptors, dtype=np.float32)
    out: npt.NDArray[np.float32] = (d * d).sum(1)
    return out


def support(descriptors: npt.ArrayLike) -> npt.NDArray[np.int64]:
    """The dimensions in which some descriptor of the set is non-zero. A CSHOT set has ~380 of
    its 1344: the colour bins of large Lab differences stay empty on an object of few colours,
    and they add nothing to a dot product with it (:func:`nearest_descriptors`)."""
    d = np.asarray(descriptors)
    return np.flatnonzero((d != 0).any(axis=0)).astype(np.int64)


def nearest_descriptors(
    scene: npt.ArrayLike,
    model: npt.ArrayLike,
    max_ratio: float = 1.0,
    norms2: npt.NDArray[np.float32] | None = None,
    columns: npt.NDArray[np.int64] | None = None,
) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64], npt.NDArray[np.float64]]:
    """For each scene descriptor, the nearest model descriptor (L2): (scene i, model j, dist).

    With ``max_ratio`` < 1, Lowe's ratio test keeps only distinctive matches. ``norms2``: the
    model's :func:`squared_norms`, when kept (a model's are computed once, not per cluster).
    ``columns``: the model's :func:`support`, with ``model`` given on those columns only (every
    other column of it is zero): the distances are the same, from a product ~3.5x smaller.
    """
    s = np.asarray(scene, dtype=np.float32)
    m = np.asarray(model, dtype=np.float32)
    if len(s) == 0 or len(m) == 0:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, np.zeros(0)
    mm = squared_norms(m) if norms2 is None else norms2
    ss = squared_norms(s)
    on = s if columns is None else np.ascontiguousarray(s[:, columns])
    d2 = ss[:, None] + mm[None, :]
    product = on @ m.T
    product *= 2.0
    d2 -= product  # ss + mm - 2 s.m, in place (the same numbers, two tables fewer)
    np.maximum(d2, 0.0, out=d2)
    i = np.arange(len(s))
    if max_ratio >= 1.0 or len(m) < 2:  # the nearest only
        j = np.argmin(d2, axis=1)
        return i.astype(np.int64), j.astype(np.int64), np.sqrt(d2[i, j]).astype(np.float64)
    part = np.argpartition(d2, 1, axis=1)[:, :2]
    pd = np.take_along_axis(d2, part, axis=1)
    order = np.argsort(pd, axis=1)
    part = np.take_along_axis(part, order, axis=1)
    pd = np.take_along_axis(pd, order, axis=1)
    keep = np.sqrt(pd[:, 0]) < max_ratio * np.sqrt(pd[:, 1])
    return i[keep].astype(np.int64), part[keep, 0].astype(np.int64), np.sqrt(pd[keep, 0])
