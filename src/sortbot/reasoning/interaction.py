"""The dialogue and 3-D scene interaction module (Fig. 5): map matching, desire analysis and
guidance for one desire against the belief, as pure functions.

:func:`assess_sort` and :func:`assess_ask` return an :class:`Assessment`: what the robot must do
next — ask for missing slots (desire analysis + guidance), report a mismatch with the scene (map
matching), answer, or, for a complete and matching sorting desire, the objects and the
destination the intention will use.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

from sortbot.language.base import Landmark
from sortbot.reasoning.belief import Belief, Thing, on_side_of, select_place, tied_first
from sortbot.reasoning.desire import Desire, ObjectSpec
from sortbot.reasoning.errors import ReasoningError
from sortbot.reasoning.landmarks import closest
from sortbot.reasoning.matching import (
    excluding,
    landmark_things,
    match_destination,
    match_objects,
    most_so,
    names_containers,
    object_pool,
    pick,
    relaxations,
    sum_expobj,
)
from sortbot.reasoning.slots import Slot
from sortbot.reasoning.topics import ASKING, SORTING, Guidance

Kind = Literal["ask", "mismatch", "complete", "inform"]


@dataclass(frozen=True)
class Assessment:
    """What the reasoning makes of one desire against the belief (not control's execution
    outcome): ask, report a mismatch, answer, or the objects and destination to act on."""

    kind: Kind
    key: str  # phrasebook key
    slots: tuple[Slot, ...] = ()
    desire: Desire = field(default_factory=Desire)  # the desire with map-derived fields
    objects: tuple[Thing, ...] = ()  # complete: what to sort; inform: what the answer is about
    fitting: tuple[Thing, ...] = ()  # what fits the expected object (for wording)
    destination: Thing | None = None
    container: Thing | None = None  # asking topic: the container asked about
    count: int | None = None
    map_match: float | None = None
    missing: tuple[str, ...] = ()  # topic-tree nodes (slots or OR-node names)
    landmark: Landmark | None = None  # a landmark the scene lacks (said back, then dropped)
    #: the containers a destination's place leaves to choose from ("at the back": the tray
    #: and the bowl), when it does not single one out
    choices: tuple[Thing, ...] = ()
    #: the desire's exclusion when it names containers ("anywhere but the left basket", "any
    #: basket except the green one"): destinations it leaves out, never objects
    dest_out: ObjectSpec | None = None


def robot_chose_objects(o: Assessment) -> bool:
    """The robot chose which of the fitting objects to take ("a green apple", "any of them"):
    more fit than it takes, and it was left to choose."""
    return o.desire.any_choice and bool(o.objects) and len(o.fitting) > len(o.objects)


def robot_chose_destination(belief: Belief, o: Assessment) -> bool:
    """The robot chose the container ("put it in any basket"): several fit what was said."""
    d = o.desire
    if not d.any_dest or o.destination is None or d.dest.placed:
        return False
    return len(match_destination(belief, d.dest, False, o.dest_out).fitting) > 1


def without_location(spec: ObjectSpec) -> ObjectSpec:
    """The expected object without its place: what eq. 14 counts before a spatial word picks."""
    return replace(spec, location=None, also=None, rank=None)


#: Most objects offered as "which one, or how many?" (more is a count, not a choice).
MAX_OFFERED = 4


def distinguishing_slots(things: tuple[Thing, ...]) -> tuple[Slot, ...]:
    """The slots that tell the fitting objects apart, then Obj_location (which one?)."""
    slots: list[Slot] = []
    if len({t.color for t in things}) > 1:
        slots.append("Obj_color")
    if len({t.size_class for t in things}) > 1:
        slots.append("Obj_size")
    if len({t.name for t in things}) > 1:
        slots.append("Obj_name")
    return (*slots, "Obj_location")


def which_slots(things: tuple[Thing, ...]) -> tuple[Slot, ...]:
    """ "Which one do you mean?": what tells them apart, the place, or a name or a number
    ("the banana", "both of them")."""
    slots = distinguishing_slots(things)
    rest: tuple[Slot, ...] = tuple(s for s in ("Obj_name", "Obj_qty") if s not in slots)
    return (*slots, *rest)


def _no_landmark(desire: Desire) -> Assessment:
    """A landmark the scene lacks is said back ("I don't see the kettle"), and the desire goes
    on without it: the answer to "which one do you mean?" tells the object anew."""
    spec = desire.obj
    return Assessment(
        "mismatch",
        "mm_landmark_none",
        ("Obj_location",),
        replace(desire, obj=replace(spec, near=None)),
        map_match=0.0,
        landmark=spec.near,
    )


def _containers_left_out(belief: Belief, desire: Desire) -> ObjectSpec | None:
    """The desire's exclusion when it leaves out containers, not objects ("anywhere but the
    left basket", "not in the box")."""
    return desire.exclude if names_containers(belief, desire.exclude) else None


