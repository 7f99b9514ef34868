"""The dialogue domain's names, typed once: the paper's Fig. 7 slots and the two topics.

Every module that names a slot or a topic uses these literals, so a misspelt slot is a type
error, not a question the robot silently never asks.
"""

from __future__ import annotations

from typing import Literal, get_args

#: A slot of the paper's Fig. 7 (contracts §2 ``slots``).
Slot = Literal[
    "location",
    "interrogative",
    "Obj_qty",
    "Obj_name",
    "Obj_location",
    "Obj_color",
    "Obj_size",
    "Des_name",
    "Des_location",
]
#: The two task topics (Figs. 6-7): asking about the scene, sorting objects.
Topic = Literal["ask", "sort"]

SLOTS: tuple[Slot, ...] = get_args(Slot)
TOPICS: tuple[Topic, ...] = get_args(Topic)
#: The slots of a sorting desire, in the order a full re-check asks them.
SORT_SLOTS: tuple[Slot, ...] = (
    "Obj_qty",
    "Obj_name",
    "Obj_color",
    "Obj_size",
    "Obj_location",
    "Des_name",
    "Des_location",
)


def about_object(slot: Slot) -> bool:
    """A slot of the object to move (Obj_*)."""
    return slot.startswith("Obj_")


def about_destination(slot: Slot) -> bool:
    """A slot of where it goes (Des_*)."""
    return slot.startswith("Des_")


def as_slot(name: str) -> Slot | None:
    """A free string (a case file's key) as a slot, or None when it names none."""
    for s in SLOTS:
        if s == name:
            return s
    return None
