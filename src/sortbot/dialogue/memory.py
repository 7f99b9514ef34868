"""Undo and questions about what the robot did ("what did you do?", "where did you put the
lemon?", "put it back"), answered from the session's history (issue 9 §2)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from sortbot.dialogue.commands import Commands
from sortbot.dialogue.discourse import Markers
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.state import Confirming, Done, Idle, Pending, Plan
from sortbot.language.base import Mention
from sortbot.reasoning.belief import Belief, Thing
from sortbot.reasoning.cases import PICK_AND_PLACE
from sortbot.reasoning.desire import Desire, replenish, without_place_words
from sortbot.reasoning.intention import Intention, return_solution
from sortbot.reasoning.interaction import Assessment, assess_sort, without_location
from sortbot.reasoning.matching import fits


class Memory(Commands):
    """The history of what was executed, and the turns that ask about it or undo it."""

    def _memory_turn(self, text: str, m: Markers) -> Reply | None:
        """Undo and questions about what the robot did, answered from the session's history."""
        text = m.object_after_particle(text)
        if m.says(text, m.undo):
            rest = self._beside_undo(text, m) if self.history else None
            if rest is not None and rest.new:
                return self._undo_then(rest.text, m)
            if rest is not None:
                # "put the green apple back" when the green apple was not moved: not this
                # undo, so it is said back and nothing moves
                part = rest.text if len(rest.text) <= 80 else rest.text[:77] + "..."
                return Reply(self.book.say("undo_not_moved", part=part), "ask", self._asked)
            return self._undo(self._undo_selection(text, m) if self.history else None)
        if m.says(text, m.what_did_you_do):
            back = self.put_back
            if back:
                many = len(back) > 1
                back_text = self.book.say(
                    "did_undo",
                    objects=self.render.things(back),
                    they_were=self.book.say("they_were" if many else "it_was"),
                )
                return Reply(back_text, "inform", (), None, {"objects": [t.id for t in back]})
            if not self.history:
                return Reply(self.book.say("did_nothing"), "inform", (), None, {"objects": []})
            batch = self._last_batch()
            said = [self.book.say("did", **self._done_words(d, d.moved)) for d in batch]
            return Reply(
                self.render.w.sentence_gap.join(said),
                "inform",
                (),
                None,
                {"objects": [t.id for d in batch for t in d.moved]},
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

    def _one_more(self, text: str, m: Markers) -> Reply | None:
        """ "再来一个", "再拿两个", "再来一个红的": more of what the last move was asked for,
        into the same container (unless a new one is said), from what is still on the table;
        None when the utterance is no such request (it names a kind of its own, or asks)."""
        last = self.history[-1] if self.history else None
        if last is None or last.desire is None or not isinstance(self.state, Idle):
            return None
        if not m.says(text, m.one_more):
            return None
        parse = self._lp(text, self.vocab)
        said = parse.obj
        if parse.interrogative is not None or said.name or said.names or said.unknown_name:
            return None  # 再拿一个苹果: a request of its own
        dest = parse.dest if parse.dest != said else Mention()
        if parse.dest == said:
            parse = replace(parse, dest=Mention())
        same = last.destination
        # the same kind of thing; where the last one stood only told which it was
        obj = replace(without_place_words(last.desire.obj), thing=None)
        into = (
            Mention()
            if not dest.empty
            else replace(
                last.desire.dest, name=same.name, names=frozenset({same.name}), thing=same.id
            )
        )
        base = replace(
            last.desire, qty=None, exclude=None, obj=obj, dest=into, dest_id=None, text=""
        )
        qty = parse.qty if parse.qty is not None else 1
        desire, _ = replenish(base, replace(parse, qty=qty), (), self.vocab.containers)
        self._suppose(self._after_moves())
        retrieved = self._retrieve(parse, ("sort",), desire.slot_values())
        outcome = assess_sort(self.belief, desire)
        return self._reply_for(outcome, [], Pending(outcome.desire, retrieved))

    def _after_moves(self) -> Belief:
        """The table with what the history moved in the containers it went to (a session
        that is told no new look still sees it where it was)."""
        put = {t.id: d.destination for d in self.history for t in d.moved}
        return Belief(
            tuple(
                replace(t, inside=put[t.id].id, xyz=put[t.id].xyz)
                if t.id in put and t.inside is None and not t.container
                else t
                for t in self.belief.things
            )
        )

    def _beside_undo(self, text: str, m: Markers) -> Beside | None:
        """What an undo utterance asks for besides the undo ("…, and put it in the right
        basket instead"), or the thing it names that was not just moved ("put the green
        apple back"); None for an undo and nothing else."""
        rest, at, named = [], 0, []
        for start, end, gap in m.matches(text, m.undo):
            rest.append(text[at:start])
            at = end
            if gap is not None:
                named.append(text[gap[0] : gap[1]])  # "put the big pear back"
        rest.append(text[at:])
        if self._names_the_undone(rest[0]):
            rest[0] = ""  # "把那个苹果放回去": the object put back, said before the undo
        strip = " ,，.。!！;；"
        for said in named:
            if not self._names_the_undone(said):
                return Beside(said.strip(strip), False)
        left = " ".join(r.strip(strip) for r in rest if r.strip(strip))
        if not left:
            return None
        p = self._lp(left, self.vocab)
        if p.obj.empty and p.dest.empty and p.interrogative is None:
            return None  # "no, put it back please", "undo it, thanks"
        # what is said after the undo, or a place to put things, is a new instruction; an
        # object said before it and nothing else is what the user wants put back
        after = any(r.strip(strip) for r in rest[1:])
        return Beside(left, (after or not p.dest.empty) and p.interrogative is None)

    def _undo_selection(self, text: str, m: Markers) -> frozenset[int] | None:
        """ "Put one of them back", "take the green one back out", "put two back": the ids of
        the moved objects the undo's own words pick (a kind, a colour, a size, a number; the
        last moved first), or None for all of them."""
        moved = [t for d in self._last_batch() for t in d.moved]
        said = [text[g[0] : g[1]] for _, _, g in m.matches(text, m.undo) if g is not None]
        spans = m.matches(text, m.undo)
        if spans:
            said.append(text[: spans[0][0]])  # "the green one, put it back"
        chosen = moved
        for words in (w for w in said if w.strip()):
            p = self._lp(words, self.vocab)
            spec = without_location(p.obj)
            if spec.name or spec.names or spec.color or spec.size:
                chosen = [t for t in chosen if fits(t, spec)] or chosen
            if isinstance(p.qty, int) and 0 < p.qty < len(chosen):
                chosen = chosen[len(chosen) - p.qty :]
        return frozenset(t.id for t in chosen) if len(chosen) < len(moved) else None

    def _names_the_undone(self, before: str) -> bool:
        """The words before an undo name nothing else than what the last confirmation moved
        (把它放回去, 把大红苹果放回去)."""
        p = self._lp(before, self.vocab)
        bare = p.obj == p.dest  # "the big red one": a phrase that could name either
        if (not p.dest.empty and not bare) or p.interrogative is not None:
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

    def _undo_steps(
        self, only: frozenset[int] | None = None
    ) -> list[tuple[Intention, Assessment, str]]:
        """The return intentions for what the last confirmation moved (``only`` those ids),
        the last moved first, each with its assessment and its wording as one task of
        several."""
        steps = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
        out: list[tuple[Intention, Assessment, str]] = []
        for done in reversed(self._last_batch()):
            back = tuple(t for t in done.moved if only is None or t.id in only)
            if not back:
                continue
            now = []
            for t in back:
                current = self._now(t, done)
                now.append((t.id, current.xyz if current else done.destination.xyz))
            intention = return_solution(
                steps, tuple(now), tuple(t.xyz for t in back), done.destination.id,
                self.cases.home,
            )  # fmt: skip
            undo = Assessment("complete", "undo", (), Desire(topic="sort"), objects=back,
                              destination=done.destination)  # fmt: skip
            out.append((intention, undo, self.render.task(undo, self.belief)))
        return out

    def _undo(self, only: frozenset[int] | None = None) -> Reply:
        """ "put it back": return intentions for what the last confirmation moved (``only``
        those: "put one of them back"), the last moved first, to be confirmed together."""
        self._drop_plan()
        if not self.history:
            return Reply(self.book.say("undo_nothing"), "inform", (), None, {"objects": []})
        undos = self._undo_steps(only)
        if len(undos) == 1:
            back = undos[0][1]
            many = len(back.objects) > 1
            text = self.book.say(
                "undo_confirm",
                objects=self.render.things(back.objects),
                container=self.render.container(back.destination, self.belief),  # type: ignore[arg-type]
                them=self.book.say("them" if many else "it"),
                they_were=self.book.say("they_were" if many else "it_was"),
            )
        else:
            text = self.book.say(
                "confirm_several",
                first=undos[0][2],
                rest=self.book.say("then_sep").join(task for _, _, task in undos[1:]),
            )
        *before, (last, assessed, _) = undos
        pending = Pending(Desire(topic="sort"), None)
        self.state = Confirming(pending, last, assessed, before=tuple((i, a) for i, a, _ in before))
        return Reply(text, "confirm", (), undos[0][0], then=tuple(i for i, _, _ in undos[1:]))

    def _undo_then(self, rest: str, m: Markers) -> Reply:
        """ "put it back and then put the pear in the left basket", "undo that, I meant the
        right basket": the undo is the first part of a plan (issue 9 §2); the rest is read
        against the table as the undo leaves it and confirmed with it ("first …, then …").
        Said without an object of its own, the rest is about the objects put back."""
        self._drop_plan()
        undos = self._undo_steps()
        moved = tuple(t for d in self._last_batch() for t in d.moved)
        split = self._commands(rest, m)
        if isinstance(split, Reply):
            return split
        pieces = split.commands
        parse = self._parse(pieces[0], m)
        back: dict[int, Thing] = {}  # the belief's id now -> the thing where it will be again
        for done in self._last_batch():
            for t in done.moved:
                now = self._now(t, done)
                back[now.id if now else t.id] = replace(t, id=now.id) if now else t
        own = set(back)
        restored = tuple(back.pop(b.id, b) for b in self.belief.things) + tuple(back.values())
        if names_nothing(parse.obj):
            # only what goes back can be meant: the rest of the table is no candidate
            restored = tuple(
                t for t in restored if t.id in own or t.container or t.inside is not None
            )
            parse = replace(
                parse, obj=described(moved), qty=len(moved), sort_cue=True, plural=len(moved) > 1
            )
        self._suppose(Belief(restored))
        self.state = Idle()
        self.plan = Plan(tuple((i, a) for i, a, _ in undos), tuple(pieces[1:]))
        return self._on_utterance(parse)

    def _now(self, t: Thing, done: Done) -> Thing | None:
        """The belief's object that ``t`` (as it was before ``done`` moved it) now is: the
        same id, or, after a new look with new ids, the same kind of thing in the container
        nearest to where it was put."""
        same = next((b for b in self.belief.things if b.id == t.id and b.name == t.name), None)
        if same is not None:
            return same
        alike = [
            b
            for b in self.belief.items
            if b.name == t.name and b.color == t.color and b.inside is not None
        ]
        where = done.destination.xyz
        return min(alike, key=lambda b: math.dist(b.xyz[:2], where[:2]), default=None)


@dataclass(frozen=True)
class Beside:
    """The words of an undo utterance besides the undo; ``new``: they are a new instruction
    (said after the undo, or saying where to put something), not what to put back."""

    text: str
    new: bool


def names_nothing(m: Mention) -> bool:
    """No object said, or only "it"/"them": the objects just put back are meant."""
    return not (m.name or m.names or m.unknown_name or m.color or m.size or m.placed)


def described(things: tuple[Thing, ...]) -> Mention:
    """The objects put back, as the object of the instruction that follows the undo."""
    names = frozenset(t.name for t in things)
    colors = {t.color for t in things}
    sizes = {t.size_class for t in things}
    (name,) = names if len(names) == 1 else (None,)
    return Mention(
        name=name,
        names=names,
        word=things[0].label or things[0].name if len(names) == 1 else None,
        color=colors.pop() if len(colors) == 1 else None,
        size=sizes.pop() if len(sizes) == 1 else None,
    )
