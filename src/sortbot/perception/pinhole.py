"""The pinhole projection of camera-frame points to pixels (``u = fx x / z + cx``,
``v = fy y / z + cy``); ``front`` holds its inverse for depth images."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points

Coords = npt.NDArray[np.float64]


def project(points: Points, K: npt.NDArray[np.float64]) -> tuple[Coords, Coords]:
    """Sub-pixel image coordinates (u, v) of (N, 3) points; NaN where z <= 0 (behind)."""
    z = np.where(points[:, 2] > 0, points[:, 2], np.nan)
    return K[0, 0] * points[:, 0] / z + K[0, 2], K[1, 1] * points[:, 1] / z + K[1, 2]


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
