"""Counts said per kind ("苹果两个，梨一个", "两个苹果一个梨", "two, the nearest bun and one
tart"): each kind with its own number is a part of the request of its own, and a number said
for all of them together is checked against the parts, never read as more of one kind."""

from __future__ import annotations

import re
from dataclasses import dataclass

from sortbot.dialogue.discourse import Markers, joined_by_and, repair_points
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.turns import Turns
from sortbot.language.base import Quantity

_CLAUSE = re.compile(r"[,;:，；：、]")


@dataclass(frozen=True)
class Clause:
    """One clause of a list of counts: a kind with its number (``count``: None when the
    clause says none), the number of all together (``total``), or where they all go
    (``place``)."""

    text: str
    kind: str | None = None
    count: Quantity | None = None  # as said: 苹果两个, 最近那个 (one), not "the apple"
    total: Quantity | None = None
    place: bool = False


class CountedKinds(Turns):
    """Reading a request or an answer that gives each kind its own number."""

    def _counted_kinds(self, text: str, m: Markers) -> tuple[str, ...] | Reply | None:
        """The parts of ``text`` when it lists two or more kinds, each with its own number
        (a clause such as 苹果两个, 两个苹果, 叉烧包要离你最近那个: one of a kind), and beside
        them at most a number of all together (两个, 一共三个) and where they go (放到篮子里);
        the place goes with the last part, the total is dropped when the parts add up to it.
        A Reply when they do not (said back, nothing moves); None when ``text`` is no such
        list (read as usual)."""
        if joined_by_and(text, m) is not None:
            return None  # "A and B": the ways of reading "and" decide
        if repair_points(text, m):
            return None  # "the pink coral. No, the pink shell": one kind said in another's place
        clauses: list[Clause] = []
        for piece in _CLAUSE.split(text):
            piece = piece.strip()
            if not piece:
                continue
            found = self._clause(piece)
            if found is None:
                side = self._side_by_side(piece, m)
                if side is None:
                    return None
                clauses.extend(side)
            else:
                clauses.append(found)
        kinds = [c for c in clauses if c.kind is not None]
        totals = [c for c in clauses if c.total is not None]
        places = [c for c in clauses if c.place]
        if len(kinds) < 2 or len({c.kind for c in kinds}) < len(kinds):
            return None
        if not {c.kind for c in kinds} <= self._lp(text, self.vocab).obj.named:
            return None  # 那个小的白线轴——哦不，那个白色的划粉: a self-repair, the later kind only
        if len(totals) > 1 or len(places) > 1 or any(c.count is None for c in kinds):
            return None
        if totals:
            counts = [c.count for c in kinds]
            said = totals[0].total
            if all(isinstance(n, int) for n in counts) and isinstance(said, int):
                added = sum(n for n in counts if isinstance(n, int))
                if added != said:
                    part = text if len(text) <= 80 else text[:77] + "..."
                    words = self.book.say("counts_disagree", total=said, sum=added, part=part)
                    return Reply(words, "ask", ("Obj_qty",))
        parts = [c.text for c in kinds]
        if places:
            joiner = " " if m.spaced else ""
            parts[-1] = f"{parts[-1]}{joiner}{places[0].text}"
        return tuple(parts)

    def _clause(self, piece: str) -> Clause | None:
        """``piece`` read as one clause of a list of counts, or None when it is none of the
        three (a question, two kinds in one clause, a colour with no kind, …)."""
        p = self._lp(piece, self.vocab)
        if p.interrogative is not None or p.unknown or p.exclude is not None:
            return None
        if p.obj == p.dest or p.obj.empty:
            # a bare number (两个, "three in all") or where they go, and nothing else
            if p.obj.empty and not p.dest.empty and p.dest.named <= self.vocab.containers:
                return Clause(piece, place=True) if p.qty is None else None
            bare = not (p.obj.color or p.obj.size or p.obj.placed or p.obj.named)
            return Clause(piece, total=p.qty) if p.qty is not None and bare else None
        if not p.dest.empty or p.obj.unknown_name or len(p.obj.named) != 1:
            return None
        (kind,) = p.obj.named
        if kind in self.vocab.containers:
            return None
        return Clause(piece, kind=kind, count=p.qty)

    def _side_by_side(self, piece: str, m: Markers) -> list[Clause] | None:
        """ "两个苹果一个梨", "苹果两个梨一个放进篮子": counted kinds said one after another
        with no break between them, cut where the words so far are one kind with its number
        and the rest names another kind; None when ``piece`` cuts into no such clauses."""
        tokens = self.language.analyse(piece).tokens
        at, ends = 0, []
        for t in tokens:
            found = piece.find(t.text, at)
            at = found + len(t.text) if found >= 0 else at
            ends.append(at)
        for j in range(1, len(tokens)):
            if "NUM" not in (tokens[j - 1].pos, tokens[j].pos):
                continue  # a number on either side of the cut: 苹果两个|梨一个, 两个苹果|一个梨
            left, right = piece[: ends[j - 1]].strip(), piece[ends[j - 1] :].strip()
            first = self._clause(left)
            if first is None or first.kind is None or first.count is None:
                continue
            said = self._lp(right, self.vocab).obj.named
            if len(said) != 1 or first.kind in said:
                continue
            rest = self._clause_with_place(right)
            if rest is None:
                rest = self._side_by_side(right, m)
            if rest is not None:
                return [first, *rest]
        return None

    def _clause_with_place(self, piece: str) -> list[Clause] | None:
        """The last of the kinds said side by side, alone (一个梨) or with where all go
        (一个梨放进篮子): its clause, and the place's."""
        found = self._clause(piece)
        if found is not None:
            return [found] if found.kind is not None else None
        p = self._lp(piece, self.vocab)
        if p.interrogative is not None or p.unknown or p.dest.empty or p.obj == p.dest:
            return None
        if len(p.obj.named) != 1 or not p.dest.named <= self.vocab.containers:
            return None
        (kind,) = p.obj.named
        return [Clause(piece, kind=kind, count=p.qty)]
