"""One robot turn as other programs see it (contracts §2)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

from sortbot.reasoning.intention import Intention

Act = Literal["ask", "mismatch", "confirm", "execute", "inform", "fail", "greet"]


@dataclass(frozen=True)
class Explanation:
    """Why the robot said what it said (for ``sortbot chat --explain``)."""

    case_id: str | None = None
    similarity: float | None = None
    topic: str | None = None
    filled: tuple[tuple[str, str], ...] = ()
    map_match: float | None = None
    missing: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class Reply:
    """A robot turn: text for the person, and the machine-readable act."""

    text: str
    act: Act
    slots: tuple[str, ...] = ()
    intention: Intention | None = None
    answer: dict[str, Any] | None = None
    explanation: Explanation = field(default_factory=Explanation, compare=False)
    #: several commands in one utterance: what follows ``intention``, in order
    then: tuple[Intention, ...] = ()

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "text": self.text,
            "act": self.act,
            "slots": list(self.slots),
            "intention": self.intention.to_json() if self.intention else None,
            "answer": self.answer,
        }
        if self.then:
            out["then"] = [i.to_json() for i in self.then]
        return out

    @property
    def intentions(self) -> tuple[Intention, ...]:
        """Every intention of the reply, in the order they are to be carried out."""
        return ((self.intention,) if self.intention else ()) + self.then
