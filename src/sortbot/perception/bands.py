"""The size bands a class is modelled at: its own bands (the sizes random scenes draw from)
and, over the rest of the sizes it is supported at (``ObjectClass.supported``), bands below,
above and across a wide gap between them, each narrow enough that its model, built at the
band's middle, is within ~19 % of either end (issue 15: a 6.5 cm cup, a 0.15 m ball).

Containers are modelled at their own bands only (``simviews.model_specs``): bands beyond them,
kept out of another same-coloured container's, took two containers holding things on the
outside scenes for the band below (a 0.28 m brown box as 0.222; docs/perception.md, Session
12).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

Band = tuple[float, float]

#: A band's high end over its low end at most: its middle then within 19 % of both ends, as
#: far as the scaled ICP may scale a model (``Posing.max_scale``, 0.2).
MAX_RATIO = 1.47
#: A gap between two of a class's bands wider than this (ratio) gets a band of its own: a
#: ball's 0.065-0.095 (an apple's 0.068-0.085 is near enough to either band).
MAX_GAP = 1.25


def split(lo: float, hi: float) -> list[Band]:
    """``lo``-``hi`` in as few bands of equal ratio as keep each within ``MAX_RATIO``.

    >>> split(0.043, 0.06)
    [(0.043, 0.06)]
    >>> [(round(a, 4), round(b, 4)) for a, b in split(0.1, 0.2)]
    [(0.1, 0.1414), (0.1414, 0.2)]
    >>> split(0.065, 0.095)
    [(0.065, 0.095)]
    """
    if hi <= lo:
        return []
    n = max(1, math.ceil(math.log(hi / lo) / math.log(MAX_RATIO) - 1e-9))
    r = (hi / lo) ** (1.0 / n)
    ends = [lo * r**k for k in range(n)] + [hi]
    return [(ends[k], ends[k + 1]) for k in range(n)]


def extra_bands(own: Sequence[Band], supported: Band) -> list[Band]:
    """The bands a class is modelled at besides its ``own``: from the lowest ``supported`` size
    up to them, from them up to the highest, and across each gap between them wider than
    ``MAX_GAP``, each ``split`` as narrow as ``MAX_RATIO``.

    >>> extra_bands([(0.060, 0.068), (0.085, 0.095)], (0.043, 0.133))
    [(0.043, 0.06), (0.095, 0.133)]
    >>> extra_bands([(0.055, 0.065), (0.095, 0.105)], (0.039, 0.147))
    [(0.039, 0.055), (0.065, 0.095), (0.105, 0.147)]
    >>> extra_bands([(0.15, 0.165), (0.185, 0.2)], (0.107, 0.2))
    [(0.107, 0.15)]
    """
    bands = sorted(own)
    low, high = supported
    spans = [(low, bands[0][0])]
    spans += [(a[1], b[0]) for a, b in itertools.pairwise(bands) if b[0] > MAX_GAP * a[1]]
    spans.append((bands[-1][1], high))
    return [band for lo, hi in spans for band in split(lo, hi)]


def class_bands(sizes: Mapping[str, Band], supported: Band) -> list[tuple[Band, bool]]:
    """Every band a class is modelled at, each with whether it is one of its own ``sizes``
    (the rest: ``extra_bands``), smallest first."""
    own = sorted(sizes.values())
    return sorted([(b, True) for b in own] + [(b, False) for b in extra_bands(own, supported)])
