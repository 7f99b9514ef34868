"""The pinhole camera model, the one place it is written: the intrinsic matrix and the
projection of camera-frame points to pixels (``u = fx x / z + cx``, ``v = fy y / z + cy``).

Simulation, perception and the scene check all project through :func:`project`; its inverse
for depth images is ``RGBDFrame.points`` (and perception's compiled ``front`` kernel).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

Coords = npt.NDArray[np.float64]


def intrinsic_matrix(
    intrinsics: tuple[float, float, float, float], scale: float = 1.0
) -> npt.NDArray[np.float64]:
    """The 3x3 matrix K of (fx, fy, cx, cy), for an image ``scale`` times the calibrated width.

    >>> intrinsic_matrix((525.0, 525.0, 319.5, 239.5), 0.5)[0].tolist()
    [262.5, 0.0, 159.75]
    """
    fx, fy, cx, cy = (float(c) * scale for c in intrinsics)
    return np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])


def project(points: npt.ArrayLike, K: npt.NDArray[np.float64]) -> tuple[Coords, Coords]:
    """Sub-pixel image coordinates (u, v) of (N, 3) camera-frame points; NaN where z <= 0.

    >>> u, v = project([[0.1, -0.2, 1.0], [0.0, 0.0, -1.0]], intrinsic_matrix((500, 500, 320, 240)))
    >>> u.tolist()[0], v.tolist()[0], bool(np.isnan(u[1]))
    (370.0, 140.0, True)
    """
    pts = np.atleast_2d(np.asarray(points, dtype=np.float64))
    z = np.where(pts[:, 2] > 0, pts[:, 2], np.nan)
    return K[0, 0] * pts[:, 0] / z + K[0, 2], K[1, 1] * pts[:, 1] / z + K[1, 2]
