"""The robot's belief about the scene: the semantic map in canonical terms.

Names and colours are canonicalised through the bilingual lexicon (``苹果`` -> ``apple``), big/small
is derived per name (contracts §1: relative among objects of the same name), containers are the
names the case base (or the lexicon's container category) knows as destinations, and each object
knows the container it lies in, if any.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Literal

from sortbot.language.base import Location, Vocabulary
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.outlines import Looks, looks_of
from sortbot.scene.model import SemanticMap

SizeClass = Literal["big", "small"]
#: Two sizes of one name count as different classes when the larger exceeds the smaller by this.
SIZE_GAP = 1.15
#: Two positions closer than this (metres) along a spatial word's axis are a tie.
TIE = 0.005


@dataclass(frozen=True)
class Thing:
    """One object of the belief."""

    id: int
    name: str
    color: str
    size_class: SizeClass | None
    xyz: tuple[float, float, float]
    size: float
    container: bool
    inside: int | None  # id of the container it lies in
    label: str = ""  # the map's own word for it ("crate"), for replies; ``name`` is canonical
    #: the colour a general word names it by when ``color`` is a shade the scene keeps apart
    #: ("teal" and "turquoise" cups: "the cyan cup" is either); "" when ``color`` is that word
    hue: str = ""
    #: the outlines it is known to have and those not known (``reasoning.outlines``)
    looks: Looks = field(default_factory=Looks)

    @property
    def distance(self) -> float:
        return math.hypot(self.xyz[0], self.xyz[1])


@dataclass(frozen=True)
class Belief:
    things: tuple[Thing, ...]

    def get(self, thing_id: int) -> Thing:
        for t in self.things:
            if t.id == thing_id:
                return t
        raise KeyError(thing_id)

    @property
    def containers(self) -> tuple[Thing, ...]:
        return tuple(t for t in self.things if t.container)

    @property
    def items(self) -> tuple[Thing, ...]:
        return tuple(t for t in self.things if not t.container)

    @property
    def names(self) -> frozenset[str]:
        return frozenset(t.name for t in self.things)

    @property
    def colors(self) -> frozenset[str]:
        """Every colour word the belief answers to: the things' colours and their hues."""
        return frozenset(c for t in self.things for c in (t.color, t.hue) if c)

    def on_platform(self) -> tuple[Thing, ...]:
        return tuple(t for t in self.items if t.inside is None)

    def inside(self, container_id: int) -> tuple[Thing, ...]:
        return tuple(t for t in self.items if t.inside == container_id)


def vocabulary(belief: Belief) -> Vocabulary:
    """The words the belief gives meaning to, for the language layer's slot extraction."""
    return Vocabulary(
        names=belief.names,
        containers=frozenset(t.name for t in belief.containers),
        colors=belief.colors,
        described=frozenset(
            (t.name, value)
            for t in belief.things
            for value in (t.color, t.hue, t.size_class)
            if value
        ),
        single=frozenset(
            n
            for n, k in Counter(t.name for t in (*belief.containers, *belief.on_platform())).items()
            if k == 1
        ),
        labels=frozenset((t.label, t.name) for t in belief.things if t.label not in ("", t.name)),
    )


def size_classes(sizes: dict[int, float]) -> dict[int, SizeClass | None]:
    """Split one name's objects into big and small at the largest relative gap.

    >>> size_classes({1: 0.09, 2: 0.065, 3: 0.066})
    {1: 'big', 2: 'small', 3: 'small'}
    >>> size_classes({1: 0.07})
    {1: None}
    """
    if len(sizes) < 2:
        return {i: None for i in sizes}
    ordered = sorted(sizes.items(), key=lambda kv: kv[1])
    best_ratio, cut = 1.0, 0
    for k in range(1, len(ordered)):
        low = max(ordered[k - 1][1], 1e-6)
        ratio = ordered[k][1] / low
        if ratio > best_ratio:
            best_ratio, cut = ratio, k
    if best_ratio < SIZE_GAP:
        return {i: None for i in sizes}
    ranked: dict[int, SizeClass | None] = {
        i: ("big" if rank >= cut else "small") for rank, (i, _) in enumerate(ordered)
    }
    return {i: ranked[i] for i in sorted(ranked)}


