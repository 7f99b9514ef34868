"""Paying the kernels' load (or, on a fresh install, compile) time before the first frame.

A fresh process loads each compiled numba kernel on its first call (and numba initialises its
typing registries on the very first): ~0.3 s spread over the first frame, or ~30 s of compiling
when no cache exists yet. :func:`warm_up` perceives a small synthetic table scene (a sphere and a
box, ray-cast with the Kinect's intrinsics and default mount), runs the touching-object
splitters on its points, and computes each model's derived data (eq. 7 statistics, search grid),
so that the first real frame costs what any other does. ``scripts/setup.sh`` calls it once to fill
the cache; ``sortbot run`` and the perception node start it in the background while they set
up (a one-shot ``sortbot perceive`` does not: beside its reading of the models it only
competed for the interpreter, see docs/perception.md).
"""

from __future__ import annotations

import contextlib
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence

import numpy as np

from sortbot.perception.cluster import color_split, convex_segments
from sortbot.perception.geometry import sphere_segments
from sortbot.perception.models import ObjectModel
from sortbot.perception.normals import estimate_normals
from sortbot.perception.pipeline import perceive
from sortbot.perception.pose import ransac_pose
from sortbot.sensor import KINECT_V1, RGBDFrame
from sortbot.workcell import TABLE
from sortbot.workcell.layout import KINECT_MOUNT

_MOUNT = KINECT_MOUNT
_TABLE_Z = TABLE.top


def synthetic_frame(
    ball: tuple[float, float] = (0.55, 0.05),
    cube: tuple[float, float] = (0.55, -0.17),
    width: int = 640,
    height: int = 480,
    seed: int = 0,
) -> RGBDFrame:
    """A table top with a red ball (8 cm) and a blue cube (6 cm) at these (x, y) of the robot
    frame, ray-cast exactly, with 1 mm depth noise."""
    fx, fy, cx, cy = KINECT_V1
    K = np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
    T = _MOUNT.robot_from_camera()
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    rays = np.stack([(u - cx) / fx, (v - cy) / fy, np.ones_like(u)], axis=-1).reshape(-1, 3)
    o, d = T[:3, 3], rays @ T[:3, :3].T  # in the robot frame; t is the camera depth
    t = np.full(len(d), np.inf)
    rgb = np.zeros((len(d), 3), np.uint8)
    with np.errstate(divide="ignore", invalid="ignore"):
        tt = (_TABLE_Z - o[2]) / d[:, 2]  # the table top
        hit = o + tt[:, None] * d
        on = (tt > 0) & (hit[:, 0] > 0.1) & (hit[:, 0] < 1.0) & (np.abs(hit[:, 1]) < 0.6)
    t[on], rgb[on] = tt[on], (150, 120, 90)
    centre, r = np.array([ball[0], ball[1], _TABLE_Z + 0.04]), 0.04
    oc = o - centre
    b = d @ oc
    disc = b * b - (d * d).sum(1) * (oc @ oc - r * r)
    with np.errstate(invalid="ignore"):
        ts = (-b - np.sqrt(disc)) / (d * d).sum(1)
    near = (disc > 0) & (ts > 0) & (ts < t)
    t[near], rgb[near] = ts[near], (200, 30, 30)
    lo = np.array([cube[0] - 0.03, cube[1] - 0.03, _TABLE_Z])
    hi = np.array([cube[0] + 0.03, cube[1] + 0.03, _TABLE_Z + 0.06])
    with np.errstate(divide="ignore", invalid="ignore"):
        a, c = (lo - o) / d, (hi - o) / d
    enter = np.nanmax(np.minimum(a, c), axis=1)
    leave = np.nanmin(np.maximum(a, c), axis=1)
    box = (enter < leave) & (enter > 0) & (enter < t)
    t[box], rgb[box] = enter[box], (30, 60, 200)
    depth = np.where(np.isfinite(t), t, 0.0)
    depth += np.random.default_rng(seed).normal(0.0, 0.001, depth.shape) * (depth > 0)
    return RGBDFrame(
        rgb=rgb.reshape(height, width, 3),
        depth=depth.reshape(height, width).astype(np.float32),
        K=K,
        mount=_MOUNT,
    )


#: What a wait on the kernels is, told when it lasts (a fresh install compiles them).
PREPARING = (
    "preparing the perception kernels (compiled once per installation, ~30 s the first time)"
)


@contextlib.contextmanager
def announced(
    say: Callable[[str], None] | None,
    message: str = PREPARING,
    after: float = 2.0,
    quiet: threading.Event | None = None,
) -> Iterator[None]:
    """Tell ``say`` once what is happening if the block is still running after ``after`` s
    (and nobody set ``quiet`` meanwhile: no one waits for it any more)."""
    done = threading.Event()

    def announce() -> None:
        if not done.wait(after) and say is not None and not (quiet and quiet.is_set()):
            say(message)

    watcher = threading.Thread(target=announce, daemon=True)
    watcher.start()
    try:
        yield
    finally:
        done.set()


def warm_up(
    models: Sequence[ObjectModel],
    say: Callable[[str], None] | None = None,
    after: float = 2.0,
    cancel: threading.Event | None = None,
) -> float:
    """Load every perception kernel and each model's derived data; returns the seconds taken.
    If it is still working after ``after`` seconds, ``say`` is told once what it is doing.
    ``cancel``: stop at the next step (and say nothing)."""
    start = time.perf_counter()
    stop = cancel or threading.Event()
    with announced(say, after=after, quiet=stop):
        for m in models:  # eq. 7 statistics and ICP grids, computed once per model
            if stop.is_set():
                return time.perf_counter() - start
            m.stats()
            _ = m.grid
        if stop.is_set():
            return time.perf_counter() - start
        result = perceive(synthetic_frame(), models)
        pts = result.points[:: max(1, len(result.points) // 2000)]
        if len(pts) >= 10 and not stop.is_set():  # the touching-object splitters' kernels
            convex_segments(pts, estimate_normals(pts, 0.01), 0.008)
            sphere_segments(pts)
            color_split(result.colors[:: max(1, len(result.colors) // 2000)])
            # the descriptor pose's RANSAC, which this scene's sphere and box need no more of
            ransac_pose(pts[:50], pts[:50], 0.01)
    return time.perf_counter() - start


class Warming:
    """:func:`warm_up` on a daemon thread, silent (a frame perceived meanwhile waits for the
    kernels it needs, never for all of them: wrap that frame in :func:`announced`). :meth:`stop` before the process ends: it is never left
    inside a kernel while the interpreter exits."""

    def __init__(self, models: Sequence[ObjectModel]) -> None:
        self._cancel = threading.Event()
        self._thread = threading.Thread(
            target=warm_up, args=(models, None, 2.0, self._cancel), daemon=True, name="warm-up"
        )
        self._thread.start()

    def stop(self) -> None:
        """Cancel what is left and wait for the step under way."""
        self._cancel.set()
        self._thread.join()

    def wait(self) -> None:
        """Wait until it is done."""
        self._thread.join()


def main() -> int:
    """``python -m sortbot.perception.warmup``: fill the kernel cache (``scripts/setup.sh``)."""
    from sortbot.perception.errors import PerceptionError
    from sortbot.perception.models import load_models

    try:
        seconds = warm_up(load_models(), lambda m: print(m, flush=True), after=0.0)
    except PerceptionError as err:
        print(f"perception warm-up: {err}", file=sys.stderr)
        return 1
    print(f"perception kernels ready ({seconds:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
