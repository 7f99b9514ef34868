"""The turn after a proposal: "yes" executes it (and the history remembers it), "no" asks what
to change, new information changes the desire, anything else is asked again."""

from __future__ import annotations

from dataclasses import replace

from sortbot.dialogue.discourse import markers
from sortbot.dialogue.reply import Explanation, Reply
from sortbot.dialogue.rules import has_content, rejection_slots
from sortbot.dialogue.state import AwaitingWorld, Confirming, Done, Idle, Pending, Refusal
from sortbot.dialogue.turns import Turns
from sortbot.language.base import Parse
from sortbot.reasoning.intention import one_per_container
from sortbot.reasoning.interaction import assess_sort
from sortbot.reasoning.matching import names_containers
from sortbot.reasoning.slots import Slot, about_destination


class Confirmation(Turns):
    """Confirming, refusing or changing a proposal."""

    # -- confirmation ---------------------------------------------------------------------------
    def _on_confirmation(self, parse: Parse, confirming: Confirming) -> Reply:
        intention, outcome, pending = (
            confirming.intention,
            confirming.assessment,
            confirming.pending,
        )
        # "not in the left basket" at confirmation: another destination is wanted
        new_info = has_content(parse) or names_containers(self.belief, parse.exclude)
        if parse.affirm is True and not new_info:
            return self._execute(confirming)
        if parse.affirm is None and _go_ahead(parse) and not new_info:
            return self._execute(confirming)  # 放进去吧 / "put it in": the proposal said again
        several = bool(confirming.before) or outcome.key == "undo"
        if several and (parse.affirm is False or new_info):
            self.state = Idle()
            self._drop_plan()  # the whole plan is called off
            return Reply(self.book.say("cancelled"), "ask", ("interrogative", "Obj_name"))
        if parse.interrogative is not None and not parse.sort_cue:
            return self._ask_turn(parse)
        if self._turns_down_choice(parse, parse.sentence.text, markers(self.language.code)):
            return self._choose_again(confirming)
        if new_info:
            self._discuss(pending)  # a change at confirmation is reported back
            return self._sort_turn(self._changed_side(parse, confirming))
        if parse.affirm is False:
            return self._rejected(confirming)
        question = self.render.outcome(outcome, self.belief)
        if confirming.repeats >= 2:
            self.state = Idle()  # a third unclear answer: say so, do nothing
            return Reply(self.book.say("stuck"), "fail")
        self.state = replace(confirming, repeats=confirming.repeats + 1)
        key = "again" if confirming.repeats == 0 else "yes_or_no"
        first, *rest = one_per_container((*(i for i, _ in confirming.before), intention))
        return Reply(self.book.say(key, question=question), "confirm", (), first, then=tuple(rest))

    def _choose_again(self, confirming: Confirming) -> Reply:
        """The objects the robot chose are turned down: it takes others of those that fit
        (and says which); when every one has been turned down, the ones before the last.
        Nothing else of the proposal changes."""
        desire, chosen = confirming.pending.desire, confirming.assessment.objects
        fitting = {t.id for t in confirming.assessment.fitting}
        declined = desire.declined | {t.id for t in chosen}
        if len(fitting - declined) < len(chosen):
            declined = frozenset(t.id for t in chosen)  # round again, never the same ones
        desire = replace(desire, declined=declined)
        outcome = assess_sort(self.belief, desire)
        return self._reply_for(outcome, [], Pending(outcome.desire, confirming.pending.retrieved))

    def _changed_side(self, parse: Parse, confirming: Confirming) -> Parse:
        """ "No, the front one" at confirmation: see :meth:`Turns._side_of_change`."""
        return self._side_of_change(parse, confirming.pending.desire, confirming.assessment)

    def _rejected(self, confirming: Confirming) -> Reply:
        """A "no" at confirmation: ask what to change. The same proposal refused again means
        the answer did not help: ask about the other part first (the objects when the answer
        named only the container, else the destination), then say plainly it cannot tell."""
        key = (confirming.intention.objects, confirming.intention.to)
        before = self._refusals
        times = before.times + 1 if before.key == key else 1
        self._refusals = Refusal(key, times)
        slots = rejection_slots(confirming.assessment)
        if times == 1:
            self._discuss(confirming.pending, slots, "rejected")
            return Reply(self.book.say("rejected"), "ask", slots)
        if times > 2:
            self.state, self._refusals = Idle(), Refusal()
            return Reply(self.book.say("stuck"), "fail")
        if before.told_destination:
            # the container was just told and the same proposal came back: it is the
            # objects that are wrong ("which object, then?"), not the container again
            picked = ("Obj_location",) if slots[0] == "Obj_location" else ()  # several fit
            first = (*picked, *(s for s in _WHICH_OBJECT if s not in picked))
        else:
            first = tuple(s for s in slots if about_destination(s))
        slots = (*first, *(s for s in slots if s not in first))
        # the question names one side ("which container?"): a bare answer is about that side
        side = about_destination(slots[0])
        self._discuss(
            confirming.pending, tuple(s for s in slots if about_destination(s) == side), "rejected"
        )
        return Reply(
            self.book.say("rejected_again", question=self.book.say(f"ask_slot_{slots[0]}")),
            "ask",
            slots,
        )

    def _execute(self, confirming: Confirming) -> Reply:
        """The user said yes: the intentions go, in order, and the history remembers them."""
        intention, outcome, pending = (
            confirming.intention,
            confirming.assessment,
            confirming.pending,
        )
        self.state = Idle()
        self._drop_plan()
        steps = (*confirming.before, (intention, outcome))
        if any(assessed.key == "undo" for _, assessed in steps) and self.history:
            # what goes back is no longer "what I did"; what stays ("put one of them back")
            # still is
            undone = self.history[-1].batch
            back = {t.id for _, a in steps if a.key == "undo" for t in a.objects}
            kept = []
            for d in self.history:
                left = tuple(t for t in d.moved if d.batch != undone or t.id not in back)
                if left:
                    kept.append(replace(d, moved=left))
            self.history = kept
        # an undo on its own is what "what did you just do?" is then about
        self.put_back = (
            tuple(t for _, a in steps for t in a.objects) if outcome.key == "undo" else ()
        )
        if outcome.key == "undo":
            chain = (*(i for i, _ in confirming.before), intention)
            return Reply(self.book.say("execute"), "execute", (), chain[0], then=chain[1:])
        final: dict[str, object] = {"objects": list(intention.objects), "to": intention.to}
        # "undo that, I meant the right basket" is no sentence to learn a sorting case from
        learnable = not any(assessed.key == "undo" for _, assessed in confirming.before)
        if learnable and self.retain_after_execution:
            self.state = AwaitingWorld(pending, final)
        elif learnable:
            self._retain(pending.desire, pending.retrieved, final)
        batch = self.history[-1].batch + 1 if self.history else 1
        for did, assessed in steps:
            if assessed.destination is not None and assessed.key != "undo":
                self.history.append(
                    Done(did, assessed.objects, assessed.destination, batch, assessed.desire)
                )
        chain = one_per_container(tuple(i for i, _ in steps))
        return Reply(
            self.book.say("execute"),
            "execute",
            (),
            chain[0],
            explanation=Explanation(notes=("confirmed",)),
            then=chain[1:],
        )


#: the object asked about again when the container was not what was wrong: what it is first
_WHICH_OBJECT: tuple[Slot, ...] = ("Obj_name", "Obj_color", "Obj_size", "Obj_location", "Obj_qty")


def _go_ahead(parse: Parse) -> bool:
    """A sorting verb and nothing else (放进去, 放吧, 拿吧): the proposal told to go ahead."""
    return (
        parse.sort_cue
        and parse.interrogative is None
        and not parse.unknown
        and not parse.correction
        and parse.exclude is None
        and not parse.any_choice
    )
