"""A round object whose lower half is hidden rests on what it stands on (support.py)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pytest

from sortbot.perception.geometry import sphere_extent
from sortbot.perception.plane import Plane
from sortbot.perception.support import resting_sphere

TABLE = Plane((0.0, 0.0, 1.0), 0.0)


def _cap(radius: float, centre_height: float, lowest: float, seed: int) -> npt.NDArray[np.float64]:
    """Points on the side of a sphere above the table that faces the camera (at -x, above),
    only those higher than ``lowest`` (m above the table), with 2 mm noise: a few hundred
    points, as a Kinect sees a ball at 0.9 m."""
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(1500, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    d = d[d[:, 0] < -0.3]
    pts = np.array([0.0, 0.0, centre_height]) + radius * d
    pts = pts[pts[:, 2] > lowest]
    out: npt.NDArray[np.float64] = pts + rng.normal(scale=0.002, size=pts.shape)
    return out


@pytest.mark.parametrize("seed", [1, 2])
def test_a_ball_whose_lower_half_a_wall_hides_is_sized_by_what_it_rests_on(seed: int) -> None:
    """A 6.1 cm ball in a bin, its lower half behind the bin's front wall (containers_beyond
    1003): the sphere fitted to its top comes out 12-14 % small, floating 6-7 mm; resting on
    the floor it is its size."""
    pts = _cap(0.0305, 0.0305, 0.034, seed)
    free = sphere_extent(pts, TABLE)
    assert free.size < 0.9 * 0.061  # what was reported
    rested = resting_sphere(pts, TABLE, free)
    assert abs(rested.size - 0.061) < 0.003
    assert abs(rested.center[2] - 0.0305) < 0.002


def test_a_ball_seen_down_to_the_table_keeps_its_own_fit() -> None:
    """Seen below its centre, the fit is pinned by the points: nothing changes."""
    pts = _cap(0.0305, 0.0305, 0.008, 0)
    free = sphere_extent(pts, TABLE)
    assert resting_sphere(pts, TABLE, free) == free


def test_a_ball_lying_on_something_is_not_pulled_down_to_the_table() -> None:
    """A ball on top of another object floats above the table: the sphere resting on the
    table would fit its cap far worse than its own, so its own is kept."""
    pts = _cap(0.0305, 0.07, 0.075, 0)
    free = sphere_extent(pts, TABLE)
    assert resting_sphere(pts, TABLE, free) == free
    assert abs(free.size - 0.061) < 0.006
