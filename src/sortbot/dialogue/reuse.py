"""The last two steps of the CBR cycle inside a session: reuse a case's solution for a
complete desire, and retain a confirmed desire as a new case (at once, or once the world
says the executed intention succeeded)."""

from __future__ import annotations

from sortbot.dialogue.core import SessionCore
from sortbot.dialogue.state import AwaitingWorld, Idle
from sortbot.reasoning.cases import PICK_AND_PLACE, Case
from sortbot.reasoning.desire import Desire
from sortbot.reasoning.intention import Intention, intention_for
from sortbot.reasoning.interaction import Assessment
from sortbot.reasoning.learning import LEARN_THRESHOLD
from sortbot.reasoning.retrieval import Retrieved


class CaseCycle(SessionCore):
    """Reuse and retain."""

    def _intention(self, outcome: Assessment) -> Intention:
        case = self.cases.index.reuse(outcome.desire.slot_values(), "sort")
        steps = case.solution if case is not None else PICK_AND_PLACE
        if all(s.op == "answer" for s in steps):
            steps = PICK_AND_PLACE  # no motion in the case (or no case): the default one
        return intention_for(outcome, steps, self.cases.home)

    # -- case learning --------------------------------------------------------------------------
    def report_outcome(self, succeeded: bool) -> Case | None:
        """The world's verdict on the last confirmed intention (``retain_after_execution``):
        its case is retained only when it succeeded; a failed or partly failed execution
        stores nothing. Returns the new case, if one was learned."""
        awaiting = self.state
        if not isinstance(awaiting, AwaitingWorld):
            return None
        self.state = Idle()
        if not succeeded:
            return None
        return self._retain(awaiting.pending.desire, awaiting.pending.retrieved, awaiting.final)

    def _retain(
        self, desire: Desire, retrieved: Retrieved | None, final: dict[str, object]
    ) -> Case | None:
        if not self.learn or not desire.text:
            return None
        if retrieved is not None and retrieved.similarity >= LEARN_THRESHOLD:
            return None
        topic = desire.topic or "sort"
        template = self.cases.index.reuse(desire.slot_values(), topic)
        solution = template.solution if template is not None else PICK_AND_PLACE
        return self.cases.retain(topic, desire.text, desire.slot_values(), solution, final)
