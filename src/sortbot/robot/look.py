"""One view of the world: the camera frame, what perception made of it, and which simulated
object each perceived one is."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from sortbot.scene.model import SemanticMap
from sortbot.sensor.frame import RGBDFrame

#: A perceived object further than this from every simulated one has no ground-truth twin.
MATCH_RADIUS = 0.06


@dataclass(frozen=True)
class Look:
    """The ``index``-th look: the frame the camera saw, the perceived semantic map (perception's
    ids, which the dialogue uses) and ``to_world`` (perceived id -> the world's id)."""

    index: int
    frame: RGBDFrame
    perceived: SemanticMap
    to_world: Mapping[int, int]
    perception_s: float  # wall-clock seconds perception took

    @property
    def from_world(self) -> dict[int, int]:
        """The world's id -> perceived id, for the objects perception saw."""
        return {w: p for p, w in self.to_world.items()}


def match_to_world(
    perceived: SemanticMap, world: SemanticMap, radius: float = MATCH_RADIUS
) -> dict[int, int]:
    """Pair perceived objects with the world's by position, closest pairs first, each at most
    once and no further apart than ``radius`` (perceived id -> world id)."""
    pairs = sorted((math.dist(p.xyz, t.xyz), p.id, t.id) for p in perceived for t in world)
    out: dict[int, int] = {}
    used: set[int] = set()
    for d, pid, tid in pairs:
        if d > radius or pid in out or tid in used:
            continue
        out[pid] = tid
        used.add(tid)
    return out