def _carrying(outcome: Assessment, dest_out: ObjectSpec | None) -> Assessment:
    return outcome if dest_out is None else replace(outcome, dest_out=dest_out)


def assess_sort(belief: Belief, desire: Desire) -> Assessment:
    """Map matching, then desire analysis, then the destination, for a sorting desire."""
    dest_out = _containers_left_out(belief, desire)
    return _carrying(_assess_sort(belief, desire, dest_out), dest_out)


def alike_pair(belief: Belief, desire: Desire) -> Desire:
    """One pair said of things that come singly (那双白袜子, 一双手套): where exactly two alike
    things fit (one name, colour and size class), the pair is the two of them; where the
    fitting things differ, each is a pair of its own (那双筷子 over a black and a red one: one,
    and which is asked)."""
    if desire.qty != 1:
        return desire
    fitting = match_objects(belief, desire.obj, None, False, desire.exclude).fitting
    kinds = {(t.name, t.color, t.size_class) for t in fitting}
    return replace(desire, qty=2) if len(fitting) == 2 and len(kinds) == 1 else desire


def which_or_how_many(belief: Belief, outcome: Assessment) -> Assessment:
    """ "How many?" about a kind said with no number (把火龙果放进篮子里: Chinese marks none)
    when several fit and nothing says where: it may be one of them or several, so the robot
    asks which one, or how many - the slots of both questions (``ask_which_or_qty``)."""
    spec = outcome.desire.obj
    if outcome.key != "ask_qty" or spec.placed or spec.near is not None or spec.most:
        return outcome
    dest_out = outcome.dest_out
    obj_out = None if dest_out is not None else outcome.desire.exclude
    fitting = match_objects(belief, spec, None, False, obj_out).fitting
    if not 1 < len(fitting) <= MAX_OFFERED:
        return outcome
    slots: tuple[Slot, ...] = ("Obj_qty", *distinguishing_slots(fitting))
    return replace(outcome, key="ask_which_or_qty", slots=slots, fitting=fitting)


