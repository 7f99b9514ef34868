"""Hypothesis generation and verification (Section IV-B-2's optional post-processing).

A hypothesis says "this cluster is an instance of that model, at that pose". It is kept only
when the cluster's own colour is one the model comes in, its measured size is near the
model's, and the posed model cloud explains the cluster (ICP fitness and residual). Clusters
whose accepted hypotheses name the same label and overlap in space are one object: merged.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sortbot.perception.models import ObjectModel
from sortbot.perception.pose import Pose


@dataclass(frozen=True)
class VerifyParams:
    size_ratio: tuple[float, float] = (0.8, 1.25)  # measured / model size
    min_fitness: float = 0.6  # fraction of cluster points near the posed model
    max_rmse: float = 0.006  # m
    check_color: bool = True


@dataclass(frozen=True, eq=False)
class Hypothesis:
    clusters: tuple[int, ...]
    model: ObjectModel
    pose: Pose | None
    distance: float  # eq. 6
    fitness: float
    rmse: float


def plausible(model: ObjectModel, color: str, size: float, params: VerifyParams) -> bool:
    """Colour and size consistency of a cluster with a model (before any pose work)."""
    lo, hi = params.size_ratio
    if not lo <= size / model.size <= hi:
        return False
    return not (params.check_color and model.colors and color not in model.colors)


def accept(h: Hypothesis, params: VerifyParams) -> bool:
    """Geometric verification of a posed hypothesis."""
    return h.fitness >= params.min_fitness and h.rmse <= params.max_rmse


def merge_groups(
    labels: Sequence[str], centres: Sequence[np.ndarray], sizes: Sequence[float]
) -> list[list[int]]:
    """Groups of clusters that are one object: same label, centres closer than half its size."""
    n = len(labels)
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if labels[i] != labels[j]:
                continue
            limit = 0.5 * max(sizes[i], sizes[j])
            if np.linalg.norm(np.asarray(centres[i]) - np.asarray(centres[j])) < limit:
                parent[find(j)] = find(i)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    return list(groups.values())
