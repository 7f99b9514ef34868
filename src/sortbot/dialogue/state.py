"""The session's explicit state: idle, discussing a desire, confirming an intention, or
awaiting the world's verdict on an executed one (instead of a handful of nullable fields).

Each state is a frozen value; a turn maps (state, utterance) to (state, reply), so what the
robot remembers between turns is exactly what the current state holds.
"""

from __future__ import annotations

from dataclasses import dataclass

from sortbot.reasoning.belief import Thing
from sortbot.reasoning.desire import Desire
from sortbot.reasoning.intention import Intention
from sortbot.reasoning.interaction import Assessment
from sortbot.reasoning.retrieval import Retrieved
from sortbot.reasoning.slots import Slot


@dataclass(frozen=True)
class Pending:
    """A desire under discussion, with the case retrieval found for it."""

    desire: Desire
    retrieved: Retrieved | None


@dataclass(frozen=True)
class Idle:
    """No desire under discussion (a question just answered, a task just done)."""


@dataclass(frozen=True)
class Discussing:
    """A desire is being completed or repaired: ``asked`` are the slots the robot just asked
    about (or complained about); ``key`` is the phrasebook key of what it said."""

    pending: Pending
    asked: tuple[Slot, ...] = ()
    key: str = ""
    said: str = ""  # the question as first worded (before any change of strategy)
    repeats: int = 0  # how often that question followed an answer that did not help
    #: the containers a "which one?" offered because a place did not single one out (the
    #: tray and the bowl, both at the back): a place said next is judged among them
    offered: tuple[Thing, ...] = ()


@dataclass(frozen=True)
class Confirming:
    """The robot proposed ``intention`` and waits for yes or no."""

    pending: Pending
    intention: Intention
    assessment: Assessment
    repeats: int = 0  # answers that were neither yes nor no nor a change
    #: several commands confirmed together: the earlier ones, in order (``intention`` last)
    before: tuple[tuple[Intention, Assessment], ...] = ()


@dataclass(frozen=True)
class AwaitingWorld:
    """The user confirmed; the intention is being executed and its case is learned only if
    the world says it succeeded (``Session.report_outcome``)."""

    pending: Pending
    final: dict[str, object]


@dataclass(frozen=True)
class Done:
    """One executed intention in the session's history (for "put it back", "what did you
    just do?", "where did you put the pear?")."""

    intention: Intention
    moved: tuple[Thing, ...]  # the objects as they were before the move (where they came from)
    destination: Thing
    batch: int = 0  # the confirmation it was executed with (several commands share one)
    desire: Desire | None = None  # what was asked for ("one more": the same again)


@dataclass(frozen=True)
class Plan:
    """Several commands said in one utterance: the ones confirmed so far (with what they
    move) and the texts still to discuss."""

    ready: tuple[tuple[Intention, Assessment], ...] = ()
    queue: tuple[str, ...] = ()
    #: "the green ball and the pink block" with no pink block: the part that is there waits
    #: (first in the queue) while the other is discussed; an answer that names it again
    #: ("just the green ball") or withdraws the other ("forget the block") leaves it alone
    beside: str | None = None
    #: a number said for the parts together that is every one of each ("plasters and
    #: bandages" - "how many plasters?" - "all four", with two of each): the parts still to
    #: come whose number was not said take all of theirs
    all_of_each: bool = False
    #: the text of the part being discussed ("the cup and the bowl into the bin": "the cup
    #: into the bin"), so a place it names that the table lacks, once replaced ("no bin? the
    #: basket then"), is replaced for the parts after it that name that place too
    current: str | None = None


@dataclass(frozen=True)
class Refusal:
    """The last proposal refused ("no"), how often in a row, and whether the answer to "what
    should I change?" named a container and no object (then the container was not wrong)."""

    key: tuple[object, ...] = ()
    times: int = 0
    told_destination: bool = False


State = Idle | Discussing | Confirming | AwaitingWorld
