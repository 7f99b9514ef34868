"""Undo and questions about what the robot did ("what did you do?", "where did you put the
lemon?", "put it back"), answered from the session's history (issue 9 §2)."""

from __future__ import annotations

from sortbot.dialogue.core import SessionCore
from sortbot.dialogue.discourse import Markers
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.state import Confirming, Done, Pending
from sortbot.reasoning.belief import Thing
from sortbot.reasoning.cases import PICK_AND_PLACE
from sortbot.reasoning.desire import Desire
from sortbot.reasoning.intention import Intention, return_solution
from sortbot.reasoning.interaction import Assessment, without_location
from sortbot.reasoning.matching import fits


class Memory(SessionCore):
    """The history of what was executed, and the turns that ask about it or undo it."""

    def _memory_turn(self, text: str, m: Markers) -> Reply | None:
        """Undo and questions about what the robot did, answered from the session's history."""
        if m.says(text, m.undo):
            rest = self._beside_undo(text, m)
            if rest is not None:
                # "put it back and put it in the right basket instead": the second part is
                # not acted on, so it is said back and nothing moves (never half a request)
                part = rest if len(rest) <= 80 else rest[:77] + "..."
                return Reply(self.book.say("undo_and_more", part=part), "ask", self._asked)
            return self._undo()
        if m.says(text, m.what_did_you_do):
            if not self.history:
                return Reply(self.book.say("did_nothing"), "inform", (), None, {"objects": []})
            batch = self._last_batch()
            said = [self.book.say("did", **self._done_words(d, d.moved)) for d in batch]
            return Reply(
                self.render.w.sentence_gap.join(said),
                "inform",
                (),
                None,
                {"objects": [i for d in batch for i in d.intention.objects]},
            )
        if m.says(text, m.where_did_you_put):
            spec = self._lp(text, self.vocab).obj
            for done in reversed(self.history):
                moved = tuple(t for t in done.moved if fits(t, without_location(spec)))
                if moved:
                    return Reply(
                        self.book.say("did_put", **self._done_words(done, moved)),
                        "inform",
                        (),
                        None,
                        {"objects": [t.id for t in moved]},
                    )
        return None  # nothing of the kind was moved: an ordinary "where is …?" question

    def _beside_undo(self, text: str, m: Markers) -> str | None:
        """What an undo utterance asks for besides the undo ("…, and put it in the right
        basket instead"): the words left when the undo phrases are taken out, if they name
        an object, a destination or a question."""
        rest, at = [], 0
        for start, end in m.find(text, m.undo):
            rest.append(text[at:start])
            at = end
        rest.append(text[at:])
        if self._names_the_undone(rest[0]):
            rest[0] = ""  # "把那个苹果放回去": the object put back, said before the undo
        left = " ".join(r.strip(" ,，.。!！;；") for r in rest if r.strip(" ,，.。!！;；"))
        if not left:
            return None
        p = self._lp(left, self.vocab)
        if p.obj.empty and p.dest.empty and p.interrogative is None:
            return None  # "no, put it back please", "undo it, thanks"
        return left

    def _names_the_undone(self, before: str) -> bool:
        """The words before an undo name nothing else than what the last confirmation moved
        (把它放回去, 把大红苹果放回去)."""
        p = self._lp(before, self.vocab)
        if not p.dest.empty or p.interrogative is not None:
            return False
        if p.obj.empty:
            return True  # "把它放回去": no name, only the undo's own words
        if not self.history:
            return False
        spec = without_location(p.obj)
        return any(fits(t, spec) for d in self._last_batch() for t in d.moved)

    def _done_words(self, done: Done, moved: tuple[Thing, ...]) -> dict[str, str]:
        return {
            "objects": self.render.things(moved),
            "destination": self.render.container(done.destination, self.belief),
        }

    def _last_batch(self) -> tuple[Done, ...]:
        """What the last confirmation executed (several commands said at once: all of them)."""
        last = self.history[-1].batch
        return tuple(d for d in self.history if d.batch == last)

    def _undo(self) -> Reply:
        """ "put it back": return intentions for what the last confirmation moved, the last
        moved first, to be confirmed together."""
        if not self.history:
            return Reply(self.book.say("undo_nothing"), "inform", (), None, {"objects": []})
        steps = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
        undos: list[tuple[Intention, Assessment]] = []
        tasks: list[str] = []
        for done in reversed(self._last_batch()):
            now = []
            for t in done.moved:
                current = next((b for b in self.belief.things if b.id == t.id), None)
                now.append((t.id, current.xyz if current else done.destination.xyz))
            intention = return_solution(
                steps, tuple(now), tuple(t.xyz for t in done.moved), done.destination.id,
                self.cases.home,
            )  # fmt: skip
            many = len(done.moved) > 1
            tasks.append(
                self.book.say(
                    "undo_task",
                    objects=self.render.things(done.moved),
                    container=self.render.container(done.destination, self.belief),
                    them=self.book.say("them" if many else "it"),
                    they_were=self.book.say("they_were" if many else "it_was"),
                )
            )
            undo = Assessment("complete", "undo", (), Desire(topic="sort"), objects=done.moved,
                              destination=done.destination)  # fmt: skip
            undos.append((intention, undo))
        (first, _), *_ = undos
        if len(undos) == 1:
            done = self.history[-1]
            many = len(done.moved) > 1
            text = self.book.say(
                "undo_confirm",
                objects=self.render.things(done.moved),
                container=self.render.container(done.destination, self.belief),
                them=self.book.say("them" if many else "it"),
                they_were=self.book.say("they_were" if many else "it_was"),
            )
        else:
            text = self.book.say(
                "confirm_several",
                first=tasks[0],
                rest=self.book.say("then_sep").join(tasks[1:]),
            )
        *before, (last, assessed) = undos
        pending = Pending(Desire(topic="sort"), None)
        self.state = Confirming(pending, last, assessed, before=tuple(before))
        rest = tuple(i for i, _ in undos[1:])
        return Reply(text, "confirm", (), first, then=rest)