def _assess_sort(belief: Belief, desire: Desire, dest_out: ObjectSpec | None) -> Assessment:
    spec = desire.obj
    pool = object_pool(belief, spec)
    # "anywhere but the left basket": an exclusion of containers is about the destination
    obj_out = None if dest_out is not None else desire.exclude
    has_object = not without_location(spec).empty
    if spec.near is not None and not landmark_things(belief.things, spec.near)[0]:
        # "the apple next to the kettle" with no kettle: the landmark is said back, not ignored
        return _no_landmark(desire)
    fitting = (
        excluding(sum_expobj(pool, without_location(spec), belief.things), obj_out, belief.things)
        if has_object
        else ()
    )
    # Map matching: no such object (eq. 16 = 0) is reported as soon as it is known.
    if has_object and not fitting:
        return Assessment(
            "mismatch", "mm_none", tuple(relaxations(belief, spec, pool)), desire, map_match=0.0
        )
    if desire.qty is None and len(fitting) == 1:
        desire = replace(desire, qty=1)  # only one fits: "how many?" has one answer
    missing = SORTING.missing_names(desire)
    guidance = SORTING.guidance(desire)
    if guidance and guidance.slots[0].startswith("Obj_"):
        return Assessment("ask", guidance.key, guidance.slots, desire, missing=missing)
    om = match_objects(belief, spec, desire.qty, desire.any_choice, obj_out, desire.declined)
    if om.location_failed:
        # "the second from the left in the back row" with no kind named: the rows and ranks
        # are those of one kind of object, so what it is may settle it
        # ("the leftmost one" with no kind named: likewise)
        unnamed = spec.placed and not (spec.name or spec.names or spec.unknown_name)
        slots: tuple[Slot, ...] = ("Obj_name", "Obj_location") if unnamed else ("Obj_location",)
        among = om.fitting
        if unnamed and spec.location is not None and spec.also is None and spec.rank is None:
            # the choice is between those that share that place, not any of the whole table
            among = tied_first(om.fitting, spec.location) or among
        return Assessment("mismatch", "mm_location", slots, desire, fitting=among, map_match=0.0)
    if om.value is not None and om.value < 1:
        return Assessment(
            "mismatch", "mm_few", ("Obj_qty",), desire, fitting=om.fitting, map_match=om.value
        )
    if om.value is not None and om.value > 1:
        return Assessment(
            "mismatch",
            "mm_many",
            distinguishing_slots(om.fitting),
            desire,
            fitting=om.fitting,
            map_match=om.value,
        )
    # The destination: resolve against the containers, then ask for what is still missing.
    dest = desire.dest
    destination: Thing | None = None
    tie: tuple[Thing, ...] = ()
    any_dest = desire.any_dest or (dest.empty and dest_out is not None)
    if not dest.empty or (any_dest and belief.containers):
        # (any container will do: "wherever you like" picks one, the nearest; "not in the
        # left basket" any other)
        dm = match_destination(belief, dest, any_dest, dest_out)
        named = (
            ()
            if dm.fitting or dest.unknown_name
            else match_destination(belief, replace(dest, color=None, size=None)).fitting
        )
        if named and (dest.color or dest.size):
            # "the white tray" when the tray is black: the name is right, the attribute is not
            return Assessment(
                "mismatch",
                "mm_dest_attr",
                ("Des_name", "Des_location"),
                desire,
                objects=om.selected,
                fitting=named,
                map_match=1.0,
            )
        if dest.unknown_name or not dm.fitting:
            return Assessment(
                "mismatch",
                "mm_dest_none",
                ("Des_name", "Des_location"),
                desire,
                objects=om.selected,
                fitting=om.fitting,
                map_match=1.0,
            )
        if dm.location_failed:
            return Assessment(
                "mismatch",
                "mm_dest_location",
                ("Des_location",),
                desire,
                objects=om.selected,
                fitting=dm.fitting,
                map_match=1.0,
            )
        destination = dm.selected
        said = dest.location is not None or dest.color is not None or dest.size is not None
        if destination is None and said and len(dm.fitting) > 1:
            tie = dm.fitting
    desire = replace(desire, dest_id=destination.id if destination else None)
    missing = SORTING.missing_names(desire)
    guidance = SORTING.guidance(desire)
    if tie and (guidance is None or guidance.key == "ask_destination"):
        # "the basket at the back" with two baskets there, "the white one" of a white basket
        # and a white bowl: which of those (not "where are you going to put it?")
        kinds = len({t.name for t in tie}) > 1
        guidance = Guidance(
            "ask_des_location", ("Des_location", "Des_name") if kinds else ("Des_location",)
        )
    if guidance:
        return Assessment(
            "ask",
            guidance.key,
            guidance.slots,
            desire,
            objects=om.selected,
            fitting=om.fitting,
            map_match=1.0,
            missing=missing,
            choices=tie,
        )
    if destination is None:  # the tree is valid only once the destination is resolved
        raise ReasoningError("a valid desire tree without a resolved destination")
    return Assessment(
        "complete",
        "confirm",
        (),
        desire,
        objects=om.selected,
        fitting=om.fitting,
        destination=destination,
        map_match=1.0,
    )


def _placed_among(
    fitting: tuple[Thing, ...], desire: Desire, pool: tuple[Thing, ...]
) -> tuple[Thing, ...]:
    """What a what / how-many question's place and superlative leave of the fitting things."""
    spec = desire.obj
    only_place = spec.also is None and spec.rank is None and spec.row is None
    if spec.location == "ends" and only_place and len(fitting) > 1:
        # "what's at each end?": the first and the last along the line they stand in
        fitting = select_place(fitting, "ends", 2) or fitting
    elif spec.location and fitting and only_place and desire.qty in (None, "all"):
        # "what's on the left?", "how many are at the back?": the things in that half of
        # where everything stands (前头黑的有几个 with the one black thing at the back: none)
        fitting = on_side_of(fitting, spec.location, pool)
    elif spec.location and fitting:
        wanted = desire.qty if isinstance(desire.qty, int) else 2 if spec.location == "ends" else 1
        fitting = pick(fitting, spec, min(wanted, len(fitting)), pool) or fitting
    if spec.most and spec.size is not None and len(fitting) > 1:
        # 哪个梨最大, "which pear is the biggest?": the one most so
        wanted = desire.qty if isinstance(desire.qty, int) else 1
        fitting = most_so(fitting, spec.size, min(wanted, len(fitting))) or fitting
    return fitting


def _absent_place(belief: Belief, desire: Desire) -> Assessment | None:
    """ "How many (tomatoes) in the bowl?" with no bowl: none, whatever the object (the answer
    says there is no bowl and names the containers there are)."""
    place = desire.location
    if desire.interrogative != "how_many" or place is None or place.name == "platform":
        return None
    if place.empty or not belief.containers:
        return None
    if not place.unknown_name and match_destination(belief, place).fitting:
        return None
    if not place.unknown_name and _kind_there(belief, place):
        return None  # "in the blue box" where the box is brown: which one is asked
    return Assessment(
        "inform", "inform_count_no_place", (), desire, fitting=belief.containers, count=0
    )


