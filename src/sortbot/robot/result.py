"""The results of the robot's acts and turns, as values other programs can keep."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from sortbot.control.outcome import Outcome
from sortbot.dialogue.reply import Reply
from sortbot.reasoning.cases import Case
from sortbot.reasoning.intention import Intention
from sortbot.robot.look import Look

#: Why an intention did not run to its checked end.
ActProblem = Literal[
    "unmatched",  # a perceived object it names has no twin in the world: nothing moved
    "emergency_stop",  # stopped (Ctrl-C or :meth:`Robot.stop`) while the arm moved
    "nothing_to_return",  # a return, but nothing the robot moved is still where it put it
]


@dataclass(frozen=True)
class Moved:
    """One object a sort placed (world ids): where it was picked from and the container."""

    object_id: int
    came_from: tuple[float, float, float]
    into: int


@dataclass(frozen=True)
class ActResult:
    """What :meth:`sortbot.robot.Robot.act` did with an intention (in the dialogue's ids).

    ``outcome`` is control's checked outcome, in the world's ids, or None when nothing ran to
    its end (``problem`` says why); ``told`` is what the robot says about it."""

    intention: Intention
    outcome: Outcome | None
    told: str
    problem: ActProblem | None = None

    @property
    def ok(self) -> bool:
        """The world confirms every object is where the user wanted it, nothing else moved."""
        return self.outcome is not None and self.outcome.ok


@dataclass(frozen=True)
class TurnResult:
    """One user turn through the whole robot: the reply; when it executes, what each of its
    intentions did (in order; after a failure the rest are left), the case learned (only if
    the world confirmed all of it) and the look taken afterwards."""

    reply: Reply
    acts: tuple[ActResult, ...] = ()
    learned: Case | None = None
    look: Look | None = None

    @property
    def ok(self) -> bool:
        """Every intention of the reply ran and the world confirms each."""
        return (
            bool(self.acts)
            and len(self.acts) == len(self.reply.intentions)
            and all(a.ok for a in self.acts)
        )
