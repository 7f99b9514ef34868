"""Task topic trees (Figs. 6-7), their valid-state flags (eqs. 17-19) and the guidance base
(eqs. 20-21).

A tree has a topic node (AND over its children, eq. 18), intermediate nodes (OR over their
children, eq. 19) and leaf nodes holding one slot each (valid when the desire has that
attribute, eq. 17). Every node owns its dialogue-generating function: given the node state it
returns a :class:`Guidance` (what to ask and which slots), independently of every other node, so
a new slot or topic is one more node.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from sortbot.reasoning.desire import Desire
from sortbot.reasoning.slots import Slot, Topic


@dataclass(frozen=True)
class Guidance:
    """A guidance solution (eq. 21): a message key for the phrasebook and the slots asked."""

    key: str
    slots: tuple[Slot, ...]


GuideFn = Callable[[Desire], Guidance]
Test = Callable[[Desire], bool]


@dataclass(frozen=True)
class Leaf:
    """A leaf node: one slot of Fig. 7, valid when the desire holds it (eq. 17)."""

    slot: Slot
    test: Test
    guide: GuideFn

    def valid(self, desire: Desire) -> bool:
        return self.test(desire)


@dataclass(frozen=True)
class OrNode:
    """An intermediate node: valid when any child is (eq. 19)."""

    name: str
    children: tuple[Leaf, ...]
    guide: GuideFn

    def valid(self, desire: Desire) -> bool:
        return any(c.valid(desire) for c in self.children)  # eq. 19


Child = Leaf | OrNode


@dataclass(frozen=True)
class TopicTree:
    """A topic node: valid (desire complete) when every child is (eq. 18)."""

    topic: Topic
    children: tuple[Child, ...]
    guide: GuideFn = field(default=lambda d: Guidance("ask_task", ()))

    def valid(self, desire: Desire) -> bool:
        return all(c.valid(desire) for c in self.children)  # eq. 18

    def missing(self, desire: Desire) -> tuple[Child, ...]:
        """The children whose flag is 0, in the order guidance asks about them."""
        return tuple(c for c in self.children if not c.valid(desire))

    def missing_names(self, desire: Desire) -> tuple[str, ...]:
        """The names (slot or intermediate node) of the invalid children, for explanations."""
        return tuple(c.slot if isinstance(c, Leaf) else c.name for c in self.missing(desire))

    def node_state(self, desire: Desire) -> tuple[bool, ...]:
        """The binary valid-state vector of eq. 21's ``node_state``."""
        return tuple(c.valid(desire) for c in self.children)

    def guidance(self, desire: Desire) -> Guidance | None:
        """Eq. 21: the first invalid node's guidance solution (None when complete)."""
        missing = self.missing(desire)
        return missing[0].guide(desire) if missing else None


def _const(key: str, *slots: Slot) -> GuideFn:
    def guide(_: Desire) -> Guidance:
        return Guidance(key, slots)

    return guide


def _ask_destination(desire: Desire) -> Guidance:
    # One question for the whole destination while neither part is known (paper: "where are
    # you going to put them?"); a narrower one when only one part is missing.
    if desire.dest.name is None and desire.dest.location is None:
        return Guidance("ask_destination", ("Des_name", "Des_location"))
    if desire.dest.name is None:
        return Guidance("ask_des_name", ("Des_name",))
    return Guidance("ask_des_location", ("Des_location",))


def _open_question(d: Desire) -> bool:
    """ "What is there?" needs no object; "how many?" only when a container is named, or
    meant and not yet named ("how many in it?", 里头有几样: the robot asks which one)."""
    if d.interrogative == "what":
        return True
    place = d.location
    named = place is not None and (
        place.name not in (None, "platform")
        or bool(place.location or place.color)  # "how many in the white one?"
        or (place.empty and bool(place.word))
    )
    return d.interrogative == "how_many" and named


def _has_object(d: Desire) -> bool:
    """The object is named, or picked by the row it stands in ("the middle one of the back
    row": a row is a row of objects), by a landmark (篮子前面的那个) or by its place among
    the things on the platform ("the one at the front left")."""
    o = d.obj
    return bool(o.name or o.names or o.unknown_name or o.row or o.near or o.location)


SORTING = TopicTree(
    topic="sort",
    children=(
        OrNode(
            "object",
            (
                Leaf("Obj_name", _has_object, _const("ask_object", "Obj_name")),
                Leaf(
                    "Obj_color", lambda d: d.obj.color is not None, _const("ask_object", "Obj_name")
                ),
                Leaf(
                    "Obj_size", lambda d: d.obj.size is not None, _const("ask_object", "Obj_name")
                ),
            ),
            _const("ask_object", "Obj_name", "Obj_color"),
        ),
        Leaf("Obj_qty", lambda d: d.qty is not None, _const("ask_qty", "Obj_qty")),
        Leaf(
            "Des_name",
            lambda d: d.dest_id is not None or d.dest.name is not None or bool(d.dest.unknown_name),
            _ask_destination,
        ),
        Leaf(
            "Des_location",
            lambda d: d.dest_id is not None or d.dest.location is not None,
            _ask_destination,
        ),
    ),
    guide=_const("ask_task"),
)

ASKING = TopicTree(
    topic="ask",
    children=(
        Leaf(
            "interrogative",
            lambda d: d.interrogative is not None,
            _const("ask_question", "interrogative"),
        ),
        OrNode(
            "subject",
            (
                Leaf("interrogative", _open_question, _const("ask_subject", "Obj_name")),
                Leaf("Obj_name", _has_object, _const("ask_subject", "Obj_name")),
                Leaf(
                    "Obj_color",
                    lambda d: d.obj.color is not None,
                    _const("ask_subject", "Obj_name"),
                ),
                Leaf(
                    "Obj_size", lambda d: d.obj.size is not None, _const("ask_subject", "Obj_name")
                ),
            ),
            _const("ask_subject", "Obj_name"),
        ),
    ),
    guide=_const("ask_task"),
)

TREES: dict[Topic, TopicTree] = {"sort": SORTING, "ask": ASKING}