def _kind_there(belief: Belief, place: ObjectSpec) -> bool:
    """The one container of the kind said stands there, only not of the colour or size said
    ("the blue box" where the one box is brown): a slip of the word that tells it apart, not
    a kind the table lacks (of several boxes, none white, "the white box" is none of them)."""
    if not (place.name or place.names) or not (place.color or place.size):
        return False
    return len(match_destination(belief, replace(place, color=None, size=None)).fitting) == 1


def assess_ask(belief: Belief, desire: Desire) -> Assessment:
    """Answer a what / how-many / where question from the belief (the asking topic)."""
    dest_out = _containers_left_out(belief, desire)
    return _carrying(_absent_place(belief, desire) or _answer(belief, desire), dest_out)


def _answer(belief: Belief, desire: Desire) -> Assessment:
    missing = ASKING.missing_names(desire)
    guidance = ASKING.guidance(desire)
    if guidance:
        return Assessment("ask", guidance.key, guidance.slots, desire, missing=missing)
    container: Thing | None = None
    pool = belief.on_platform()
    place = desire.location
    if place is not None and place.empty and place.word:
        # "what's in it?": some container, not yet named
        if len(belief.containers) == 1:
            place = replace(
                place, name=belief.containers[0].name, names=frozenset({belief.containers[0].name})
            )
        elif belief.containers:
            return Assessment(
                "ask",
                "ask_container",
                ("location", "Des_location"),
                desire,
                fitting=belief.containers,
            )
    if place is not None and not place.empty and place.name != "platform":
        dm = match_destination(belief, place)
        if place.unknown_name or not dm.fitting:
            return Assessment(
                "mismatch",
                "mm_place_none",
                ("location", "Des_location"),
                desire,
                fitting=belief.containers,
            )
        if dm.selected is None:
            slots: tuple[Slot, ...] = ("Des_location",) if not dm.location_failed else ("location",)
            key = "ask_des_location" if not dm.location_failed else "mm_dest_location"
            kind: Kind = "ask" if not dm.location_failed else "mismatch"
            return Assessment(kind, key, slots, desire, fitting=dm.fitting)
        container = dm.selected
        pool = belief.inside(container.id)
    spec = desire.obj
    base = without_location(spec)
    if spec.near is not None and not landmark_things(belief.things, spec.near)[0]:
        return _no_landmark(desire)
    if desire.interrogative == "where":
        # everywhere, unless the question (or the answer to "which one?") names a container
        # or the table (箱子里那个, "the one on the table")
        if container is None:
            on_table = place is not None and place.name == "platform"
            pool = belief.on_platform() if on_table else belief.items
        # "where are the apples?" - "not the red ones" / 除了红的: what is left out is no answer
        fitting = excluding(sum_expobj(pool, base, belief.things), desire.exclude, belief.things)
        if not fitting:
            return Assessment(
                "mismatch",
                "inform_where_none",
                tuple(relaxations(belief, spec, pool)),
                desire,
                map_match=0.0,
            )
        chosen = fitting
        if spec.location:
            chosen = pick(fitting, spec, 1, pool) or fitting
        elif spec.near is not None and desire.qty == 1 and len(chosen) > 1:
            anchors, _ = landmark_things(belief.things, spec.near)
            chosen = closest(fitting, spec.near.relation, anchors, 1) or fitting
        if spec.most and spec.size is not None and desire.qty == 1 and len(chosen) > 1:
            chosen = most_so(chosen, spec.size, 1) or chosen  # "where is the biggest pear?"
        if desire.qty == 1 and len(chosen) > 1:
            # "where is the yellow one?" asks for one: say how many there are, ask which
            return Assessment(
                "mismatch",
                "where_which",
                which_slots(chosen),
                desire,
                objects=chosen,
                fitting=chosen,
                count=len(chosen),
                map_match=float(len(chosen)),
            )
        return Assessment(
            "inform", "inform_where", (), desire, objects=chosen, fitting=fitting, count=len(chosen)
        )
    named = base.named
    kinds = frozenset(t.name for t in belief.containers)
    if desire.interrogative == "how_many" and container is None and named and named <= kinds:
        pool = belief.containers  # "how many baskets are there?": the containers themselves
    fitting = excluding(
        sum_expobj(pool, base, belief.things) if not base.empty else pool,
        desire.exclude,
        belief.things,
    )
    fitting = _placed_among(fitting, desire, pool)
    if desire.interrogative == "how_many":
        return Assessment(
            "inform",
            "inform_count",
            (),
            desire,
            objects=fitting,
            fitting=fitting,
            container=container,
            count=len(fitting),
        )
    return Assessment(
        "inform",
        "inform_list",
        (),
        desire,
        objects=fitting,
        fitting=fitting,
        container=container,
        count=len(fitting),
    )
