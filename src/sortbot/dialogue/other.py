""" "The other one", "the other side": what was meant so far, replaced by its counterpart
in the scene (the other container, the other objects of that kind, the opposite direction)."""

from __future__ import annotations

from dataclasses import replace

from sortbot.dialogue.core import SessionCore
from sortbot.dialogue.discourse import Markers
from sortbot.dialogue.state import Confirming, Discussing, Idle
from sortbot.language.base import Mention, Parse
from sortbot.reasoning.belief import Thing
from sortbot.reasoning.desire import ObjectSpec
from sortbot.reasoning.interaction import assess_sort
from sortbot.reasoning.matching import fits
from sortbot.reasoning.slots import about_destination

_OPPOSITE = {"left": "right", "right": "left", "front": "back", "back": "front"}


class Others(SessionCore):
    """Corrections that name the counterpart of what was meant."""

    def _other(self, parse: Parse, text: str, m: Markers) -> Parse:
        """ "sorry, I mean the other basket", "I meant the other banana", 另一个篮子: the one of
        that kind that is not the one meant so far (when there is exactly one such); what the
        withdrawn one was (its colour, its place) goes with it."""
        # "not that one" of the container the robot chose: the other one
        that_one = parse.exclude is not None and parse.exclude.empty and parse.obj.empty
        declined = that_one and self._robot_chose() == "dest"
        if not (parse.obj.other or parse.dest.other or m.says(text, m.others) or declined):
            return parse
        if declined:
            parse = replace(parse, exclude=None)
        bare = parse.obj == parse.dest  # "the other one": the slot asked decides
        chose = self._robot_chose() if bare else None
        # the robot chose one of several ("I'll take the … at the front right"): a bare "the
        # other one" corrects that choice, not the slot the user said
        side = chose or self._other_side(parse, bare)
        if side is None and bare:
            side = self._only_other()  # at confirmation: the side that has one other
        if side == "dest":
            dest = self._other_container(parse.dest)
            if dest is None:
                return parse
            named_container = set(parse.obj.names) & self.vocab.containers
            obj = Mention() if bare or named_container else parse.obj
            return replace(parse, dest=dest, obj=obj, correction=True)
        if side == "obj":
            others = self._other_objects(parse.obj)
            if others is None:
                # (look-alikes, or several others: the robot chooses again, see
                # :meth:`_turns_down_choice`)
                return parse
            dest = Mention() if bare else parse.dest
            return replace(parse, obj=others, dest=dest, correction=True)
        return parse

    def _just_moved(self) -> bool:
        """The last reply executed a move and nothing has been discussed since."""
        return isinstance(self.state, Idle) and self._last_act == "execute" and bool(self.history)

    def _opposite(self, parse: Parse, text: str, m: Markers) -> Parse | None:
        """ "Oh, it's on the other side": the direction meant so far, flipped (the object's
        when the robot asked about the object's place, else the destination's)."""
        if not m.says(text, m.other_side):
            return None
        pending = self._pending
        if self._just_moved():
            # "actually, the other side" right after the move: where it went, flipped
            done = self.history[-1].destination
            where = self.render.relative_location(done, self.belief)
            spec = Mention(name=done.name, names=frozenset({done.name}), location=where)  # type: ignore[arg-type]
            about_obj = False
        elif pending is None or pending.desire.topic != "sort":
            return None
        else:
            about_obj = bool(self._asked) and self._asked[0] == "Obj_location"
            spec = pending.desire.obj if about_obj else pending.desire.dest
        flipped = _OPPOSITE.get(spec.location or "")
        if flipped is None or spec.also is not None:
            return None
        said = Mention(location=flipped)  # type: ignore[arg-type]  # its colour stays
        if about_obj:
            return replace(parse, obj=said, dest=Mention(), correction=True)
        return replace(parse, dest=replace(said, name=spec.name, names=spec.names), obj=Mention(),
                       correction=True)  # fmt: skip

    def _other_side(self, parse: Parse, bare: bool) -> str | None:
        """Whether "other" is about the destination or the object."""
        containers = self.vocab.containers
        if not bare and parse.dest.other:
            return "dest"
        if not bare and parse.obj.other:
            return "dest" if set(parse.obj.names) & containers else "obj"
        said = {n for mm in (parse.obj, parse.dest) for n in (mm.name, *mm.names) if n}
        if said & containers:
            return "dest"
        if bare and self._asked:
            return "dest" if about_destination(self._asked[0]) else "obj"
        return "dest" if any(about_destination(s) for s in self._asked) else None

    def _only_other(self) -> str | None:
        """ "No, the other one" with nothing asked: the objects when another one of the same
        kind and colour is there and no second container of the destination's kind, the
        destination the other way round; None when both or neither could be meant."""
        current = self._current_destination()
        same = [
            c
            for c in self.belief.containers
            if current is not None and c.id != current.id and c.name == current.name
        ]
        objects = self._other_objects(Mention()) is not None
        if objects and not same:
            return "obj"
        if len(same) == 1 and not objects:
            return "dest"
        return None

    def _other_container(self, said: Mention) -> Mention | None:
        current = self._current_destination()
        if current is None:
            return None
        peers = [c for c in self.belief.containers if c.id != current.id]
        named = [c for c in peers if said.names and c.name in said.names]
        same = [c for c in peers if c.name == current.name]
        pool = named or same or peers
        if len(pool) != 1:
            return None
        other = pool[0]
        return Mention(
            name=other.name,
            names=frozenset({other.name}),
            word=other.label or other.name,
            color=other.color,
            location=self.render.relative_location(other, self.belief),  # type: ignore[arg-type]
            other=True,
        )

    def _other_objects(self, said: Mention) -> Mention | None:
        """The objects of the same kind that are not the ones the robot was about to take."""
        current = self._current_objects()
        kinds = {t.name for t in current}
        names = set(said.names) or kinds
        if not current or len(names) != 1:
            return None
        ids = {t.id for t in current}
        described = ObjectSpec(names=frozenset(names), color=said.color, size=said.size)
        pool = [
            t
            for t in self.belief.on_platform()
            if t.name in names and t.id not in ids and fits(t, described)  # 另外一个绿苹果
        ]
        shared = {t.color for t in current}
        if len(pool) > len(current) and said.color is None and len(shared) == 1:
            # "the red cup" - "the big one" - "no, the other one": the other red cup
            pool = [t for t in pool if t.color in shared]
        if not pool or len(pool) > len(current):
            return None  # several others: which of them is discussed, not guessed
        colors, sizes = {t.color for t in pool}, {t.size_class for t in pool}
        (name,) = names
        spec = Mention(
            name=name,
            names=frozenset(names),
            word=said.word or name,
            color=colors.pop() if len(colors) == 1 else None,
            size=sizes.pop() if len(sizes) == 1 else None,
            other=True,
        )
        if any(fits(t, spec) for t in current):
            return None  # the others look the same: nothing but a place tells them apart
        return spec

    def _current_objects(self) -> tuple[Thing, ...]:
        s = self.state
        if isinstance(s, Confirming):
            return s.assessment.objects
        if self._just_moved():
            return self.history[-1].moved  # "no, the other one" right after the move
        if isinstance(s, Discussing) and s.pending.desire.topic == "sort":
            return assess_sort(self.belief, s.pending.desire).objects
        return ()

    def _current_destination(self) -> Thing | None:
        s = self.state
        if isinstance(s, Confirming):
            return s.assessment.destination
        if self._just_moved():
            return self.history[-1].destination
        if isinstance(s, Discussing) and s.pending.desire.dest_id is not None:
            return self.belief.get(s.pending.desire.dest_id)
        return None
