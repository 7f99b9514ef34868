"""Values the recognition stages hand each other: a cluster's outcome and its candidates."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sortbot.perception.arrays import Points
from sortbot.perception.geometry import Extent
from sortbot.perception.models import ObjectModel
from sortbot.perception.pose import Pose
from sortbot.perception.verify import Hypothesis


@dataclass(frozen=True, eq=False)
class Detection:
    """One cluster's outcome: accepted (``label`` set) or rejected (``label`` None)."""

    clusters: tuple[int, ...]
    label: str | None
    shape: str
    color: str
    size: float
    center: tuple[float, float, float]  # camera frame
    distance: float = float("nan")
    fitness: float = 0.0
    rmse: float = float("inf")
    pose: Pose | None = None
    model: ObjectModel | None = None
    #: Where its descriptors were computed (camera frame).
    keypoints: Points = field(default_factory=lambda: np.zeros((0, 3)))
    scale: float = 1.0  # of the model, as fitted


@dataclass(frozen=True)
class Candidate:
    """A model whose colour and size band fit a cluster, with its eq. 6 set distance."""

    distance: float  # eq. 6
    model: ObjectModel
    extent: Extent  # the cluster's measured extent this model is compared with
    delta_e: float  # colour difference to the model's
    color_name: str  # the colour name the model gives it


@dataclass(frozen=True)
class Verified:
    """A posed candidate that passed verification, with its score (lower is better)."""

    score: float
    hypothesis: Hypothesis
    extent: Extent
    color_name: str
    unusual: float = 0.0  # verify.unusual: what its size adds against another class's
