"""The domain corpus as patterns of phrase classes, and its expected n-gram counts (pure).

A task pattern ("{qualifiers.lead} {sort_verbs} {np} ...") is a sequence of classes, each
the phrases that may fill its slot with their weights. Until session 13 every pattern was
filled at random 150 times, so of the 45 x 54 pairs of a lead and a sort verb 150 were ever
seen and the rest backed off: p(verb | could you) ranged 10^-5.3 to 10^-1.3 by the luck of
the draw. Here the counts are what infinitely many fills would give, scaled to the
pattern's mass (its number of distinct sentences, as the fills gave): each phrase of a slot
is seen after each phrase of the slot before it, in proportion to their weights, as a
class-based model expanded to words has it (Brown et al., Computational Linguistics 1992;
the class's n-grams given their phrase's probability in the class).

>>> verbs = PhraseClass.uniform([("put",), ("move",)])
>>> things = PhraseClass.uniform([("the", "apple"), ("it",)])
>>> counts = expected_counts([Pattern((verbs, things), 4.0)])
>>> counts[1][("move", "the")], counts[2][("move", "the", "apple")], counts[0][("</s>",)]
(1.0, 1.0, 4.0)
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from functools import cached_property

from sortbot.speech.ngram import BOS, EOS

Tokens = tuple[str, ...]
#: Expected counts by order: unigrams, bigrams, trigrams.
Counts = list[defaultdict[tuple[str, ...], float]]


@dataclass(frozen=True)
class PhraseClass:
    """The phrases of one slot, each with its weight (its probability in the slot; the
    weights of a slot whose phrases have a spoken variant sum to more than one, as the
    variant is a sentence more, not a share of the phrase's)."""

    phrases: tuple[tuple[Tokens, float], ...]

    @classmethod
    def uniform(cls, phrases: Iterable[Tokens]) -> PhraseClass:
        """Every phrase alike (a phrase listed twice counts twice, as a random pick has it)."""
        listed = list(phrases)
        weights: dict[Tokens, float] = defaultdict(float)
        for p in listed:
            weights[p] += 1.0 / len(listed)
        return cls(tuple(weights.items()))

    @classmethod
    def weighted(cls, phrases: Iterable[tuple[Tokens, float]]) -> PhraseClass:
        """Each phrase at its share of the weights (a phrase given twice: the two summed).

        >>> PhraseClass.weighted([(("two",), 1.0), (("four",), 0.5), (("two",), 0.5)]).phrases
        ((('two',), 0.75), (('four',), 0.25))
        """
        weights: dict[Tokens, float] = defaultdict(float)
        for p, w in phrases:
            weights[p] += w
        total = sum(weights.values())
        return cls(tuple((p, w / total) for p, w in weights.items()) if total > 0 else ())

    @classmethod
    def of(cls, phrase: Tokens) -> PhraseClass:
        return cls(((phrase, 1.0),))

    def rewritten(self, rewrite: Callable[[Tokens], Tokens]) -> PhraseClass:
        """The class with each phrase's spoken variant beside it ("what is" and "what's"),
        at the phrase's weight."""
        out: dict[Tokens, float] = defaultdict(float)
        for p, w in self.phrases:
            out[p] += w
            q = rewrite(p)
            if q != p:
                out[q] += w
        return PhraseClass(tuple(out.items()))

    @property
    def size(self) -> int:
        return len(self.phrases)

    @cached_property
    def _shape(self) -> _Shape:
        return _Shape.of(self.phrases)


@dataclass(frozen=True)
class Pattern:
    """A sequence of classes and its mass: how many sentences of the corpus it stands for."""

    classes: tuple[PhraseClass, ...]
    mass: float

    @classmethod
    def sentence(cls, words: Tokens, mass: float = 1.0) -> Pattern:
        return cls((PhraseClass.of(words),), mass)

    def generates(self, words: Sequence[str]) -> bool:
        """Whether ``words`` is one of the pattern's sentences (for checks and tests)."""
        words = tuple(words)
        ends = {0}
        for c in self.classes:
            ends = {
                i + len(p)
                for i in ends
                for p, w in c.phrases
                if w > 0 and words[i : i + len(p)] == p
            }
            if not ends:
                return False
        return len(words) in ends


def distinct(combinations: int, draws: int) -> float:
    """The expected number of distinct sentences among ``draws`` uniform picks of
    ``combinations``: the mass a pattern had when it was filled at random and deduplicated.

    >>> distinct(1, 150), round(distinct(20, 150), 2), round(distinct(10**6, 150), 2)
    (1.0, 19.99, 149.99)
    """
    if combinations <= 0:
        return 0.0
    if combinations == 1:
        return 1.0 if draws > 0 else 0.0
    return combinations * -math.expm1(draws * math.log1p(-1.0 / combinations))


@dataclass(frozen=True)
class _Shape:
    """What the counts need of a class: its phrases' own n-grams, and their edges."""

    inner: tuple[dict[tuple[str, ...], float], ...]
    first: dict[str, float]  # first word of a phrase of 1+ words
    first_two: dict[tuple[str, str], float]  # first two words of a phrase of 2+ words
    single: dict[str, float]  # a phrase of one word
    last_two: dict[tuple[str, str], float]  # last two words of a phrase of 2+ words
    empty: float  # phrases of no word

    @classmethod
    def of(cls, phrases: Iterable[tuple[Tokens, float]]) -> _Shape:
        inner: tuple[defaultdict[tuple[str, ...], float], ...] = (
            defaultdict(float),
            defaultdict(float),
            defaultdict(float),
        )
        first: dict[str, float] = defaultdict(float)
        first_two: dict[tuple[str, str], float] = defaultdict(float)
        single: dict[str, float] = defaultdict(float)
        last_two: dict[tuple[str, str], float] = defaultdict(float)
        empty = 0.0
        for p, w in phrases:
            for n in (1, 2, 3):
                for i in range(len(p) - n + 1):
                    inner[n - 1][p[i : i + n]] += w
            if not p:
                empty += w
                continue
            first[p[0]] += w
            if len(p) == 1:
                single[p[0]] += w
            else:
                first_two[(p[0], p[1])] += w
                last_two[(p[-2], p[-1])] += w
        return cls(
            tuple(dict(x) for x in inner),
            dict(first),
            dict(first_two),
            dict(single),
            dict(last_two),
            empty,
        )


def expected_counts(patterns: Iterable[Pattern]) -> Counts:
    """The n-gram counts (orders 1-3, ``<s>`` and ``</s>`` around each sentence, ``<s>`` not
    counted alone) of every sentence the patterns stand for, each at its share of its
    pattern's mass: a forward pass over each pattern by the last two words (the trigram's
    history), exact and linear in the classes' sizes."""
    counts: Counts = [defaultdict(float), defaultdict(float), defaultdict(float)]
    uni, bi, tri = counts
    for pattern in patterns:
        states: dict[Tokens, float] = {(BOS,): pattern.mass}
        for c in pattern.classes:
            states = _step(states, c._shape, counts)
        for h, m in states.items():
            uni[(EOS,)] += m
            bi[(h[-1], EOS)] += m
            if len(h) == 2:
                tri[(*h, EOS)] += m
    return counts


def _step(states: dict[Tokens, float], shape: _Shape, counts: Counts) -> dict[Tokens, float]:
    _, bi, tri = counts
    total = sum(states.values())
    by_last: dict[str, float] = defaultdict(float)
    for h, m in states.items():
        by_last[h[-1]] += m
        if len(h) == 2:
            for w, f in shape.first.items():
                tri[(h[0], h[1], w)] += m * f
    for order, inner in zip(counts, shape.inner, strict=True):
        for gram, f in inner.items():
            order[gram] += total * f
    nxt: dict[Tokens, float] = defaultdict(float)
    for last, m in by_last.items():
        for w, f in shape.first.items():
            bi[(last, w)] += m * f
        for (a, b), f in shape.first_two.items():
            tri[(last, a, b)] += m * f
        for w, f in shape.single.items():
            nxt[(last, w)] += m * f
    for pair, f in shape.last_two.items():
        nxt[pair] += total * f
    if shape.empty:
        for h, m in states.items():
            nxt[h] += m * shape.empty
    return nxt


def added(a: Counts, b: Counts, scale: float = 1.0) -> Counts:
    """``a`` + ``scale`` x ``b``, order by order (new counters)."""
    out: Counts = []
    for x, y in zip(a, b, strict=True):
        z = defaultdict(float, x)
        for k, v in y.items():
            z[k] += scale * v
        out.append(z)
    return out


def token_mass(counts: Counts) -> float:
    """The corpus's size in tokens (``</s>`` counted), as the answers' share is measured."""
    return float(sum(counts[0].values()))


@dataclass(frozen=True)
class ClassCorpus:
    """The corpus a language model is estimated from: patterns of classes (a sentence is a
    pattern of one phrase)."""

    patterns: tuple[Pattern, ...] = ()

    @classmethod
    def of(cls, sentences: Iterable[Tokens]) -> ClassCorpus:
        """Plain sentences, each once."""
        return cls(tuple(Pattern.sentence(tuple(s)) for s in dict.fromkeys(sentences) if s))

    def __add__(self, other: ClassCorpus) -> ClassCorpus:
        return ClassCorpus(self.patterns + other.patterns)

    def __len__(self) -> int:
        return len(self.patterns)

    def __contains__(self, words: object) -> bool:
        """Whether a pattern has the sentence ``words`` (a token tuple)."""
        return isinstance(words, tuple) and any(p.generates(words) for p in self.patterns)

    def phrases(self) -> Iterator[Tokens]:
        """Every phrase of every class, each once."""
        seen: set[int] = set()
        for p in self.patterns:
            for c in p.classes:
                if id(c) not in seen:
                    seen.add(id(c))
                    yield from (ph for ph, _ in c.phrases)

    @property
    def vocabulary(self) -> frozenset[str]:
        return frozenset(w for p in self.phrases() for w in p)

    def rewritten(self, rewrite: Callable[[Tokens], Tokens]) -> ClassCorpus:
        """Every phrase with its spoken variant beside it (:meth:`PhraseClass.rewritten`)."""
        done: dict[int, PhraseClass] = {}

        def of(c: PhraseClass) -> PhraseClass:
            if id(c) not in done:
                done[id(c)] = c.rewritten(rewrite)
            return done[id(c)]

        return ClassCorpus(
            tuple(Pattern(tuple(of(c) for c in p.classes), p.mass) for p in self.patterns)
        )

    def counts(self) -> Counts:
        return expected_counts(self.patterns)