def build_belief(smap: SemanticMap, lexicon: Lexicon, container_names: Iterable[str]) -> Belief:
    """Canonicalise a semantic map into a :class:`Belief`."""
    known_containers = set(container_names)
    keys = {o.id: lexicon.canonical(o.name, "names") for o in smap}
    split = _names(smap, lexicon, keys)  # a container keeps the key the case base knows it by
    names = {i: keys[i] if keys[i] in known_containers else n for i, n in split}
    colors, hues = _colors(smap, lexicon)
    by_name: dict[str, dict[int, float]] = {}
    for o in smap:
        by_name.setdefault(names[o.id], {})[o.id] = o.size
    classes: dict[int, SizeClass | None] = {}
    for group in by_name.values():
        classes.update(size_classes(group))
    containers = [o for o in smap if keys[o.id] in known_containers]
    things = []
    for o in smap:
        is_container = keys[o.id] in known_containers
        inside = None
        if not is_container:
            for c in containers:
                if math.hypot(o.x - c.x, o.y - c.y) < c.size / 2:
                    inside = c.id
                    break
        things.append(
            Thing(
                id=o.id,
                name=names[o.id],
                color=colors[o.id],
                size_class=classes[o.id],
                xyz=o.xyz,
                size=o.size,
                container=is_container,
                inside=inside,
                label=o.name,
                hue=hues.get(o.id, ""),
                looks=looks_of(names[o.id], o.shape, o.size),
            )
        )
    return Belief(tuple(things))


def _names(smap: SemanticMap, lexicon: Lexicon, keys: dict[int, str]) -> list[tuple[int, str]]:
    """Each object's name as a canonical key (``苹果`` -> ``apple``), except where the scene's own
    values hold two names the lexicon merges (``橙子`` and ``橘子``, both ``orange``): the scene
    tells them apart, so each keeps its own word; with one of them alone the merge stands."""
    said: dict[int, str] = {}
    for o in smap:  # a word of the lexicon's own; "grapes" beside "grape" is one word
        raw = o.name.strip().lower()
        direct = any(lexicon.lookup(raw, lang, "names") for lang in ("en", "zh"))
        said[o.id] = raw if direct else keys[o.id]
    meanings = _meanings(keys, said)
    return [(i, key if len(meanings[key]) < 2 else said[i]) for i, key in keys.items()]


def _meanings(keys: dict[int, str], said: dict[int, str]) -> dict[str, set[str]]:
    """For each canonical key, the scene's own words that map to it (two or more: the scene
    keeps them apart)."""
    meanings: dict[str, set[str]] = {}
    for i, key in keys.items():
        meanings.setdefault(key, set()).add(said[i])
    return meanings


def _colors(smap: SemanticMap, lexicon: Lexicon) -> tuple[dict[int, str], dict[int, str]]:
    """Each object's colour as a canonical key (``红色`` -> ``red``), except where the scene
    names two shades of one colour ("teal" and "turquoise", "scarlet" and "red"): the scene's
    values decide, so each keeps its own word, with the key as its hue unless a thing of the
    plain colour is there (then "red" names that one)."""
    keys = {o.id: lexicon.canonical(o.color, "colors") for o in smap}
    said: dict[int, str] = {}
    for o in smap:
        raw = o.color.strip().lower()
        said[o.id] = raw if raw != keys[o.id] and lexicon.is_shade(raw) else keys[o.id]
    meanings = _meanings(keys, said)
    colors: dict[int, str] = {}
    hues: dict[int, str] = {}
    for i, key in keys.items():
        if len(meanings[key]) < 2:
            colors[i] = key
            continue
        colors[i] = said[i]
        if said[i] != key and key not in meanings[key]:
            hues[i] = key
    return colors, hues


#: Two objects whose centres differ by more than this along a row's axis are in different rows.
ROW_GAP = 0.05
_AXIS: dict[str, Callable[[Thing], float]] = {
    "left": lambda t: -t.xyz[1],
    "right": lambda t: t.xyz[1],
    "front": lambda t: t.xyz[0],
    "back": lambda t: -t.xyz[0],
    "nearest": lambda t: t.distance,
    "farthest": lambda t: -t.distance,
}


