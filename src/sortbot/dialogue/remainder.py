"""The objects said as what is left (issue 9 §2): "put the big apple in the right basket and
the others in the left one", "leave the big one, put the rest in the box", 大苹果放右边，剩下的
放左边, and after a move, "now the others". They are every loose thing of the kind said ("the
rest of the pears", 其他苹果), or else of the kind of what they are set against, but that: the
parts said before them in the utterance, what the utterance leaves out, or (said on their own)
the kind moved last. The reply names what it takes, one by one, so a reading the user did not
mean is heard before anything moves.
"""

from __future__ import annotations

from dataclasses import replace

from sortbot.dialogue.core import SessionCore
from sortbot.dialogue.discourse import Markers, without_spans
from sortbot.language.base import Mention, Parse
from sortbot.reasoning.matching import excluding, sum_expobj


class Remainder(SessionCore):
    """Reading "the others", "the rest", 剩下的 against what they are set against."""

    def _rest_resolved(self, parse: Parse, text: str, m: Markers) -> Parse:
        """``parse`` with the objects said as what is left resolved: the kind, every one of
        it (unless a number was said), and what they are set against left out. Unchanged when
        nothing is said as what is left, or nothing was said to set it against."""
        rest = self._rest_of_objects(text)
        obj = parse.obj
        if not rest and not (obj.other and obj.named and self.plan.ready):
            return parse  # ("the other apples" after a part said before them: the rest too)
        against = tuple(t for _, a in self.plan.ready for t in a.objects)
        if parse.exclude is not None and not parse.exclude.empty:
            kinds = parse.exclude.named  # "leave the big apple, put the others in the box"
        elif against:
            kinds = frozenset(t.name for t in against)
        elif self.history and rest:
            # "now the others": of the kind moved last, but those (they may still be on the
            # table as the robot believes it, before it looks again)
            last = self.history[-1].batch
            against = tuple(t for d in self.history if d.batch == last for t in d.moved)
            kinds = frozenset(t.name for t in against)
        else:
            return parse
        left_out = [parse.exclude] if parse.exclude is not None else []
        left_out.extend(Mention(thing=t.id) for t in against)
        exclude = None
        if left_out:
            exclude = replace(left_out[0], besides=(*left_out[0].besides, *left_out[1:]))
        if obj.empty:
            said = self._lp(without_spans(text, m.rest_said(text)), self.vocab).obj
            bare = parse.exclude is None and not said.empty and said != parse.dest
            obj = said if bare else self._of_kinds(kinds, exclude)  # ("the rest of the pears")
        # every one of them, unless a number was said ("the other apple" of two is one)
        qty = "all" if parse.qty is None and (rest or parse.plural is not False) else parse.qty
        return replace(parse, obj=obj, qty=qty, exclude=exclude)

    def _kept_back(self, parse: Parse) -> Parse:
        """``parse`` with "all but N" (``Parse.keep``: 留两个, "all but two") read as the number
        of loose things that fit but N, any of them (said alone, "all but one." answering how
        many, of the thing asked about); unchanged when a number of its own was said, and
        without a number when no more than N fit (the robot asks how many)."""
        if parse.keep is None or parse.qty not in (None, "all"):
            return parse
        obj = parse.obj
        if obj.empty and self._pending is not None and "Obj_qty" in self._asked:
            obj = self._pending.desire.obj
        if obj.empty:
            return parse
        fit = excluding(
            sum_expobj(self.belief.on_platform(), obj), parse.exclude, self.belief.things
        )
        if len(fit) <= parse.keep:
            return replace(parse, qty=None, keep=None)
        # which ones stay is left to the robot, as "any of them" leaves it
        return replace(parse, qty=len(fit) - parse.keep, keep=None, any_choice=True)

    def _of_kinds(self, kinds: frozenset[str], left_out: Mention | None) -> Mention:
        """The loose things of the one kind ``kinds`` names, when some of it is not
        ``left_out`` ("the big apple …, and the others": the other apples), or else every
        loose thing ("the pears in the bin and the rest in the tray")."""
        on_table = self.belief.on_platform()
        loose = frozenset(t.name for t in on_table)
        if len(kinds) == 1 and kinds <= loose:
            kind = Mention(name=next(iter(kinds)), names=kinds)
            if excluding(sum_expobj(on_table, kind), left_out, self.belief.things):
                return kind
        if len(loose) == 1:
            return Mention(name=next(iter(loose)), names=loose)
        return Mention(name="object", names=loose)
