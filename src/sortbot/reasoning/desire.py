"""The user's desire (the paper's BDI "desire"), replenished turn by turn from parses.

A :class:`Desire` is the language-neutral content of what the user wants, slot by slot (Fig. 7).
:func:`replenish` merges a new utterance into it: new values fill empty slots, and a value that
differs from one already there replaces it (the paper leaves contradictions out; we take the
latest word and report the change).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

from sortbot.language.base import Interrogative, Landmark, Mention, Parse, Quantity
from sortbot.reasoning.slots import Slot, about_destination, about_object
from sortbot.reasoning.slots import Topic as Topic  # re-exported for older importers

#: The expected object (eq. 14's expobj): what a mention said, kept as the desire's value.
ObjectSpec = Mention


@dataclass(frozen=True)
class Change:
    """A slot value the latest utterance replaced (reported back to the user)."""

    slot: Slot
    old: str
    new: str
    attr: Attr = "name"  # which attribute the values are (for wording them)


@dataclass(frozen=True)
class Desire:
    topic: Topic | None = None
    interrogative: Interrogative | None = None
    qty: Quantity | None = None
    obj: ObjectSpec = field(default_factory=ObjectSpec)
    dest: ObjectSpec = field(default_factory=ObjectSpec)
    location: ObjectSpec | None = None  # the asking topic's place (None = the platform)
    text: str = ""  # the utterance that started this desire
    any_choice: bool = False  # the user let the robot choose among fitting objects
    any_dest: bool = False  # the user let the robot choose the container (随便放哪个篮子)
    dest_id: int | None = None  # the container map matching resolved the destination to
    exclude: ObjectSpec | None = None  # what an exclusion leaves out ("except the big one")
    #: the things the robot chose and the user turned down ("no, the other one", "not that
    #: one"): choosing again, it takes others of those that fit (they still fit: the user
    #: said nothing against what they are)
    declined: frozenset[int] = frozenset()

    def slot_values(self) -> dict[str, str]:
        """The filled Fig. 7 slots, as strings (a case's initial state)."""
        out: dict[str, str] = {}
        if self.interrogative:
            out["interrogative"] = self.interrogative
        if self.topic == "ask" and self.location is not None:
            out["location"] = self.location.name or "platform"
            if self.location.location:
                out["Des_location"] = self.location.location
        if self.qty is not None:
            out["Obj_qty"] = str(self.qty)
        for slot, value in (
            ("Obj_name", self.obj.name or self.obj.unknown_name),
            ("Obj_color", self.obj.color),
            ("Obj_size", self.obj.size),
            ("Obj_location", self.obj.place_key or _near_key(self.obj)),
            ("Des_name", self.dest.name if self.topic == "sort" else None),
            ("Des_location", self.dest.place_key if self.topic == "sort" else None),
        ):
            if value:
                out[slot] = value
        return out


def _near_key(spec: ObjectSpec) -> str | None:
    """A landmark as a slot value ("near:beside")."""
    return f"near:{spec.near.relation}" if spec.near is not None else None


Side = Literal["Obj", "Des"]
Attr = Literal["name", "color", "size", "location", "qty"]
#: The slot each attribute of a mention fills, for the object and for the destination.
_SPEC_SLOTS: dict[Side, dict[str, Slot]] = {
    "Obj": {
        "name": "Obj_name",
        "color": "Obj_color",
        "size": "Obj_size",
        "location": "Obj_location",
    },
    "Des": {
        "name": "Des_name",
        "color": "Des_name",  # a container's colour and size are part of naming it
        "size": "Des_name",
        "location": "Des_location",
    },
}


def _landmark_anew(old: ObjectSpec, new: ObjectSpec) -> Landmark | None:
    """The landmark ``new`` says, if any: "in front of it, I mean" is the relation said anew
    to the landmark ``old`` has (none when ``old`` has no landmark to point back at)."""
    if new.near is None or not new.near.back:
        return new.near
    return replace(old.near, relation=new.near.relation) if old.near is not None else None


def _landmark_replaced(old: ObjectSpec, new: ObjectSpec) -> dict[str, object]:
    """A landmark the scene has none of ("the basket at the back, by the window") tells no
    place apart: a place said anew with none ("the one on the right") replaces it."""
    near = old.near
    lacking = near is not None and near.what.unknown_name is not None and not near.what.names
    return {"near": None} if lacking and new.near is None else {}


def merge_spec(old: ObjectSpec, new: ObjectSpec, prefix: Side, changes: list[Change]) -> ObjectSpec:
    """Fill ``old`` from ``new``; a differing value replaces the old one and is recorded."""
    updates: dict[str, object] = {}
    slots = _SPEC_SLOTS[prefix]
    if new.other:
        old = _withdrawn(old, new, slots, changes)
    if new.name or new.unknown_name:
        # a member of the category said before ("the red thing" -> "the apple") refines it
        refines = len(old.names) > 1 and new.name in old.names
        if old.name and new.name and old.name != new.name and not refines:
            changes.append(
                Change(slots["name"], old.word or old.name, new.word or new.name, "name")
            )
            # another kind of object: what was said about the old kind does not carry over
            # ("no yellow apple? then the pear": not a yellow pear)
            old = _without_looks_and_place(old)
        updates.update(name=new.name, names=new.names, word=new.word, unknown_name=new.unknown_name)
    if new.holds:
        updates["holds"] = new.holds
    if new.vacant or new.lacks:
        updates.update(vacant=new.vacant, lacks=new.lacks)  # "the empty one", "without the bottle"
    if new.within is not None:
        updates["within"] = new.within  # "the kiwi in the bowl": taken from there
    near = _landmark_anew(old, new)
    if near is not None:
        updates["near"] = near  # "the one next to the blue cup": a landmark said anew
    updates.update(_looks_anew(new))
    if new.thing is not None:
        updates["thing"] = new.thing  # "the same basket": the one resolved
    elif old.thing is not None and (new.name or new.placed or new.color or new.other):
        updates["thing"] = None  # another one said: what was resolved no longer holds
    if new.placed:
        # a direction said anew replaces the old one with its rank; a row said anew replaces
        # the row; "the middle one" after "the back row" is the middle of that row
        place: dict[str, object] = {}
        if new.location is not None:
            place.update(
                location=new.location, also=new.also, rank=new.rank, rank_apart=new.rank_apart
            )
        if new.row is not None:
            place.update(row=new.row, row_rank=new.row_rank)
        elif (
            old.row is not None
            and old.row_rank is None
            and _OPPOSITE.get(old.row)
            in (
                new.location,
                new.also,
            )
        ):
            # "the peach in the back row" -> "they're all in front, the one on the left": the
            # side said anew contradicts the row, which is withdrawn
            place.update(row=None, row_rank=None)
        merged = replace(old, **place)  # type: ignore[arg-type]
        contradicted = old.row is not None and merged.row is None
        if (
            old.placed
            and (old.location is not None or contradicted)
            and merged.place_key != old.place_key
        ):
            changes.append(
                Change(slots["location"], old.place_key or "", merged.place_key or "", "location")
            )
        updates.update(place)
        updates.update(_landmark_replaced(old, new))  # "by the window" -> "on the right"
    if new.placed:
        updates["group"] = new.group  # the group a place is judged within is said with it
    elif new.color is not None or new.size is not None:
        said = {a for a in ("color", "size") if getattr(new, a) is not None}
        updates["group"] = (old.group - said) | new.group
    attrs: tuple[Attr, ...] = ("color", "size")
    for attr in attrs:
        value = getattr(new, attr)
        if value is None:
            continue
        before = getattr(old, attr)
        if before is not None and before != value:
            changes.append(Change(slots[attr], str(before), str(value), attr))
        updates[attr] = value
    return replace(old, **updates) if updates else old  # type: ignore[arg-type]


def _looks_anew(new: ObjectSpec) -> dict[str, object]:
    """What ``new`` says anew of how the thing looks beyond its colour and size: "the biggest"
    or only "the big one", and its outline (圆圆的那个)."""
    out: dict[str, object] = {}
    if new.size is not None:
        out["most"] = new.most
    if new.shape is not None:
        out["shape"] = new.shape
    return out


def _withdrawn(
    old: ObjectSpec, new: ObjectSpec, slots: dict[str, Slot], changes: list[Change]
) -> ObjectSpec:
    """ "The other banana", "the other basket": the one meant so far is withdrawn with its
    colour, size and place; the values that differ are reported."""
    attrs: tuple[Attr, ...] = ("color", "size")
    for attr in attrs:
        before, after = getattr(old, attr), getattr(new, attr)
        if before is not None and after is not None and before != after:
            changes.append(Change(slots[attr], str(before), str(after), attr))
    if old.place_key and new.place_key and old.place_key != new.place_key:
        changes.append(Change(slots["location"], old.place_key, new.place_key, "location"))
    return _without_looks_and_place(old)


def without_place_words(spec: ObjectSpec) -> ObjectSpec:
    """``spec`` with every word of place dropped (side, compound, rank, row, landmark)."""
    return replace(spec, location=None, also=None, rank=None, row=None, row_rank=None, near=None)


def _without_looks_and_place(spec: ObjectSpec) -> ObjectSpec:
    """``spec`` with its colour, size and every word of place (row, landmark, group) dropped:
    what was said about a thing withdrawn or replaced by another kind."""
    return replace(without_place_words(spec), color=None, size=None, shape=None, group=frozenset())


def replenish(
    desire: Desire,
    parse: Parse,
    asked: tuple[Slot, ...] = (),
    containers: frozenset[str] = frozenset(),
) -> tuple[Desire, list[Change]]:
    """Merge one parsed utterance into the desire (Section IV-F "replenish the desire").

    ``asked`` are the slots the robot just asked about: a bare phrase ("the left one") answers
    whichever of the object or the destination was asked; ``containers`` are the names that
    can be a destination.
    """
    changes: list[Change] = []
    obj_mention, dest_mention = parse.obj, parse.dest
    asked_dest = any(about_destination(s) for s in asked)
    asked_obj = any(about_object(s) for s in asked)
    one_object = False
    if obj_mention == dest_mention and not obj_mention.empty:
        # The language could not tell whose phrase it is ("the green one"): what was asked decides.
        if (asked_dest and not asked_obj) or (parse.sort_cue and _place_only(obj_mention)):
            # (a verb said, and a place that is still either's - 放到后面右边那个里面: where
            # it goes)
            obj_mention = Mention()
        else:
            dest_mention = Mention()
            # "the one at the front left" taken as the object: one thing (the language marks
            # the number, "the green ones" being several)
            one_object = parse.plural is False and parse.qty is None
    only_obj = not obj_mention.empty and dest_mention.empty
    only_dest = obj_mention.empty and not dest_mention.empty
    if asked_dest and not asked_obj and only_obj and obj_mention.name in (None, *containers):
        obj_mention, dest_mention = Mention(), obj_mention
    # (a placing verb said where it goes: 放绿色那个, "put it in the green one"; a bare place,
    # "the two at the front", still answers "which ones?")
    verb_dest = parse.sort_cue and only_dest and not dest_mention.placed
    if (
        asked_obj
        and not asked_dest
        and only_dest
        and dest_mention.name not in containers
        and not verb_dest
    ):
        obj_mention, dest_mention = dest_mention, Mention()
    # Answering about the destination, the colour and size said without an object noun are
    # the container's ("the green one over on the right": the green basket on the right; "grey
    # tray, right": the grey tray on the right), unless the container's colour or size is
    # said otherwise.
    loose = obj_mention.name is None and not obj_mention.empty and not obj_mention.unknown_name
    answers_dest = asked_dest and not asked_obj and not dest_mention.empty
    if loose and answers_dest and not _told_otherwise(obj_mention, dest_mention):
        dest_mention = replace(
            dest_mention,
            color=dest_mention.color or obj_mention.color,
            size=dest_mention.size or obj_mention.size,
            location=dest_mention.location or obj_mention.location,
            holds=dest_mention.holds or obj_mention.holds,
            vacant=dest_mention.vacant or obj_mention.vacant,
            lacks=dest_mention.lacks or obj_mention.lacks,
        )
        obj_mention = Mention()
    # Answering about the object, a phrase without a container noun is not a destination.
    if asked_obj and not asked_dest and dest_mention.name not in containers and not verb_dest:
        dest_mention = Mention()
    if "Obj_qty" in asked and len(obj_mention.names) > 1 and desire.obj.name in obj_mention.names:
        # "how many cheeses?" - "both pieces", "all the things": a word for any object counts
        # the kind already said, it does not widen it
        obj_mention = replace(obj_mention, name=None, names=frozenset(), word=None)
    withdrawn = parse.exclude if parse.correction else None
    if withdrawn is not None and withdrawn.name is None and not withdrawn.names:
        # "not the green one, the big one": what is rejected is no longer wanted
        old = desire.obj
        desire = replace(
            desire,
            obj=replace(
                old,
                color=None if old.color == withdrawn.color else old.color,
                size=None if old.size == withdrawn.size else old.size,
                location=None if old.location == withdrawn.location else old.location,
            ),
        )
    obj = merge_spec(desire.obj, obj_mention, "Obj", changes)
    dest = merge_spec(desire.dest, dest_mention, "Des", changes)
    qty = desire.qty
    said_qty = parse.qty
    if said_qty == 1 and obj_mention.empty and not parse.obj.empty and not dest_mention.empty:
        # the phrase answered "where?": its "that one" (红色的那个) is one container, not one object
        said_qty = None
    if said_qty is None and one_object and qty is None:
        said_qty = 1
    if said_qty is None and "Obj_qty" in asked and parse.plural is False and dest_mention.empty:
        # "how many?" / "there is only one" - "the one on the table", "the red one then": a
        # phrase in the singular answers the number too
        said_qty = 1
    narrowed = not replace(obj_mention, name=None, names=frozenset(), word=None).empty
    if said_qty is None and "Obj_qty" in asked and parse.plural is True and narrowed:
        # "how many?" - "just the green ones": the plural group the answer describes, all of it
        said_qty = "all"
    if said_qty is not None:
        if qty is not None and qty != said_qty:
            changes.append(Change("Obj_qty", str(qty), str(said_qty), "qty"))
        qty = said_qty
    interrogative = parse.interrogative or desire.interrogative
    location = desire.location
    if parse.ask_location is not None:
        location = parse.ask_location
    exclude = parse.exclude or desire.exclude
    if parse.exclude is None and _said_again(exclude, dest_mention, containers):
        # "not the yellow box, the white one" - "no white one? the yellow one then": the
        # container ruled out before is the one asked for now
        exclude = None
    new = replace(
        desire,
        qty=qty,
        obj=obj,
        dest=dest,
        interrogative=interrogative,
        location=location,
        text=desire.text or parse.sentence.text,
        exclude=exclude,
    )
    return new, changes


def _told_otherwise(loose: Mention, dest: Mention) -> bool:
    """``dest`` says a colour or size other than the one ``loose`` says: another thing (two
    places combine: "the one on the left, at the front")."""
    return any(
        a is not None and b is not None and a != b
        for a, b in ((loose.color, dest.color), (loose.size, dest.size))
    )


def _said_again(excluded: Mention | None, dest: Mention, containers: frozenset[str]) -> bool:
    """``dest`` names again the container ``excluded`` ruled out: each of its colour, size
    and place that it says is the excluded one's, and its name, if any."""
    if excluded is None or excluded.name not in containers or dest.empty:
        return False
    said = [(a, b) for a, b in ((dest.color, excluded.color), (dest.size, excluded.size),
            (dest.location, excluded.location)) if a is not None]  # fmt: skip
    named = dest.name is None or dest.name == excluded.name
    return bool(said) and named and all(a == b for a, b in said)


def _place_only(m: Mention) -> bool:
    """A mention that says only where ("the one at the back right")."""
    return m.placed and without_place(m).empty


def without_place(m: Mention) -> Mention:
    """``m`` without any word of place (direction, rank, row)."""
    return replace(m, location=None, also=None, rank=None, row=None, row_rank=None)


_AXES = {"left": "y", "right": "y", "front": "x", "back": "x"}
_OPPOSITE = {"left": "right", "right": "left", "front": "back", "back": "front"}


def refine_place(before: ObjectSpec, after: ObjectSpec) -> ObjectSpec:
    """An answer to "I cannot tell which plum is on the left" that gives a direction across the
    first ("the front one") picks among those on the left: the front left one.

    >>> refine_place(ObjectSpec(location="left"), ObjectSpec(location="front")).also
    'left'
    """
    old, new = before.location, after.location
    # (a superlative that tied, "the leftmost": the front one of those is the front left one)
    ranked = before.rank not in (None, 1)
    if old is None or new is None or before.also or after.also or ranked or after.rank:
        return after
    if old not in _AXES or new not in _AXES or _AXES[old] == _AXES[new]:
        return after
    return replace(after, also=old)


_RELAXABLE = {"Obj_color": "color", "Obj_size": "size"}


def keep_restated(
    desire: Desire, said: Mention, questioned: tuple[Slot, ...], before: Desire | None = None
) -> Desire:
    """After "there is no small yellow block": the user restating one of the questioned
    attributes ("the yellow one") keeps it and drops the other questioned ones (the size).

    A value that *replaces* the one the robot complained about ("no, the small ones" after
    "there is no big green apple") is a correction of that value alone: the others stand.
    """
    attrs = {_RELAXABLE[s] for s in questioned if s in _RELAXABLE}
    restated = {a for a in attrs if getattr(said, a) is not None}
    if not restated or restated == attrs:
        return desire
    if before is not None and any(
        getattr(before.obj, a) not in (None, getattr(said, a)) for a in restated
    ):
        return desire
    cleared = {a: None for a in attrs - restated}
    return replace(desire, obj=replace(desire.obj, **cleared))  # type: ignore[arg-type]