def on_side(things: tuple[Thing, ...], side: Location) -> tuple[Thing, ...]:
    """The things in the ``side`` half of where they stand ("what's on the left?"): beyond
    the middle of their spread along that side's axis; () for a word that is no side.

    >>> t = lambda i, y: Thing(i, "cup", "red", None, (0.4, y, 0.7), 0.07, False, None)
    >>> [x.id for x in on_side((t(1, 0.3), t(2, 0.0), t(3, -0.3)), "left")]
    [1]
    """
    if side not in ("left", "right", "front", "back") or not things:
        return ()
    key = _AXIS[side]
    values = [key(t) for t in things]
    middle = (min(values) + max(values)) / 2
    return tuple(t for t, v in zip(things, values, strict=True) if v < middle - TIE)


def on_side_of(
    things: tuple[Thing, ...], side: Location, table: tuple[Thing, ...]
) -> tuple[Thing, ...]:
    """The things in the ``side`` half of the ``table`` (every thing where they stand): "how
    many black ones are at the front?" with the one black thing at the back is none. When the
    table has no such half (all in one line), the half of the things' own spread, or all of
    them when they stand in one line too.

    >>> t = lambda i, x: Thing(i, "cup", "red", None, (x, 0.0, 0.7), 0.07, False, None)
    >>> table = (t(1, 0.3), t(2, 0.3), t(3, 0.6))
    >>> [x.id for x in on_side_of(table[2:], "front", table)]
    []
    >>> [x.id for x in on_side_of(table[:2], "front", table)]
    [1, 2]
    """
    half = on_side(table, side)
    if half:
        ids = {t.id for t in half}
        return tuple(t for t in things if t.id in ids)
    return on_side(things, side) or things


def rows(candidates: tuple[Thing, ...], side: Location) -> list[tuple[Thing, ...]]:
    """The rows of the candidates, the one at ``side`` first: front/back/middle group by x
    (rows across the table), left/right by y (columns); a gap over ROW_GAP starts a new row.

    >>> t = lambda i, x, y: Thing(i, "apple", "red", None, (x, y, 0.7), 0.07, False, None)
    >>> [[a.id for a in r] for r in rows((t(1, .35, .1), t(2, .36, -.1), t(3, .5, 0)), "back")]
    [[3], [1, 2]]
    """
    if side in ("left", "right"):
        axis = _AXIS[side]
    elif side in ("back", "farthest"):
        axis = _AXIS["back"]
    else:
        axis = _AXIS["front"]
    ordered = sorted(candidates, key=axis)
    out: list[list[Thing]] = []
    for t in ordered:
        if out and axis(t) - axis(out[-1][-1]) <= ROW_GAP:
            out[-1].append(t)
        else:
            out.append([t])
    return [tuple(sorted(r, key=lambda t: t.id)) for r in out]


