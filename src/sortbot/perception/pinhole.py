"""Pixels of camera-frame points and the image border, on :mod:`sortbot.sensor.pinhole`'s
projection; ``front`` holds its inverse for depth images."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points
from sortbot.sensor.pinhole import project


def pixels(
    points: Points, K: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]:
    """The pixel (column u, row v) each point falls in, rounded to the nearest (z must be > 0)."""
    u, v = project(points, K)
    return np.rint(u).astype(np.int64), np.rint(v).astype(np.int64)


#: How near the image border (px) a cluster's pixels come when the border cuts the object:
#: the 3 mm voxel grid's centroids and the 8 mm band above the table keep them a few pixels in.
BORDER_MARGIN = 8


def near_border(
    u: npt.NDArray[np.int64],
    v: npt.NDArray[np.int64],
    shape: tuple[int, ...],
    margin: int = BORDER_MARGIN,
) -> bool:
    """Whether pixels (u, v) of an image of ``shape`` (rows, columns) reach the border."""
    h, w = shape[:2]
    return bool(
        len(u)
        and (
            u.min() <= margin
            or v.min() <= margin
            or u.max() >= w - 1 - margin
            or v.max() >= h - 1 - margin
        )
    )
