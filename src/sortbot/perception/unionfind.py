"""Union-find (disjoint sets) over ``0..n-1``, with path halving; a root is its set's smallest
member. The numba kernels (clustering) and the Python grouping of clusters and detections
share it."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from sortbot.perception.arrays import Index
from sortbot.perception.kernels import kernel


@kernel
def find(parent: Index, i: int) -> int:
    """The root of ``i``'s set (halving the path on the way)."""
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@kernel
def union(parent: Index, a: int, b: int) -> int:
    """Join the sets of ``a`` and ``b``; returns the root (the smaller of the two roots)."""
    ra, rb = find(parent, a), find(parent, b)
    lo, hi = min(ra, rb), max(ra, rb)
    parent[hi] = lo
    return lo


def sets_joined_by(n: int, pairs: Iterable[tuple[int, int]]) -> list[list[int]]:
    """The sets of ``0..n-1`` joined by ``pairs``, each in ascending order, ordered by their
    smallest member."""
    parent = np.arange(n, dtype=np.int64)
    for a, b in pairs:
        union(parent, a, b)
    out: dict[int, list[int]] = {}
    for i in range(n):
        out.setdefault(int(find(parent, i)), []).append(i)
    return list(out.values())