def in_row(
    candidates: tuple[Thing, ...], side: Location, rank: int | None = None
) -> tuple[Thing, ...]:
    """The candidates in the row a phrase names: "the front row", "the second row", "the
    middle row" (only when there are three or more rows, its centre one). () when none."""
    found = rows(candidates, side)
    if side == "middle":
        return found[len(found) // 2] if len(found) >= 3 and len(found) % 2 else ()
    k = (rank or 1) - 1
    return found[k] if 0 <= k < len(found) and (len(found) > 1 or rank is None) else ()


def select_place(
    candidates: tuple[Thing, ...],
    location: Location,
    count: int,
    rank: int | None = None,
    also: Location | None = None,
) -> tuple[Thing, ...]:
    """The ``count`` candidates a place picks out: a direction, optionally a second one
    ("front left": the best in both together), or the ``rank``-th along the direction
    ("the second from the left"). "Far left" is "left": the first along it. () when the
    place does not separate the candidates."""
    if location == "ends" and (rank is not None or also is not None):
        return ()  # "the second at each end" picks nothing
    if rank is not None:
        if location == "middle" or rank < 1 or rank - 1 + count > len(candidates):
            return ()
        key = _AXIS[location]
        ordered = sorted(candidates, key=key)
        chosen = ordered[rank - 1 : rank - 1 + count]
        lo, hi = rank - 1, rank - 1 + count
        if lo > 0 and abs(key(ordered[lo]) - key(ordered[lo - 1])) < TIE:
            return ()
        if hi < len(ordered) and abs(key(ordered[hi]) - key(ordered[hi - 1])) < TIE:
            return ()
        return tuple(chosen)
    if also is None or also == location or location == "middle" or also == "middle":
        return select_by_location(
            candidates, also if location == "middle" and also else location, count
        )
    # two directions: the candidates nearest that corner, i.e. furthest along the diagonal
    # (in metres, so a red can 14 cm further back and 1 cm less to the left is "back left")
    first, second = _AXIS[location], _AXIS[also]
    score = {t.id: first(t) + second(t) for t in candidates}
    ordered = sorted(candidates, key=lambda t: (score[t.id], first(t)))
    if count > len(ordered):
        return ()
    if count < len(ordered) and score[ordered[count].id] - score[ordered[count - 1].id] < TIE:
        return ()
    return tuple(ordered[:count])


def _at_both_ends(candidates: tuple[Thing, ...], count: int) -> tuple[Thing, ...]:
    """ "The ones at each end": the first and the last along the line the candidates stand in
    (across the table by y; front to back by x when they stand in a clear column), of those
    on the table when two or more are; () for any number but two, or when an end is a tie.

    >>> t = lambda i, y: Thing(i, "cup", "red", None, (0.4, y, 0.7), 0.07, False, None)
    >>> [c.id for c in _at_both_ends((t(1, 0.2), t(2, 0.0), t(3, -0.2)), 2)]
    [1, 3]
    """
    loose = tuple(t for t in candidates if t.inside is None)
    if len(loose) >= 2:
        candidates = loose  # a line of things on the table: what lies in a container is none
    if count != 2 or len(candidates) < 2:
        return ()
    xs = [t.xyz[0] for t in candidates]
    ys = [t.xyz[1] for t in candidates]
    # a row runs across the table; only a clear column (spread twice as far in depth) is
    # counted front to back
    key = _AXIS["left"] if 2 * (max(ys) - min(ys)) >= max(xs) - min(xs) else _AXIS["front"]
    ordered = sorted(candidates, key=key)
    if len(ordered) > 2 and (
        abs(key(ordered[1]) - key(ordered[0])) < TIE
        or abs(key(ordered[-1]) - key(ordered[-2])) < TIE
    ):
        return ()
    return (ordered[0], ordered[-1])


def tied_first(candidates: tuple[Thing, ...], location: Location) -> tuple[Thing, ...]:
    """The candidates that share the first place along a direction when no one of them is
    first (the tray and the bowl both at the back): what "at the back" leaves to choose
    from; () when one is first, or for "middle".

    >>> t = lambda i, x, y: Thing(i, "tray", "blue", None, (x, y, 0.65), 0.3, True, None)
    >>> [c.id for c in tied_first((t(1, .72, .25), t(2, .72, -.28), t(3, .34, .5)), "back")]
    [1, 2]
    """
    if location not in _AXIS or len(candidates) < 2:
        return ()
    key = _AXIS[location]
    first = min(key(t) for t in candidates)
    tied = tuple(t for t in candidates if key(t) - first < TIE)
    return tied if len(tied) > 1 else ()


def select_by_location(
    candidates: tuple[Thing, ...], location: Location, count: int
) -> tuple[Thing, ...]:
    """The ``count`` candidates a spatial word picks out (contracts §1 robot frame).

    Left/right/front/back/nearest/farthest rank the candidates (left = larger y, front = smaller
    x, nearest = closest to the arm's base); "middle" needs an odd number of candidates and picks
    the central ones by y. A single candidate is "left" or "right" only on that side of the
    robot's x axis (other words always fit it). Returns () when the word picks out nothing.
    """
    if not candidates or count <= 0 or count > len(candidates):
        return ()
    if len(candidates) == 1:
        (t,) = candidates
        y = t.xyz[1]
        ok = {
            "left": y > 0,
            "right": y < 0,
            "middle": True,
            "nearest": True,
            "farthest": True,
            "front": True,
            "back": True,
            "ends": False,
        }[location]
        return candidates if ok else ()
    if location == "ends":
        return _at_both_ends(candidates, count)
    if location == "middle":
        extra = len(candidates) - count
        if extra <= 0 or extra % 2:
            return ()
        ordered = sorted(candidates, key=lambda t: -t.xyz[1])
        return tuple(ordered[extra // 2 : extra // 2 + count])
    key = _AXIS[location]
    ordered = sorted(candidates, key=key)
    if count < len(ordered) and abs(key(ordered[count]) - key(ordered[count - 1])) < TIE:
        return ()  # the word does not separate the candidates: a tie is no answer
    return tuple(ordered[:count])
