"""The size bands a class is modelled at: its own bands (the sizes random scenes draw from)
and, over the rest of the sizes it is supported at (``ObjectClass.supported``), bands below,
above and across a wide gap between them, each narrow enough that its model, built at the
band's middle, is within ~19 % of either end (issue 15: a 6.5 cm cup, a 0.15 m ball).

A container's walls keep their height whatever its size, so a container model scaled to
another size has walls of the wrong height (the 0.36 m bin model scaled to a 0.42 m bin: 14 cm
walls for 12, and a 10 cm basket's fitted it better): above its own bands a container is
modelled at bands as narrow as its own (``CONTAINER_RATIO``), each within 5 % of either end.
Not below them: a container seen in part (the image border, what stands before it) is as
large as a smaller one, and bands below took usual ones for them on the outside scenes (a
0.24 m bin posed as 0.23 and refused, a 0.28 m tray as 0.25); the smallest are reached by the
scaled ICP from the lowest band (~20 %).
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
#: A container's bands beyond its own: high end over low end at most (its own are 1.07-1.08).
CONTAINER_RATIO = 1.1


def split(lo: float, hi: float, ratio: float = MAX_RATIO) -> list[Band]:
    """``lo``-``hi`` in as few bands of equal ratio as keep each within ``ratio``.

    >>> split(0.043, 0.06)
    [(0.043, 0.06)]
    >>> [(round(a, 4), round(b, 4)) for a, b in split(0.1, 0.2)]
    [(0.1, 0.1414), (0.1414, 0.2)]
    >>> split(0.065, 0.095)
    [(0.065, 0.095)]
    >>> len(split(0.32, 0.448, CONTAINER_RATIO))
    4
    """
    if hi <= lo:
        return []
    n = max(1, math.ceil(math.log(hi / lo) / math.log(ratio) - 1e-9))
    r = (hi / lo) ** (1.0 / n)
    ends = [lo * r**k for k in range(n)] + [hi]
    return [(ends[k], ends[k + 1]) for k in range(n)]


def extra_bands(own: Sequence[Band], supported: Band, ratio: float = MAX_RATIO) -> list[Band]:
    """The bands a class is modelled at besides its ``own``: from the lowest ``supported`` size
    up to them, from them up to the highest, and across each gap between them wider than
    ``MAX_GAP``, each ``split`` as narrow as ``ratio``.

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
    return [band for lo, hi in spans for band in split(lo, hi, ratio)]


def class_bands(
    sizes: Mapping[str, Band], supported: Band, container: bool = False
) -> list[tuple[Band, bool]]:
    """Every band a class is modelled at, each with whether it is one of its own ``sizes``
    (the rest: ``extra_bands``; a ``container``'s above its own only, as narrow as
    ``CONTAINER_RATIO``), smallest first."""
    own = sorted(sizes.values())
    if container:  # above its own bands only
        extra = split(own[-1][1], supported[1], CONTAINER_RATIO)
    else:
        extra = extra_bands(own, supported)
    return sorted([(b, True) for b in own] + [(b, False) for b in extra])
