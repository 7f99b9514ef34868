"""A correction right after the robot executed a move ("no, I meant the other basket", "sorry,
it should go in the box"): the objects just moved are moved again, from where they are now
into the container the correction names, to be confirmed like any proposal (issue 9 §1
corrections replace)."""

from __future__ import annotations

from dataclasses import replace

from sortbot.dialogue.discourse import Markers
from sortbot.dialogue.memory import Memory, described, names_nothing
from sortbot.dialogue.other import Others
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.state import Confirming, Idle
from sortbot.language.base import Mention
from sortbot.reasoning.belief import Belief, Thing
from sortbot.reasoning.interaction import without_location
from sortbot.reasoning.matching import fits


class Again(Memory, Others):
    """Moving what was just moved again, when the user corrects where it went."""

    def _moved_again(self, text: str, m: Markers) -> Reply | None:
        """The correction's reply, or None when the utterance is no correction of the move
        just executed (then it is read as usual)."""
        if not self._just_moved():
            return None
        parse = self._lp(text, self.vocab)
        if parse.interrogative is not None or self._rest_of_objects(text):
            return None  # ("now the others in the left basket": the rest, not these again)
        parse = self._opposite(parse, text, m) or self._other(parse, text, m)
        if parse.dest.empty:
            return None
        # a correction ("no, I meant …", "oops, …"), or where "it" should go instead
        corrects = parse.correction or parse.affirm is False or names_nothing(parse.obj)
        if not corrects:
            return None
        moved = tuple(t for d in self._last_batch() for t in d.moved)
        bare = parse.obj == parse.dest
        if not bare and not names_nothing(parse.obj) and not _names(parse.obj, moved):
            return None  # "no, put the pear in the box": a new request
        self._suppose(self._loose(moved))
        self.state = Idle()
        corrected = replace(
            parse,
            obj=described(moved),
            qty=len(moved),
            sort_cue=True,
            correction=False,
            affirm=None,
        )
        reply = self._on_utterance(corrected)
        confirming = self.state
        if reply.act != "confirm" or not isinstance(confirming, Confirming) or confirming.before:
            return reply
        then = confirming.assessment
        old = self.history[-1].destination
        if then.destination is None:
            return reply
        if then.destination.id == old.id:
            # "no, the brown basket" when that is where it went: nothing to move
            self.state = Idle()
            self._drop_plan()
            said = self.book.say(
                "already_there",
                objects=self.render.things(then.objects),
                container=self.render.container(old, self.belief),
            )
            return Reply(said, "ask", ("interrogative", "Obj_name"))
        many = len(then.objects) > 1
        text = self.book.say(
            "confirm_again",
            objects=self.render.things(then.objects),
            container=self.render.container(old, self.belief),
            them=self.book.say("them" if many else "it"),
            destination=self.render.container(then.destination, self.belief, then.desire.dest),
        )
        return replace(reply, text=text)

    def _loose(self, moved: tuple[Thing, ...]) -> Belief:
        """The table with only the objects just moved as candidates, where they are now (in
        the container they were put in, or where the belief last saw them)."""
        done = self._last_batch()
        now: dict[int, Thing] = {}
        for d in done:
            for t in d.moved:
                current = self._now(t, d)
                now[current.id if current else t.id] = replace(
                    current or t, inside=None, xyz=(current or d.destination).xyz
                )
        kept = tuple(now.pop(b.id, b) for b in self.belief.things if b.id in now or b.container)
        return Belief(kept + tuple(now.values()))


def _names(said: Mention, moved: tuple[Thing, ...]) -> bool:
    """The correction names (some of) what was just moved ("no, the orange goes in the box")."""
    spec = without_location(said)
    return any(fits(t, spec) for t in moved)
