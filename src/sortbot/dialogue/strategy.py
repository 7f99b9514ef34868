"""Never stuck in a loop: what the robot says when the same question got an answer that did not
help.

The first time a question must be asked again it says so ("Sorry, I still need to know …");
the next time it changes strategy: it lists the concrete choices when objects are to be told
apart ("the one at the front left or the one at the back right?"), and it asks about another of
the slots that would settle it; then it goes on through the other slots. No sentence is said
verbatim more than twice: when every way of asking is used up, the robot says plainly that it
cannot tell what is meant and starts afresh.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from sortbot.reasoning.belief import Thing
from sortbot.reasoning.slots import Slot

#: Choices listed by name and place, at most this many (more is no choice, it is a list).
MAX_CHOICES = 4


@dataclass(frozen=True)
class Turn:
    """A question to say: its words, the slots it asks, and whether the discussion goes on."""

    text: str
    slots: tuple[Slot, ...]
    gives_up: bool = False


def rotate(slots: tuple[Slot, ...], by: int) -> tuple[Slot, ...]:
    """The slots with the first ``by`` moved to the end (another slot asked first).

    >>> rotate(("Obj_color", "Obj_location"), 1)
    ('Obj_location', 'Obj_color')
    """
    if not slots:
        return slots
    k = by % len(slots)
    return (*slots[k:], *slots[:k])


def escalate(
    text: str,
    slots: tuple[Slot, ...],
    repeats: int,
    fitting: Sequence[Thing],
    say: Callable[..., str],
    describe: Callable[[Sequence[Thing]], list[str]],
    choices: Callable[[Sequence[str]], str],
) -> Turn:
    """The ``repeats``-th time (0 = first) a question is due: how to put it this time."""
    if repeats == 0:
        return Turn(text, slots)
    if repeats == 1:
        return Turn(say("again", question=text), slots)
    step = repeats - 1
    if step > len(slots):
        return Turn(say("stuck"), (), gives_up=True)
    asked = rotate(slots, step)
    question = say(f"ask_slot_{asked[0]}")
    if 1 < len(fitting) <= MAX_CHOICES and step == 1:
        listed = choices(describe(fitting))
        return Turn(say("choose", choices=listed, question=question), asked)
    return Turn(say("cannot_tell", question=question), asked)
