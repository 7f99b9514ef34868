"""Noun-phrase chunking: "the two small green apples on the left", "into the right one".

A chunk is the unit the slots are read from: an optional preposition that introduces it, the
modifiers (quantity, colour, size, location), and a head (a noun, a pronoun, "one"), or no head
("on the left", "left"). Roles (object, destination, asked place) are decided later, in
:mod:`sortbot.language.en.slots`, from the preposition, the head and the verbs around it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Literal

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
    #: "a" (a, an, another), "some" (some, several: how many is left open) or "the" (the,
    #: this, that)
    article: str | None = None
    plural: bool = False
    verb: Word | None = None  # the verb right before it (governs it)
    compound: tuple[str, ...] = field(default=())
    also: str | None = None  # a second direction: "front left"
    rank: int | None = None  # an ordinal: "the second (from the left)"
    row: str | None = None  # "the front row", "the left column"
    row_rank: int | None = None  # "the second row"
    other: bool = False  # "the other basket": not the one meant so far
    holds: frozenset[str] = frozenset()  # "the basket with the plum": names of what is in it
    vacant: bool = False  # "the empty bucket", "the bucket which is empty": nothing in it
    lacks: frozenset[str] = frozenset()  # "the bucket without the bottle": none of those in it
    last: bool = False  # the rank counts from the other end: "the last row", "the last one"
    after_be: bool = False  # right after "is"/"are": "(the big one) is on the right"
    #: "…, the small one": a "one" that took its noun from a phrase said before; what it says
    #: is said last, so it wins over that phrase
    afterthought: bool = False
    #: the attributes said of the group an of-phrase picks from ("the middle one of the red
    #: apples": the colour)
    group: frozenset[Literal["color", "size"]] = frozenset()
    #: a rank said in a phrase of its own beside one with a colour or size ("the blue one,
    #: second from the right"): see :attr:`sortbot.language.base.Mention.rank_apart`
    rank_apart: bool = False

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
            and not self.vacant
        )

    @property
    def content_besides_pronoun(self) -> bool:
        """Something said besides "one"/"it": a colour, size, place, quantity, rank or row."""
        return any(
            v is not None
            for v in (self.color, self.size, self.location, self.qty, self.rank, self.row)
        )

    @property
    def placed(self) -> bool:
        """The phrase says where: a direction, a rank or a row."""
        return self.location is not None or self.rank is not None or self.row is not None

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
        cur = self.open(i) if self.cur is None else self.cur
        self.cur = replace(cur, end=i + 1, **kw)  # type: ignore[arg-type]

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
    return _Scan(ws, skip, words, modifier, is_sort_verb).run()


class _Scan:
    """One left-to-right pass over the words: each reader takes the word at ``i`` (a pause, a
    restriction, a place phrase, an ordinal, a quantity, a preposition, an article, a number,
    a predicate after "that is", a modifier, a noun, a relative pronoun, a pronoun) and returns
    where to go on, or None when the word is not its kind."""

    def __init__(
        self,
        ws: tuple[Word, ...],
        skip: set[int],
        words: EnglishWords,
        modifier: Modifiers,
        is_sort_verb: Callable[[Word], bool],
    ) -> None:
        self.ws, self.skip, self.words = ws, skip, words
        self.modifier, self.is_sort_verb = modifier, is_sort_verb
        self.norms = tuple(w.norm for w in ws)
        self.b = _Builder()
        self.pending_be = False  # "the apples that are green": modifiers go back to the head

    def run(self) -> list[Chunk]:
        readers = (
            self._pause,
            self._restriction,
            self._cue,
            self._place_phrase,
            self._ordinal,
            self._quantity,
            self._preposition,
            self._article,
            self._number,
            self._predicate,
            self._modifier,
            self._noun,
            self._relative,
            self._pronoun,
            self._copula,
        )
        i = 0
        while i < len(self.ws):
            for read in readers:
                nxt = read(i, self.ws[i])
                if nxt is not None:
                    i = nxt
                    break
            else:
                i = self._other(i, self.ws[i])
        self.b.close()
        return self.b.chunks

    # -- readers --------------------------------------------------------------------------

    def _pause(self, i: int, w: Word) -> int | None:
        if not w.punct:
            return None
        self.b.close()
        self.b.verb = None
        return i + 1

    def _restriction(self, i: int, w: Word) -> int | None:
        """ "just the one", "only one", "just the big one": a quantity of one."""
        if not w.qualifier:
            return None
        early = self.words.quantities.at(self.norms, i)
        if early is not None and early.end - early.start > 1:
            self.b.update(early.end - 1, qty=_quantity(early.value))
            return early.end
        if self.norms[i] in ("just", "only") and _restricts_to_one(self.ws, self.norms, i + 1):
            self.b.update(i, qty=1)
            return i + 1
        return None

    def _cue(self, i: int, w: Word) -> int | None:
        """Qualifiers and words read as cues are no part of a phrase, but "other" marks it."""
        if i in self.skip and self.norms[i] == "other" and not w.qualifier:
            self.b.update(i, other=True)  # read as a correction cue, and it marks the phrase
            return i + 1
        return i + 1 if w.qualifier or i in self.skip else None

    def _place_phrase(self, i: int, w: Word) -> int | None:
        """A place of several words: "on the left hand side", "far left", "in front"."""
        ws, b = self.ws, self.b
        loc = self.words.location_phrases.at(self.norms, i)
        if loc is None or loc.end - loc.start <= 1:
            return None
        before_noun = loc.end < len(ws) and ws[loc.end].pos in ("NOUN", "ADJ", "PRON")
        if before_noun and w.pos == "ADP":
            return None  # "in the middle basket": a preposition and an adjective, not a place
        kinds = _prep_kinds(self.words, self.norms, i)
        if b.cur is not None and b.cur.head is not None and b.cur.location is None:
            b.update(loc.end - 1, location=loc.value, location_after_head=True)
        elif b.cur is not None and b.cur.head is None and b.cur.location is None:
            b.update(loc.end - 1, location=loc.value)
        elif b.cur is not None and b.cur.head is None and _joins(b.cur, loc.value):
            # "on the back left hand side": the second direction in several words
            b.update(loc.end - 1, also=b.cur.location, location=loc.value)
        else:
            b.open(
                i,
                prep=self.norms[i] if kinds else None,
                prep_kinds=kinds,
                after_be=self._after_be(i),
            )
            b.update(loc.end - 1, location=loc.value)
        return loc.end

    def _ordinal(self, i: int, w: Word) -> int | None:
        """ "the second (apple) from the left", "the second to last (one)"."""
        said = self.words.ordinal_phrases.at(self.norms, i)
        end = said.end if said is not None else i + 1
        rank = said.value if said is not None else self.words.ordinals.get(self.norms[i])
        if rank is None or (i > 0 and self.norms[i - 1] in ("a", "one") and not _the_one(self.b)):
            return None  # "wait a second", "one second" (but "the one second from the left")
        cur = self.b.cur
        if cur is not None and (cur.head is not None or (cur.pronoun and not _the_one(self.b))):
            self.b.close()
        self.b.update(end - 1, rank=abs(rank), last=rank < 0)
        return end

    def _quantity(self, i: int, w: Word) -> int | None:
        """ "two", "all", "both of them", "everything"."""
        ws, b, words = self.ws, self.b, self.words
        qty = words.quantities.at(self.norms, i)
        if qty is None or _part_of_pronoun_one(ws, i, qty.end):
            return None
        value: Quantity | None = _quantity(qty.value)
        last_word = ws[qty.end - 1]
        paired = "pair" in self.norms[qty.start : qty.end]
        if paired and qty.end < len(ws) and ws[qty.end].norm in words.pair_nouns:
            value = 1  # "a pair of pliers": one thing that has no singular
        single = qty.end - qty.start == 1 and ws[i].norm in ("all", "both", "each")
        if single and _floating(ws, i, words):
            return i + 1  # "they're all in front", "they are all red": said of them, no count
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
        elif words.pronouns.at(self.norms, qty.end - 1) is not None and qty.end - qty.start > 1:
            # "only the one (on the left)": a "one" that stands for the noun said before
            b.update(qty.end - 1, pronoun=True, one=last_word.norm in ("one", "ones"))
        return qty.end

    def _preposition(self, i: int, w: Word) -> int | None:
        prep = _preposition(self.words, self.norms, self.ws, i)
        if prep is None:
            return None
        if "other" in prep[2] and i > 0 and self.ws[i - 1].pos == "VERB":
            return i + 1  # a verb particle: "pick up", "put down"
        end, text, kinds = prep
        cur = self.b.cur
        counted = cur is not None and (cur.qty is not None or cur.article == "some")
        if text == "of" and cur is not None and cur.head is None and counted:
            return end  # partitive: "two of the apples" keeps the quantity ("some of": none)
        self.b.open(i, prep=text, prep_kinds=kinds, after_be=self._after_be(i))
        self.b.update(end - 1)
        return end

    def _after_be(self, i: int) -> bool:
        """Right after a finite "be" ("the big one is | on the right"); the bare form says
        where a thing is to be ("it should be | on the left")."""
        before = self.ws[i - 1] if i > 0 else None
        return (
            before is not None
            and before.pos == "VERB"
            and before.lemma == "be"
            and before.norm != "be"
        )

    def _article(self, i: int, w: Word) -> int | None:
        if not (w.pos == "DET" or w.norm in ("a", "an", "the")):
            return None
        if w.norm in self.words.everything_words:
            return None  # "whatever's on the left": the thing itself (see _pronoun)
        b = self.b
        if b.cur is not None and (b.cur.head is not None or b.cur.pronoun):
            b.close()
        article = (
            "a"
            if w.norm in self.words.singular_articles
            else "some"
            if w.norm in self.words.open_articles
            else "the"
        )
        if b.cur is None:
            b.open(i, article=article)
        else:
            b.update(i, article=b.cur.article or article)
        return i + 1

    def _number(self, i: int, w: Word) -> int | None:
        if w.pos != "NUM":
            return None
        b = self.b
        n = int(w.lemma) if w.lemma.isascii() and w.lemma.isdigit() else None
        value: Quantity | None = n if n and n <= 1_000_000 else None
        if b.cur is not None and b.cur.head is None and b.cur.qty == "all":
            b.update(i, qty=value or "all")  # "all four apples"
            return i + 1
        if b.cur is not None and (b.cur.head is not None or b.cur.qty is not None):
            b.close()
        b.update(i, qty=value)
        return i + 1

    def _predicate(self, i: int, w: Word) -> int | None:
        """ "the apples that are green": the modifier describes the phrase before."""
        b = self.b
        vacant = w.norm in self.words.vacant_words  # "is empty" (tagged as the verb too)
        if not (
            self.pending_be and b.chunks and b.cur is None and (w.pos in ("ADJ", "NOUN") or vacant)
        ):
            return None
        if vacant:
            b.chunks[-1] = replace(b.chunks[-1], vacant=True)  # "the bucket which is empty"
            return i + 1
        mod = self.modifier(w, False)
        if mod is None:
            return None
        kind, key = mod
        if getattr(b.chunks[-1], kind) is None:
            b.chunks[-1] = _with_modifier(b.chunks[-1], kind, key)
        return i + 1

    def _modifier(self, i: int, w: Word) -> int | None:
        """A colour, size or place word; two places on crossing axes combine ("front left")."""
        ws, b = self.ws, self.b
        before_noun = i + 1 < len(ws) and ws[i + 1].pos in ("NOUN", "ADJ", "PRON")
        if before_noun and w.pos == "NOUN" and ws[i + 1].pos == "ADJ":
            nxt = self.modifier(ws[i + 1], False)
            before_noun = nxt is None or nxt[0] != "location"  # "the lime furthest to …"
        opened = b.cur is not None and b.cur.head is None and not b.cur.pronoun
        if w.norm in self.words.vacant_words and (w.pos == "ADJ" or opened):
            if b.cur is not None and (b.cur.head is not None or b.cur.pronoun):
                b.close()
            b.update(i, vacant=True)  # "the empty bucket", "an empty one"
            return i + 1
        mod = self.modifier(w, before_noun) if w.pos in ("ADJ", "NOUN", "ADV") else None
        if mod is None or (w.pos == "NOUN" and mod[0] == "color" and not before_noun):
            return None
        kind, key = mod
        cur = b.cur
        if cur is not None and (cur.head is not None or cur.pronoun):
            if kind == "location" and cur.location is None:
                b.update(i, location=key, location_after_head=True)  # "the one left"
                return i + 1
            if kind == "location" and cur.location_after_head and _joins(cur, key):
                b.update(i, also=cur.location, location=key)  # "the apple front left"
                return i + 1
            if kind in ("color", "size") and getattr(cur, kind) is None and _ends_phrase(ws, i):
                # "in box green put two tiles", "what is in the tray white?" (a learner's
                # adjective after its noun, no noun after it): the noun before it has it
                b.update(i, **{kind: key})
                return i + 1
            b.close()
        cur = b.cur
        if kind == "location" and cur is not None and _joins(cur, key):
            b.update(i, also=cur.location, location=key)  # "front left": both directions
            return i + 1
        if kind == "color" and cur is not None and cur.color is not None and cur.end == i:
            prev = self.modifier(ws[i - 1], True) if i > 0 else None
            if prev is not None and prev[0] == "color" and cur.head is None:
                # one colour in two words: "lime green", "navy blue" name the shade first;
                # "reddish brown", "yellowish green" the colour last
                b.update(i, color=key if ws[i - 1].norm.endswith("ish") else cur.color)
                return i + 1
        if cur is not None and getattr(cur, kind) is not None:
            b.close()
        b.update(i, **{kind: key})
        return i + 1

    def _noun(self, i: int, w: Word) -> int | None:
        b = self.b
        if not (w.pos == "NOUN" or (w.pos == "X" and b.cur is not None and not b.cur.pronoun)):
            return None
        cur = b.cur
        if (
            w.lemma in self.words.place_nouns
            and cur is not None
            and cur.head is None
            and not cur.pronoun
            and cur.location is not None
        ):
            b.update(i)  # "in the back left corner", "at the right end": a place, no thing
            return i + 1
        if b.cur is not None and b.cur.pronoun:
            b.close()
        prev = b.cur.head if b.cur is not None else None
        compound = (prev.lemma,) if prev is not None else ()
        b.update(i, head=w, head_lemma=w.lemma, compound=compound, plural=_plural(w))
        return i + 1

    def _relative(self, i: int, w: Word) -> int | None:
        """ "the basket that has the egg": a relative clause starts."""
        cur = self.b.cur
        if w.norm not in ("that", "which", "who") or cur is None or cur.head is None:
            return None
        self.b.close()
        self.pending_be = True
        return i + 1

    def _pronoun(self, i: int, w: Word) -> int | None:
        b, norms = self.b, self.norms
        pron = self.words.pronouns.at(norms, i) if w.pos in ("PRON", "DET", "NUM") else None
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
            return pron.end
        if w.pos in ("PRON", "DET") and w.norm in self.words.everything_words:
            # "whatever's on the far right": said with "is", the one thing there (as "the
            # thing on the far right" is)
            one = w.norm == "whatever" and i + 1 < len(norms) and norms[i + 1] == "is"
            b.update(i, head=w, head_lemma=w.norm, **({"article": "the"} if one else {}))
            return i + 1
        return None

    def _copula(self, i: int, w: Word) -> int | None:
        return i + 1 if w.pos == "VERB" and w.lemma == "be" and self.pending_be else None

    def _other(self, i: int, w: Word) -> int:
        """Any other word ends the phrase; a sorting verb governs the next one. An adjective
        of no attribute the robot knows, between a phrase's article and its noun ("the shiny
        thing"), stays in the phrase: the phrase keeps its article (one thing), and the word
        is one the parse reports as not understood."""
        cur, ws = self.b.cur, self.ws
        inside = cur is not None and cur.article is not None and cur.head is None
        if inside and w.pos == "ADJ" and i + 1 < len(ws) and ws[i + 1].pos in ("NOUN", "ADJ"):
            return i + 1
        self.b.close()
        self.pending_be = False
        if w.pos == "VERB":
            self.b.verb = w if self.is_sort_verb(w) else None
        return i + 1


def _floating(ws: tuple[Word, ...], i: int, words: EnglishWords) -> bool:
    """ "all", "both" right after a pronoun subject and "be" ("they're all in front", "they
    are both red"): it says the predicate of every one of them, it picks no number."""
    j = i - 1
    while j >= 0 and ws[j].qualifier:
        j -= 1
    return (
        j >= 1
        and ws[j].lemma == "be"
        and ws[j - 1].pos == "PRON"
        and ws[j - 1].norm in words.subject_pronouns | {"these", "those", "it"}
    )


def _ends_phrase(ws: tuple[Word, ...], i: int) -> bool:
    """No noun or pronoun follows the adjectives from ``i`` on: they end their phrase."""
    j = i + 1
    while j < len(ws) and ws[j].pos == "ADJ":
        j += 1
    return j == len(ws) or ws[j].pos not in ("NOUN", "PRON", "NUM", "X")


def _joins(c: Chunk, key: str) -> bool:
    """A second direction that combines with the phrase's one ("front" + "left")."""
    return c.location is not None and c.also is None and _crosses(c.location, key)


_AXES = {"left": "y", "right": "y", "front": "x", "back": "x"}


def _crosses(a: str, b: str) -> bool:
    """Two directions on different axes combine ("front" + "left"); on one axis they do not."""
    return a in _AXES and b in _AXES and _AXES[a] != _AXES[b]


def colour_heads(
    chunks: list[Chunk], names: frozenset[str], colour_of: Callable[[Word], str | None]
) -> list[Chunk]:
    """ "Cheddars, the orange", "the mugs, the blue": a word that is both a thing and a colour
    ("orange"), heading a phrase of its own right after a phrase naming the scene's things,
    where the scene has no thing of that name, is that colour said of the things before (as
    "the orange ones" is), not a thing the scene lacks. So is one said right before a phrase
    that names the scene's things by that colour and restates it ("the orange — the small
    orange marigold")."""
    out: list[Chunk] = []
    for k, c in enumerate(chunks):
        prev = out[-1] if out else None
        after = chunks[k + 1] if k + 1 < len(chunks) else None
        key = colour_of(c.head) if c.head is not None and c.prep is None else None
        restated = (
            after is not None
            and after.prep is None
            and after.head_lemma in names
            and after.color == key
            and after.start > c.end  # (apart: a pause between)
        )
        if (
            key is not None
            and ((prev is not None and prev.head_lemma in names) or restated)
            and c.head_lemma not in names
            and c.color is None
            and not c.compound
            and c.qty is None
        ):
            c = replace(c, head=None, head_lemma=None, plural=False, color=key)
        out.append(c)
    return out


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


def _the_one(b: _Builder) -> bool:
    """The phrase being read is "the one" (a pronoun after an article): an ordinal after it
    counts ("the one second from the left"), as it does not after "one" alone ("one second")."""
    c = b.cur
    return c is not None and c.one and c.article == "the"
