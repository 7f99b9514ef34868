"""Map matching (the paper's eqs. 14-16) and the choice of objects and destination.

``sum_expobj`` counts the map's objects that have every attribute of the expected object
(eqs. 14-15); ``map_match = sum_expobj / expected_qty`` (eq. 16): 0 = no such object, < 1 = too
few, 1 = exactly, > 1 = more than asked (the robot must ask which).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from sortbot.language.base import Landmark, Quantity
from sortbot.reasoning.belief import (
    Belief,
    Thing,
    in_row,
    on_side,
    select_by_location,
    select_place,
    size_classes,
    tied_first,
)
from sortbot.reasoning.desire import ObjectSpec
from sortbot.reasoning.landmarks import closest, related, tied
from sortbot.reasoning.slots import Slot

#: Category member meaning "every name".
ANY_NAME = "*"
#: Relations that pick the most so of all ("the one nearest the basket"), not those that hold.
SUPERLATIVE = frozenset({"nearest_to", "farthest_from"})
#: "The ripe orange": a fruit of any colour but the green of unripe fruit (issue 9 §1).
RIPE, UNRIPE = "ripe", "green"


def fits(thing: Thing, spec: ObjectSpec, lenient_size: bool = False) -> bool:
    """Eq. 15's ``s(expobj ∩ object_i) = 1``: the thing has every attribute the spec gives.

    A name that comes in one size only is neither big nor small; ``lenient_size`` lets such a
    thing fit a size word anyway (used only when nothing fits strictly: "the big lemon" on a
    table with one lemon means that lemon).
    """
    if spec.unknown_name:
        return False
    if spec.names and ANY_NAME not in spec.names and thing.name not in spec.names:
        return False
    if spec.name and not spec.names and spec.name != thing.name:
        return False
    if spec.color == RIPE:
        if thing.color == UNRIPE:
            return False
    elif spec.color and spec.color not in (thing.color, thing.hue):
        return False
    if spec.shape and spec.shape not in thing.looks.has:
        return False  # 圆圆的那个: only a thing known to be round
    if not spec.size or thing.size_class == spec.size:
        return True
    return lenient_size and thing.size_class is None


def outline_judged(belief: Belief, spec: ObjectSpec) -> bool:
    """The outline ``spec`` says (圆圆的那个, "the round one") is known, for every loose thing
    the rest of ``spec`` fits, to hold or not, and holds for some: only then can it pick them
    out; elsewhere it is said back (``reasoning.outlines``: a cylinder of no known proportions
    may be round or long)."""
    if spec.shape is None:
        return True
    rest = replace(spec, shape=None)
    pool = [t for t in belief.items if fits(t, rest, lenient_size=True)]
    if any(spec.shape in t.looks.unknown for t in pool):
        return False
    return any(spec.shape in t.looks.has for t in pool)


def sum_expobj(
    candidates: tuple[Thing, ...], spec: ObjectSpec, scene: tuple[Thing, ...] | None = None
) -> tuple[Thing, ...]:
    """Eq. 14: the objects that fit the expected object (their count is sum_expobj); a row
    ("the front row") narrows them to those in the row it names. Rows are lines of one kind of
    object: "the white egg in the second row" counts the rows of eggs, whatever their colour
    (the table's rows when the kind has no such row). A landmark ("next to the blue cup")
    narrows them to those standing so to it, the nearest first; the landmark is looked for
    in ``scene`` (every thing, containers too; the candidates when not given)."""
    strict = tuple(t for t in candidates if fits(t, spec))
    found = strict or _big_among_kinds(candidates, spec)
    found = found or tuple(t for t in candidates if fits(t, spec, lenient_size=True))
    if spec.near is not None:
        anchors, second = landmark_things(scene if scene is not None else candidates, spec.near)
        found = related(found, spec.near.relation, anchors, second) if anchors else ()
    if spec.row is None:
        return found
    row = {t.id for t in row_of_kind(candidates, spec, found)}
    return tuple(t for t in found if t.id in row)


def _big_among_kinds(candidates: tuple[Thing, ...], spec: ObjectSpec) -> tuple[Thing, ...]:
    """ "The biggest fruit" on a table of figs, an apricot and a papaya: when nothing is big
    among its own kind and the words cover several kinds, big and small are judged across
    them (the papaya); () when that does not help either."""
    if not spec.size:
        return ()
    loose = tuple(t for t in candidates if fits(t, replace(spec, size=None)))
    if len({t.name for t in loose}) < 2:
        return ()
    classes = size_classes({t.id: t.size for t in loose})
    return tuple(t for t in loose if classes[t.id] == spec.size)


def landmark_things(
    scene: tuple[Thing, ...], landmark: Landmark
) -> tuple[tuple[Thing, ...], tuple[Thing, ...]]:
    """The things a landmark's description picks out (its kind, colour, size, then its own
    place: "the left basket"), and those of the other end of "between"; ((), ()) when either
    describes nothing in the scene."""

    # what lies in a container is out of sight as a landmark: containers and what is on the table
    seen = tuple(t for t in scene if t.inside is None)

    def things(what: ObjectSpec) -> tuple[Thing, ...]:
        base = replace(what, location=None, also=None, rank=None, near=None)
        found = sum_expobj(seen, base) if not base.empty else ()
        if found and what.location is not None:
            found = pick(found, what, 1, seen)
        return found

    first = things(landmark.what)
    second = things(landmark.second) if landmark.second is not None else ()
    if not first or (landmark.second is not None and not second):
        return (), ()
    return first, second


def row_of_kind(
    candidates: tuple[Thing, ...], spec: ObjectSpec, found: tuple[Thing, ...] = ()
) -> tuple[Thing, ...]:
    """Every object of the spec's kind in the row it names, whatever its colour and size
    (without a name, or with a word for any thing: of the kinds ``found`` are, "the brown one
    in the second row", "the red thing in the back row")."""
    if spec.row is None:
        return ()
    kind = replace(spec, color=None, size=None)
    peers = tuple(t for t in candidates if fits(t, kind))
    if not (kind.name or kind.names) or len(peers) == len(candidates):
        kinds = {t.name for t in found}
        peers = tuple(t for t in candidates if t.name in kinds) or found
    # the table's row when the kind lies in it ("第二排的三张白色麻将": the table's second row,
    # though the kind has a row of its own before it); else the rows of its kind ("the white
    # egg in the second row" behind a row of apples: the eggs' own second row)
    ids = {t.id for t in peers}
    table = tuple(t for t in in_row(candidates, spec.row, spec.row_rank) if t.id in ids)
    if table:
        return table
    row = in_row(peers, spec.row, spec.row_rank)
    if row or len(peers) == len(candidates):
        return row
    # the kind lies in one line only: the table's rows count, whatever lies in them ("the pear
    # in the second row" behind a row of apples and tomatoes)
    return in_row(candidates, spec.row, spec.row_rank)


def pick(
    fitting: tuple[Thing, ...],
    spec: ObjectSpec,
    count: int,
    candidates: tuple[Thing, ...] = (),
) -> tuple[Thing, ...]:
    """The ``count`` fitting objects the spec's place picks out (() when it separates none).

    "The small red apple in the middle of the front row": the middle is that of the row
    (``candidates`` holds the row's other objects), and it must be a small red apple."""
    if spec.location is None:
        return ()
    if spec.location == "middle" and spec.row is not None and spec.also is None and candidates:
        ids = {t.id for t in fitting}
        # the row of its kind first; when that has no middle one (four collars), the row of
        # whatever stands in it (four collars and a leash: the third thing is the middle one)
        of_kind = row_of_kind(candidates, spec, fitting)
        for row in (of_kind, in_row(candidates, spec.row, spec.row_rank)):
            middle = select_place(row, "middle", count, spec.rank)
            if middle and all(t.id in ids for t in middle):
                return middle
    if spec.rank is not None and spec.rank_apart and candidates:
        # "the blue one, second from the right": second of the row of its kind, and blue
        apart = _rank_in_group(fitting, spec, count, candidates)
        if apart:
            return apart
    found = select_place(fitting, spec.location, count, spec.rank, spec.also)
    if found or not candidates:
        return found
    if spec.rank is not None:
        # "the blue one, second from the left" (of the front row): the rank counts in the
        # group the other words narrow, the blue one must be that one
        return _rank_in_group(fitting, spec, count, candidates)
    if spec.location != "middle" or spec.row is not None or spec.also is not None:
        return found
    return _middle_of_group(fitting, spec, count, candidates)


def _rank_in_group(
    fitting: tuple[Thing, ...], spec: ObjectSpec, count: int, candidates: tuple[Thing, ...]
) -> tuple[Thing, ...]:
    """A rank past the end of the fitting ones ("the blue one, second from the left" with one
    blue block) is counted among the group its colour, then its size, narrowed: those of its
    kind (in its row) whatever their colour; what it picks must fit. Said with a row and past
    the end of its kind there too ("the green siphon, second row, third from the left"), it
    is the place in that row, whatever stands in it."""
    if spec.location is None:
        return ()
    ids = {t.id for t in fitting}
    base = replace(spec, location=None, also=None, rank=None)
    widened = [replace(base, color=None), replace(base, color=None, size=None)]
    if spec.row is not None:
        # "第三排从右数第二把、即那把棕色茶夹": counted along the row, whatever stands in it
        anything = replace(base, color=None, size=None, name=None, names=frozenset(), word=None)
        widened.append(anything)
    for wider in widened:
        if wider == base:
            continue
        group = sum_expobj(candidates, wider)
        if len(group) <= len(fitting):
            continue
        chosen = select_place(group, spec.location, count, spec.rank, spec.also)
        if chosen and all(t.id in ids for t in chosen):
            return chosen
    return ()


def _middle_of_group(
    fitting: tuple[Thing, ...], spec: ObjectSpec, count: int, candidates: tuple[Thing, ...]
) -> tuple[Thing, ...]:
    """ "The small one, the middle one of the red ones": the middle is judged within the group
    named (the red tomatoes), not among those another word narrowed it to (the two small red
    ones, which have none); it must still be one of those. The size said apart is dropped
    first, then the colour; what was said of the group itself never is ("the middle one of
    the red cups" with two red cups has no middle, whatever the middle of all the cups is)."""
    ids = {t.id for t in fitting}
    base = replace(spec, location=None, also=None, rank=None)
    for attr, wider in (("size", replace(base, size=None)), ("color", replace(base, color=None))):
        if wider == base or attr in spec.group:
            continue
        group = sum_expobj(candidates, wider)
        middle = select_place(group, "middle", count) if len(group) > len(fitting) else ()
        if middle and all(t.id in ids for t in middle):
            return middle
    return ()


#: Two sizes closer than this (m) do not make one "the biggest".
SIZE_TIE = 0.003


def most_so(things: tuple[Thing, ...], size: str, count: int) -> tuple[Thing, ...]:
    """The ``count`` biggest (or smallest) of ``things``, when they are clearly so; ().

    >>> t = lambda i, s: Thing(i, "pear", "green", "big", (0.4, 0.0, 0.7), s, False, None)
    >>> [x.id for x in most_so((t(1, 0.095), t(3, 0.09)), "big", 1)]
    [1]
    """
    if count <= 0 or count >= len(things):
        return things if count == len(things) else ()
    sign = -1.0 if size == "big" else 1.0
    ordered = sorted(things, key=lambda t: sign * t.size)
    if abs(ordered[count].size - ordered[count - 1].size) < SIZE_TIE:
        return ()
    return tuple(ordered[:count])


def map_match(count: int, qty: Quantity | None) -> float | None:
    """Eq. 16: ``map_match = sum_expobj / expected Qty`` ("all" expects every fitting object)."""
    if qty is None:
        return None
    if qty == "all":
        return 1.0 if count > 0 else 0.0
    return count / qty if qty > 0 else 0.0


@dataclass(frozen=True)
class ObjectMatch:
    fitting: tuple[Thing, ...]  # sum_expobj objects, before any spatial choice
    selected: tuple[Thing, ...]  # the objects the desire picks out (empty unless exact)
    value: float | None  # map_match after the spatial choice (None while qty is unknown)
    location_failed: bool = False


def excluding(
    things: tuple[Thing, ...], spec: ObjectSpec | None, scene: tuple[Thing, ...] | None = None
) -> tuple[Thing, ...]:
    """The things an exclusion ("except the big one") leaves. An excluded place ("except the
    leftmost one", 除了最左边那个) leaves out the one it picks among those it describes, not
    every thing (a place is no attribute a thing has on its own); an excluded size, only the
    things known to be of that size."""
    if spec is None or spec.empty:
        return things
    for more in spec.besides:  # "except the kneepad and the puck": each one left out
        things = excluding(things, more, scene)
    if spec.thing is not None:  # one thing already taken ("… and the others in the box")
        return tuple(t for t in things if t.id != spec.thing)
    # (a landmark is looked for in the whole scene: 除了碗旁边的梨)
    base = replace(spec, location=None, also=None, rank=None)
    described = sum_expobj(things, base, scene)
    if spec.size:
        # a size leaves out only what is known to be of it: the one sack on the table is
        # neither big nor small ("the sack that isn't heavy" is that sack)
        sized = tuple(t for t in things if fits(t, base)) or _big_among_kinds(things, base)
        described = tuple(t for t in described if t in sized)
    if spec.within is not None:
        # "the bracket, not the one in the tray": only what lies in that container is left out
        holders = _holders(tuple(t for t in scene or () if t.container), spec.within)
        described = tuple(t for t in described if t.inside is not None and t.inside in holders)
    if spec.location is not None:
        left_out = {t.id for t in pick(described, spec, 1)}
        if not left_out:
            return ()  # the place picks none: nothing is taken rather than too much
    else:
        left_out = {t.id for t in described}
    return tuple(t for t in things if t.id not in left_out)


def object_pool(belief: Belief, spec: ObjectSpec) -> tuple[Thing, ...]:
    """Where the expected objects are looked for: on the platform, or in the containers the
    spec says they are in ("the kiwi in the bowl"; none when no such container is here)."""
    if spec.within is None:
        return belief.on_platform()
    ids = _holders(belief.containers, spec.within)
    return tuple(t for t in belief.items if t.inside in ids)


def _holders(containers: tuple[Thing, ...], where: ObjectSpec) -> frozenset[int]:
    """The ids of the containers ``where`` describes ("the tray", "the left bin")."""
    named = ObjectSpec(
        name=where.name, names=where.names, color=where.color, size=where.size,
        unknown_name=where.unknown_name,
    )  # fmt: skip
    holders = sum_expobj(containers, named)
    if where.location is not None and len(holders) > 1:
        holders = pick(holders, where, 1)
    return frozenset(c.id for c in holders)


def match_objects(
    belief: Belief,
    spec: ObjectSpec,
    qty: Quantity | None,
    any_choice: bool = False,
    exclude: ObjectSpec | None = None,
    declined: frozenset[int] = frozenset(),
) -> ObjectMatch:
    """Match the expected objects against the platform's objects (not those in containers);
    choosing among them (``any_choice``), the robot leaves the ones the user ``declined``
    unless too few others are left."""
    pool = object_pool(belief, spec)
    fitting = excluding(sum_expobj(pool, spec, belief.things), exclude, belief.things)
    if spec.thing is not None:
        fitting = tuple(t for t in fitting if t.id == spec.thing)  # one of those offered
    value = map_match(len(fitting), qty)
    if value is None or value == 0:
        return ObjectMatch(fitting, (), value)
    wanted = len(fitting) if qty == "all" else int(qty)  # type: ignore[arg-type]
    place = spec.location
    side = on_side(fitting, place) if place and qty == "all" and _side_only(spec) else ()
    if len(side) > 1:
        # "all the black ones at the front", 前头那些黑的都…: those in that half of where
        # they stand, not every black one; a plural that the side would leave one of (or
        # none: they stand in one line) is every one of them, as before
        return ObjectMatch(fitting, side, 1.0)
    if spec.location and spec.near is not None:
        # "the right one, next to the black battery", "the right one, by the foil": both tell
        # the one meant; the place is judged among those the other words fit, and the
        # landmark must hold for it
        placed = _placed_apart(belief, spec, wanted, pool, exclude)
        if placed and {t.id for t in placed} <= {t.id for t in fitting}:
            return ObjectMatch(fitting, placed, 1.0)
    if spec.location and wanted <= len(fitting):
        chosen = pick(fitting, spec, wanted, pool)
        if not chosen and any_choice and _side_only(spec):
            # "a black one at the front" with three in the front row: any of those the side
            # leaves tied, the nearest first
            tie = tied_first(fitting, spec.location)
            rest = tuple(t for t in tie if t.id not in declined)
            among = rest if len(rest) >= wanted else tie
            chosen = tuple(sorted(among, key=lambda t: t.distance)[:wanted])
            chosen = chosen if len(chosen) == wanted else ()
        if not chosen:
            return ObjectMatch(fitting, (), 0.0, location_failed=True)
        return ObjectMatch(fitting, chosen, 1.0)
    if spec.most and spec.size is not None and value > 1:
        # "the biggest pear" with two big ones: the largest, when it is clearly so
        chosen = most_so(fitting, spec.size, wanted)
        if chosen:
            return ObjectMatch(fitting, chosen, 1.0)
    if spec.near is not None and value > 1:
        # "the apple next to the cup" with two near it: the one clearly nearest, else ask
        anchors, _ = landmark_things(belief.things, spec.near)
        chosen = closest(fitting, spec.near.relation, anchors, wanted)
        if chosen:
            return ObjectMatch(fitting, chosen, 1.0)
        if spec.near.relation in SUPERLATIVE:
            # "the one nearest the basket" with two about as near: the choice is between those
            fitting = tied(fitting, spec.near.relation, anchors, wanted)
            value = map_match(len(fitting), qty) or 0.0
    if value > 1 and any_choice:
        # the nearest ones; any of them when they are equally near (never none at all)
        rest = tuple(t for t in fitting if t.id not in declined)
        among = rest if len(rest) >= wanted else fitting
        chosen = select_by_location(among, "nearest", wanted) or tuple(
            sorted(among, key=lambda t: math.hypot(t.xyz[0], t.xyz[1]))[:wanted]
        )
        return ObjectMatch(fitting, chosen, 1.0)
    if value == 1:
        return ObjectMatch(fitting, fitting, 1.0)
    return ObjectMatch(fitting, (), value)


def _placed_apart(
    belief: Belief,
    spec: ObjectSpec,
    wanted: int,
    pool: tuple[Thing, ...],
    exclude: ObjectSpec | None,
) -> tuple[Thing, ...]:
    """The ``wanted`` things the place of ``spec`` picks among those it fits without its
    landmark (() when it picks none)."""
    unbound = replace(spec, near=None)
    among = excluding(sum_expobj(pool, unbound, belief.things), exclude, belief.things)
    return pick(among, unbound, wanted, pool) if wanted <= len(among) else ()


def _side_only(spec: ObjectSpec) -> bool:
    """The place is one side and nothing more (no rank, corner, row or superlative)."""
    return (
        spec.location in ("left", "right", "front", "back")
        and spec.rank is None
        and spec.also is None
        and spec.row is None
    )


@dataclass(frozen=True)
class DestinationMatch:
    fitting: tuple[Thing, ...]  # containers with the destination's name
    selected: Thing | None
    location_failed: bool = False


def names_containers(belief: Belief, spec: ObjectSpec | None) -> bool:
    """An exclusion of containers ("anywhere but the left basket", "not in the box"): it
    leaves out destinations, not objects."""
    if spec is None:
        return False
    names = spec.named
    return bool(names) and names <= {c.name for c in belief.containers}


def match_destination(
    belief: Belief, spec: ObjectSpec, any_choice: bool = False, exclude: ObjectSpec | None = None
) -> DestinationMatch:
    """Find the one container the destination describes (never one ``exclude`` names)."""
    fitting = sum_expobj(
        belief.containers,
        ObjectSpec(
            name=spec.name,
            names=spec.names,
            color=spec.color,
            size=spec.size,
            unknown_name=spec.unknown_name,
        ),
    )
    fitting = excluding(fitting, exclude, belief.things)
    if spec.thing is not None:
        fitting = tuple(c for c in fitting if c.id == spec.thing)  # "the same basket"
    if spec.holds:
        # "the basket with the plum": the containers something of that kind is in
        fitting = tuple(
            c for c in fitting if any(t.name in spec.holds for t in belief.inside(c.id))
        )
    if spec.vacant or spec.lacks:
        # "the empty bucket", "the bucket without the bottle": nothing (of those) is in it
        fitting = tuple(
            c
            for c in fitting
            if not any(spec.vacant or t.name in spec.lacks for t in belief.inside(c.id))
        )
    if spec.near is not None and fitting:
        # "the box next to the bowl", 碗旁边的盒子: the containers standing so to it (the
        # nearest when the relation is "nearest to", or when one is clearly nearest of those)
        anchors, second = landmark_things(belief.things, spec.near)
        near = related(fitting, spec.near.relation, anchors, second) if anchors else ()
        if spec.near.relation in SUPERLATIVE or len(near) > 1:
            near = closest(near, spec.near.relation, anchors, 1) or near
        fitting = near
    if not fitting:
        return DestinationMatch(fitting, None)
    if spec.location:
        chosen = pick(fitting, spec, 1)
        if chosen:
            return DestinationMatch(fitting, chosen[0])
        first = spec.rank in (None, 1) and not spec.also  # "at the back", "the backmost"
        tie = tied_first(fitting, spec.location) if first else ()
        if tie:  # "at the back" with a tray and a bowl both there: which of those two
            return DestinationMatch(tie, None)
        return DestinationMatch(fitting, None, location_failed=True)
    if len(fitting) == 1:
        return DestinationMatch(fitting, fitting[0])
    if any_choice:
        # the nearest; the first of those equally near (never none at all)
        nearest = select_by_location(fitting, "nearest", 1) or (
            min(fitting, key=lambda t: (round(t.distance, 3), t.id)),
        )
        return DestinationMatch(fitting, nearest[0])
    return DestinationMatch(fitting, None)


def relaxations(belief: Belief, spec: ObjectSpec, pool: tuple[Thing, ...]) -> list[Slot]:
    """Which single attribute, if dropped, would let something fit (the slots to ask about)."""
    slots: list[Slot] = []
    attrs: tuple[tuple[str, Slot], ...] = (
        ("unknown_name", "Obj_name"),
        ("color", "Obj_color"),
        ("size", "Obj_size"),
        ("row", "Obj_location"),  # "the third row" with two rows of eggs
        ("near", "Obj_location"),  # "the pear next to the bowl" with no pear near it
    )
    for attr, slot in attrs:
        if getattr(spec, attr) is None:
            continue
        relaxed = ObjectSpec(
            name=spec.name,
            names=spec.names,
            color=None if attr == "color" else spec.color,
            size=None if attr == "size" else spec.size,
            unknown_name=None if attr == "unknown_name" else spec.unknown_name,
            row=None if attr == "row" else spec.row,
            row_rank=None if attr == "row" else spec.row_rank,
            near=None if attr == "near" else spec.near,
        )
        if sum_expobj(pool, relaxed, belief.things):
            slots.append(slot)
    if spec.name and spec.color and "Obj_color" in slots:
        # "the silver sticker" with silver glitter there: the name may be the word that is off
        other = ObjectSpec(color=spec.color, size=spec.size)
        if any(t.name not in spec.named for t in sum_expobj(pool, other, belief.things)):
            slots.append("Obj_name")
    if (spec.name or spec.unknown_name) and not slots:
        slots.append("Obj_name")  # "the purple grapes" with neither: the name first
    return slots
