"""What every recognition stage of one frame reads: its object points, the table, the models,
the configuration, the camera's view (for free space and occlusion) and the stage clock."""

from __future__ import annotations

import functools
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Colors, Index, Points
from sortbot.perception.color import ColorTable
from sortbot.perception.config import PerceptionConfig
from sortbot.perception.models import ObjectModel
from sortbot.perception.pinhole import near_border, pixels
from sortbot.perception.plane import Plane
from sortbot.perception.pose import Pose
from sortbot.perception.verify import free_space_violation, occluded


class Clock:
    """Milliseconds per stage name, summed over laps. Each thread laps from its own last lap
    (or :meth:`resume`): the stages that threads run side by side (recognition) are summed over
    the threads, so they may add up to more than the frame's wall time."""

    def __init__(self) -> None:
        self.start = time.perf_counter()
        self.timings: dict[str, float] = {}
        self._last = threading.local()
        self._last.t = self.start
        self._lock = threading.Lock()

    def resume(self) -> None:
        """This thread's next lap counts from now (a worker starting, or the thread that
        waited for them going on)."""
        self._last.t = time.perf_counter()

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        since = getattr(self._last, "t", now)
        with self._lock:
            self.timings[name] = self.timings.get(name, 0.0) + (now - since) * 1000.0
        self._last.t = now


@dataclass(frozen=True)
class View:
    """The frame's depth image and intrinsics: what the camera saw at each pixel."""

    depth: npt.NDArray[np.floating]
    K: npt.NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Context:
    """One frame's recognition inputs (``points``/``colors``: the object cloud, camera frame)."""

    points: Points
    colors: Colors
    plane: Plane
    models: Sequence[ObjectModel]
    config: PerceptionConfig
    color_table: ColorTable
    clock: Clock
    view: View | None = None
    #: :meth:`sees_posed`'s answers, by (model, pose, scale): a frame's posed models are
    #: checked when recognition chooses them and again after splitting and merging
    _seen: dict[tuple[ObjectModel, Pose, float], float] = field(default_factory=dict, repr=False)

    def sees_through(self, posed: Points) -> float:
        """Free-space violation of posed model points (0 when there is no depth image)."""
        if self.view is None:
            return 0.0
        cfg = self.config
        return free_space_violation(
            posed,
            self.view.depth,
            self.view.K,
            cfg.free_space_margin,
            window=cfg.free_space_window,
        )

    def sees_posed(self, model: ObjectModel, pose: Pose, scale: float = 1.0) -> float:
        """:meth:`sees_through` of ``model`` posed at ``pose``, scaled by ``scale`` about its
        origin; worked out once per frame for each pose (the pose object itself, not its
        values, is the key: a hypothesis's pose is checked when it is chosen, and the
        detection that carries it again after splitting and merging)."""
        key = (model, pose, scale)
        seen = self._seen.get(key)
        if seen is None:
            seen = self.sees_through(pose.apply(model.cloud * scale))
            self._seen[key] = seen
        return seen

    def cut_by_border(self, pts: Points) -> bool:
        """Whether the image border cuts these points' object (0: no depth image)."""
        view = self.view
        return view is not None and near_border(*pixels(pts, view.K), view.depth.shape)

    def partial(self, idx: Index) -> Callable[[], bool]:
        """Whether part of the cluster ``idx`` is hidden (its measured size a lower bound):
        tested once, and only when a decision needs it."""
        view = self.view
        pts = self.points
        return functools.cache(lambda: view is not None and occluded(pts[idx], view.depth, view.K))


def never() -> bool:
    """The ``partial`` of a part split from a cluster: its size is what was measured."""
    return False
