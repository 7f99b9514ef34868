"""The pipeline's parameters, one frozen value per stage group."""

from __future__ import annotations

from dataclasses import dataclass, field

from sortbot.perception.features import FeatureParams
from sortbot.perception.front import FrontParams
from sortbot.perception.verify import VerifyParams


@dataclass(frozen=True)
class PerceptionConfig:
    front: FrontParams = field(default_factory=FrontParams)  # pass-through ... clusters
    features: FeatureParams = field(default_factory=FeatureParams)
    verify: VerifyParams = field(default_factory=VerifyParams)
    candidates: int = 3  # at most this many shortlisted models are posed per cluster
    pose_threshold: float = 0.01
    free_space_margin: float = 0.01
    #: The pixels (square, odd) about a posed model point searched for a depth in front of it
    #: (``verify.free_space_violation``): 7, ~5 mm either side at 0.9 m. A model cloud is the
    #: union of its noisy views, ~3 mm fatter than the object on each side, and the camera
    #: loses an object's silhouette at grazing incidence: with 5 a carrot standing on its end
    #: (a third of its pixels outline) was seen through on 11 % of them, and missed.
    free_space_window: int = 7
    max_free_space: float = 0.1  # of a posed model's points may lie where the camera saw beyond
    good_start: float = 0.9  # a footprint pose this good needs no descriptor correspondences
    size_from_model: bool = True  # size from the fitted (scaled) model
    center_from_model: bool = True  # non-round objects' centre: the posed model's origin
    concavity: float = 0.2  # creases sharper than this split a cluster nothing explains
