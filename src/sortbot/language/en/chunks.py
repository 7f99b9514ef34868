"""Noun-phrase chunking: "the two small green apples on the left", "into the right one".

A chunk is the unit the slots are read from: an optional preposition that introduces it, the
modifiers (quantity, colour, size, location), and a head (a noun, a pronoun, "one"), or no head
("on the left", "left"). Roles (object, destination, asked place) are decided later, in
:mod:`sortbot.language.en.slots`, from the preposition, the head and the verbs around it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

from sortbot.language.base import Quantity
from sortbot.language.en.resources import EnglishWords
from sortbot.language.en.tagging import Word

Modifiers = Callable[[Word, bool], tuple[str, str] | None]  # word, before-noun -> (kind, key)

PrepKind = str  # "dir" (into, to, on...), "place" (on, in, at...), "source" (from), "of", "other"


@dataclass(frozen=True)
class Chunk:
    """One noun phrase of the utterance (indices into the tagged words)."""

    start: int
    end: int
    prep: str | None = None
    prep_kinds: frozenset[PrepKind] = frozenset()
    head: Word | None = None
    head_lemma: str | None = None
    pronoun: bool = False  # it, them, those, one, ones
    one: bool = False  # the pronoun is "one"/"ones": it stands for a name said elsewhere
    color: str | None = None
    size: str | None = None
    location: str | None = None
    location_after_head: bool = False
    qty: Quantity | None = None
    article: str | None = None  # "a" (a, an, another) or "the" (the, this, that)
    plural: bool = False
    verb: Word | None = None  # the verb right before it (governs it)
    compound: tuple[str, ...] = field(default=())
    also: str | None = None  # a second direction: "front left"
    rank: int | None = None  # an ordinal: "the second (from the left)"
    row: str | None = None  # "the front row", "the left column"
    row_rank: int | None = None  # "the second row"
    other: bool = False  # "the other basket": not the one meant so far
    holds: frozenset[str] = frozenset()  # "the basket with the plum": names of what is in it

    @property
    def headless(self) -> bool:
        return self.head is None and (not self.pronoun or self.one)

    @property
    def content(self) -> bool:
        return not (
            self.head is None
            and not self.pronoun
            and self.color is None
            and self.size is None
            and self.location is None
            and self.qty is None
            and self.rank is None
            and self.row is None
        )

    @property
    def content_besides_pronoun(self) -> bool:
        """Something said besides "one"/"it": a colour, size, place, quantity, rank or row."""
        return any(
            v is not None
            for v in (self.color, self.size, self.location, self.qty, self.rank, self.row)
        )

    @property
    def modifiers_only(self) -> bool:
        return self.headless and self.qty is None


class _Builder:
    def __init__(self) -> None:
        self.chunks: list[Chunk] = []
        self.cur: Chunk | None = None
        self.verb: Word | None = None

    def open(self, i: int, **kw: object) -> Chunk:
        self.close()
        self.cur = Chunk(i, i + 1, verb=self.verb, **kw)  # type: ignore[arg-type]
        return self.cur

    def update(self, i: int, **kw: object) -> None:
        if self.cur is None:
            self.open(i)
        assert self.cur is not None
        self.cur = replace(self.cur, end=i + 1, **kw)  # type: ignore[arg-type]

    def close(self) -> None:
        if self.cur is not None and self.cur.content:
            self.chunks.append(self.cur)
        elif self.cur is not None and self.cur.prep and self.chunks and not self.cur.content:
            pass
        self.cur = None


def chunk(
    ws: tuple[Word, ...],
    skip: set[int],
    words: EnglishWords,
    modifier: Modifiers,
    is_sort_verb: Callable[[Word], bool],
) -> list[Chunk]:
    """The noun phrases of tagged words; ``skip`` holds indices already read as other cues."""
    b = _Builder()
    norms = tuple(w.norm for w in ws)
    i = 0
    pending_be = False  # "the apples that are green": modifiers go back to the last head
    while i < len(ws):
        w = ws[i]
        if w.punct:
            b.close()
            b.verb = None
            i += 1
            continue
        early = words.quantities.at(norms, i) if w.qualifier else None
        if early is not None and early.end - early.start > 1:
            b.update(early.end - 1, qty=_quantity(early.value))  # "just the one", "only one"
            i = early.end
            continue
        if w.qualifier and norms[i] in ("just", "only") and _restricts_to_one(ws, norms, i + 1):
            b.update(i, qty=1)  # "just the big one": the restriction is a quantity of one
            i += 1
            continue
        if i in skip and norms[i] == "other" and not w.qualifier:
            b.update(i, other=True)  # read as a correction cue, and it marks the phrase
            i += 1
            continue
        if w.qualifier or i in skip:
            i += 1
            continue
        loc = words.location_phrases.at(norms, i)
        before_noun = (
            loc is not None and loc.end < len(ws) and ws[loc.end].pos in ("NOUN", "ADJ", "PRON")
        )
        if before_noun and w.pos == "ADP":
            loc = None  # "in the middle basket": a preposition and an adjective, not a place
        if loc is not None and loc.end - loc.start > 1:
            first = norms[i]
            kinds = _prep_kinds(words, norms, i)
            if b.cur is not None and b.cur.head is not None and b.cur.location is None:
                b.update(loc.end - 1, location=loc.value, location_after_head=True)
            elif b.cur is not None and b.cur.head is None and b.cur.location is None:
                b.update(loc.end - 1, location=loc.value)
            else:
                b.open(i, prep=first if kinds else None, prep_kinds=kinds)
                b.update(loc.end - 1, location=loc.value)
            i = loc.end
            continue
        rank = words.ordinals.get(norms[i])
        if rank is not None and not (i > 0 and norms[i - 1] in ("a", "one")):
            if b.cur is not None and (b.cur.head is not None or b.cur.pronoun):
                b.close()
            b.update(i, rank=rank)  # "the second (apple) from the left"
            i += 1
            continue
        qty = words.quantities.at(norms, i)
        if qty is not None and not _part_of_pronoun_one(ws, i, qty.end):
            value: Quantity | None = _quantity(qty.value)
            last_word = ws[qty.end - 1]
            if b.cur is None or b.cur.head is not None or b.cur.qty is not None:
                carry = b.cur if b.cur is not None and _only_prep(b.cur) else None
                b.open(
                    i,
                    prep=carry.prep if carry else None,
                    prep_kinds=carry.prep_kinds if carry else frozenset(),
                )
            b.update(qty.end - 1, qty=value)
            if last_word.norm in words.everything_words:
                b.update(qty.end - 1, head=last_word, head_lemma=last_word.norm)
            elif words.pronouns.at(norms, qty.end - 1) is not None and qty.end - qty.start > 1:
                b.update(qty.end - 1, pronoun=True)
            i = qty.end
            continue
        prep = _preposition(words, norms, ws, i)
        if prep is not None and "other" in prep[2] and i > 0 and ws[i - 1].pos == "VERB":
            i += 1  # a verb particle: "pick up", "put down"
            continue
        if prep is not None:
            end, text, kinds = prep
            if text == "of" and b.cur is not None and b.cur.head is None and b.cur.qty is not None:
                i = end  # partitive: "two of the apples" keeps the quantity
                continue
            b.open(i, prep=text, prep_kinds=kinds)
            b.update(end - 1)
            i = end
            continue
        if w.pos == "DET" or w.norm in ("a", "an", "the"):
            if b.cur is not None and (b.cur.head is not None or b.cur.pronoun):
                b.close()
            article = "a" if w.norm in words.singular_articles else "the"
            if b.cur is None:
                b.open(i, article=article)
            else:
                b.update(i, article=b.cur.article or article)
            i += 1
            continue
        if w.pos == "NUM":
            n = int(w.lemma) if w.lemma.isascii() and w.lemma.isdigit() else None
            if b.cur is not None and b.cur.head is None and b.cur.qty == "all":
                b.update(i, qty=n if n and n <= 1_000_000 else "all")  # "all four apples"
                i += 1
                continue
            if b.cur is not None and (b.cur.head is not None or b.cur.qty is not None):
                b.close()
            b.update(i, qty=n if n and n <= 1_000_000 else None)
            i += 1
            continue
        if pending_be and b.chunks and w.pos in ("ADJ", "NOUN") and modifier(w, False):
            kind, key = modifier(w, False) or ("", "")
            described = b.chunks[-1]
            if getattr(described, kind) is None:
                b.chunks[-1] = _with_modifier(described, kind, key)
            i += 1
            continue
        before_noun = i + 1 < len(ws) and ws[i + 1].pos in ("NOUN", "ADJ", "PRON")
        mod = modifier(w, before_noun) if w.pos in ("ADJ", "NOUN", "ADV") else None
        if mod is not None and not (w.pos == "NOUN" and mod[0] == "color" and not before_noun):
            kind, key = mod
            if b.cur is not None and (b.cur.head is not None or b.cur.pronoun):
                if kind == "location" and b.cur.location is None:
                    b.update(i, location=key, location_after_head=True)  # "the one left"
                    i += 1
                    continue
                if (
                    kind == "location"
                    and b.cur.location is not None
                    and b.cur.also is None
                    and b.cur.location_after_head
                    and _crosses(b.cur.location, key)
                ):
                    b.update(i, also=b.cur.location, location=key)  # "the apple front left"
                    i += 1
                    continue
                b.close()
            if (
                kind == "location"
                and b.cur is not None
                and b.cur.location is not None
                and b.cur.also is None
                and _crosses(b.cur.location, key)
            ):
                b.update(i, also=b.cur.location, location=key)  # "front left": both directions
                i += 1
                continue
            if b.cur is not None and getattr(b.cur, kind) is not None:
                b.close()
            b.update(i, **{kind: key})
            i += 1
            continue
        if w.pos == "NOUN" or (w.pos == "X" and b.cur is not None and not b.cur.pronoun):
            if b.cur is not None and b.cur.pronoun:
                b.close()
            prev = b.cur.head if b.cur is not None else None
            compound = (prev.lemma,) if prev is not None else ()
            b.update(i, head=w, head_lemma=w.lemma, compound=compound, plural=_plural(w))
            i += 1
            continue
        if w.norm in ("that", "which", "who") and b.cur is not None and b.cur.head is not None:
            b.close()  # a relative clause: "the basket that has the egg"
            pending_be = True
            i += 1
            continue
        pron = words.pronouns.at(norms, i) if w.pos in ("PRON", "DET", "NUM") else None
        if pron is not None:
            if b.cur is not None and (b.cur.head is not None or b.cur.pronoun):
                b.close()
            last_norm = norms[pron.end - 1]
            b.update(
                pron.end - 1,
                pronoun=True,
                one=last_norm in ("one", "ones"),
                plural=last_norm in ("them", "those", "these", "ones", "they"),
            )
            i = pron.end
            continue
        if w.pos == "PRON" and w.norm in words.everything_words:
            b.update(i, head=w, head_lemma=w.norm)
            i += 1
            continue
        if w.pos == "VERB" and w.lemma == "be" and pending_be:
            i += 1
            continue
        b.close()
        pending_be = False
        if w.pos == "VERB":
            b.verb = w if is_sort_verb(w) else None
        i += 1
    b.close()
    return b.chunks


_AXES = {"left": "y", "right": "y", "front": "x", "back": "x"}


def _crosses(a: str, b: str) -> bool:
    """Two directions on different axes combine ("front" + "left"); on one axis they do not."""
    return a in _AXES and b in _AXES and _AXES[a] != _AXES[b]


def _with_modifier(c: Chunk, kind: str, key: str) -> Chunk:
    if kind == "color":
        return replace(c, color=key)
    if kind == "size":
        return replace(c, size=key)
    return replace(c, location=key)


def _only_prep(c: Chunk | None) -> bool:
    return c is not None and c.prep is not None and not c.content


def _part_of_pronoun_one(ws: tuple[Word, ...], start: int, end: int) -> bool:
    """'one' as a pronoun ("the left one") is not the quantity one."""
    return end - start == 1 and ws[start].norm == "one" and ws[start].pos == "PRON"


def _quantity(value: int | str) -> Quantity | None:
    if value == "all":
        return "all"
    if isinstance(value, int) and value > 0:
        return value
    return None


def _prep_kinds(words: EnglishWords, norms: tuple[str, ...], i: int) -> frozenset[PrepKind]:
    kinds: set[PrepKind] = set()
    if words.directional.at(norms, i) is not None:
        kinds.add("dir")
    if words.place.at(norms, i) is not None:
        kinds.add("place")
    if words.source.at(norms, i) is not None:
        kinds.add("source")
    return frozenset(kinds)


def _preposition(
    words: EnglishWords, norms: tuple[str, ...], ws: tuple[Word, ...], i: int
) -> tuple[int, str, frozenset[PrepKind]] | None:
    if ws[i].pos not in ("ADP", "PART") and norms[i] not in ("inside", "into", "onto"):
        return None
    if ws[i].pos == "PART":
        return None
    best: tuple[int, str, frozenset[PrepKind]] | None = None
    for table, kind in (
        (words.directional, "dir"),
        (words.place, "place"),
        (words.source, "source"),
    ):
        m = table.at(norms, i)
        if m is not None and (best is None or m.end > best[0]):
            best = (m.end, m.value, frozenset({kind}))
        elif m is not None and best is not None and m.end == best[0]:
            best = (best[0], best[1], best[2] | {kind})
    if best is not None:
        return best
    if norms[i] == "of":
        return (i + 1, "of", frozenset({"of"}))
    return (i + 1, norms[i], frozenset({"other"}))


def _restricts_to_one(ws: tuple[Word, ...], norms: tuple[str, ...], j: int) -> bool:
    """``the/that [adjectives] one`` follows (after "just" or "only")."""
    if j < len(ws) and norms[j] in ("the", "that", "this"):
        j += 1
    while j < len(ws) and ws[j].pos == "ADJ":
        j += 1
    return j < len(ws) and norms[j] == "one"


def _plural(w: Word) -> bool:
    n = w.norm
    return (w.lemma != n and n.endswith("s")) or n.endswith("ies") or n in ("mice", "geese", "men")
