"""A round object whose lower half is hidden: the surface it stands on pins its sphere.

A ball in a bin behind the bin's front wall shows the camera only its top: a sphere fitted to
that cap is ill-determined (a 6.1 cm ball against a 0.42 m bin's wall came out 4.9 cm, its
fitted sphere floating 12 mm above the floor it lies on). A ball rests on what it stands on, so
its centre is a radius above it: fitted so, the cap's top and curvature give the radius.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Points
from sortbot.perception.geometry import Extent
from sortbot.perception.plane import Plane, plane_basis

#: A fitted sphere whose bottom floats more than this (m) above the surface is asked whether
#: it rests on it (fitted to objects seen whole, round ones float 2-3 mm: the table's band
#: cuts their lowest points and an apple's base is flat).
FLOAT = 0.006
#: ... when none of its points lie lower than this share of its radius below its centre (its
#: lower half is hidden: something in front of it, a container's wall, hides it).
LOWER = 0.25
#: The sphere resting on the surface is taken when it fits the cap about as closely as the
#: free one: its residual's RMS at most this factor of the free fit's, or this much more (m).
FIT_FACTOR = 1.5
FIT_SLACK = 0.0005
#: ... and its radius is at most this factor of the free fit's: a cap's curvature is not off
#: by half (a 6.1 cm ball behind a bin's wall: 1.27-1.29), while a ball lying on something,
#: its lower half hidden, is not the sphere twice its size resting on the table that a
#: shallow noisy cap may fit about as closely.
GROWTH = 1.5


def resting_sphere(pts: Points, plane: Plane, free: Extent) -> Extent:
    """``free`` (a sphere fitted to ``pts``, as ``geometry.sphere_extent`` gives it), or, when
    its lower half is hidden and it floats above ``plane``, the sphere resting on ``plane``
    that fits the points about as closely, if not much larger.

    >>> p = Plane((0.0, 0.0, 1.0), 0.0)
    >>> a = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    >>> e = np.linspace(0.3, 1.4, 8)
    >>> cap = np.array([[0.03 * np.cos(u) * np.cos(v), 0.03 * np.sin(u) * np.cos(v),
    ...                  0.03 + 0.03 * np.sin(v)] for u in a for v in e])
    >>> small = Extent((0.0, 0.0, 0.04), 0.05, 0.06, 0.05, 0.05)  # floats 15 mm
    >>> round(resting_sphere(cap, p, small).size, 4)
    0.06
    """
    n = np.array(plane.normal)
    c = np.array(free.center)
    r = free.size / 2
    ch = float(plane.heights(c[None])[0])
    h = plane.heights(pts)
    if ch - r <= FLOAT or float(h.min()) < ch - LOWER * r:
        return free
    e1, e2 = plane_basis(plane)
    # centre = foot + rad * n, foot on the plane: parameters (u, v, rad)
    foot0 = c - ch * n
    u, v, rad = 0.0, 0.0, max(float(h.max()) / 2, r)
    for _ in range(12):
        centre = foot0 + u * e1 + v * e2 + rad * n
        off = pts - centre
        dist = np.sqrt((off**2).sum(axis=1))
        dist = np.maximum(dist, 1e-9)
        res = dist - rad
        unit = off / dist[:, None]
        jac = np.stack([-(unit @ e1), -(unit @ e2), -(unit @ n) - 1.0], axis=1)
        step, *_ = np.linalg.lstsq(jac, -res, rcond=None)
        u, v, rad = u + float(step[0]), v + float(step[1]), rad + float(step[2])
        if float(np.abs(step).max()) < 1e-6:
            break
    centre = foot0 + u * e1 + v * e2 + rad * n
    rested = np.sqrt(((pts - centre) ** 2).sum(axis=1)) - rad
    freed = np.sqrt(((pts - c) ** 2).sum(axis=1)) - r
    rms_rest, rms_free = _rms(rested), _rms(freed)
    close = rms_rest <= max(FIT_FACTOR * rms_free, rms_free + FIT_SLACK)
    if not (r < rad <= GROWTH * r and close):
        return free
    x, y, z = (float(k) for k in centre)
    return Extent((x, y, z), 2 * rad, free.height, 2 * rad, 2 * rad, free.axis, free.normal)


def _rms(res: npt.NDArray[np.float64]) -> float:
    return float(np.sqrt(np.mean(res**2)))
