"""A trigram language model in ARPA format, built from a small domain corpus (pure functions).

Absolute discounting with back-off (Ney, Essen, Kneser 1994); the unigram level is mixed with
a background unigram distribution so that words outside the domain have a path of their own
and out-of-domain speech is not forced into an in-domain sentence.
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from itertools import pairwise

BOS, EOS = "<s>", "</s>"
DISCOUNT = 0.5  # absolute discount D for bigrams and trigrams


@dataclass(frozen=True)
class NgramModel:
    """Probabilities (not logs) and back-off weights by n-gram, orders 1-3."""

    prob: Mapping[tuple[str, ...], float]
    backoff: Mapping[tuple[str, ...], float]

    @property
    def vocabulary(self) -> frozenset[str]:
        return frozenset(k[0] for k in self.prob if len(k) == 1) - {BOS, EOS}

    def p(self, word: str, history: Sequence[str]) -> float:
        """p(word | history) with back-off (for checks; the decoder reads the ARPA file)."""
        h = tuple(history[-2:])
        while True:
            if (*h, word) in self.prob:
                return self.prob[(*h, word)]
            if not h:
                return 0.0
            bow = self.backoff.get(h, 1.0)
            h = h[1:]
            return bow * self.p(word, h)


def train(
    sentences: Iterable[Sequence[str]],
    background: Mapping[str, float] | None = None,
    background_weight: float = 0.05,
    words: Iterable[str] = (),
) -> NgramModel:
    """A trigram model of ``sentences`` (token lists), mixed with ``background`` unigrams.

    ``background`` maps words to (unnormalised) probabilities; it gets ``background_weight``
    of the unigram mass. ``words`` are in the vocabulary as unigrams only (each gets the
    smoothing mass of an unseen word), not as sentences of their own: a lexicon's words that
    are no utterance alone ("will", "which") must not make "<s> will </s>" likely.

    >>> m = train([["put", "it", "here"], ["put", "them", "here"]])
    >>> round(m.p("it", ["<s>", "put"]), 3), round(m.p("here", ["put", "it"]), 3)
    (0.25, 0.5)
    >>> round(sum(m.p(w, ["put"]) for w in m.vocabulary | {"</s>"}), 6)
    1.0
    >>> m2 = train([["put", "it", "here"]], words=["which"])
    >>> "which" in m2.vocabulary, m2.p("which", ["<s>"]) < m2.p("put", ["<s>"])
    (True, True)
    """
    return estimate(count(sentences), background, background_weight, words)


def count(sentences: Iterable[Sequence[str]]) -> list[Counter[tuple[str, ...]]]:
    """The n-gram counts of ``sentences`` by order (1-3), ``<s>`` and ``</s>`` around each."""
    counts: list[Counter[tuple[str, ...]]] = [Counter(), Counter(), Counter()]
    for sent in sentences:
        toks = [BOS, *sent, EOS]
        for n in (1, 2, 3):
            for i in range(len(toks) - n + 1):
                gram = tuple(toks[i : i + n])
                if gram != (BOS,):
                    counts[n - 1][gram] += 1
    return counts


def estimate(
    counts: Sequence[Mapping[tuple[str, ...], float]],
    background: Mapping[str, float] | None = None,
    background_weight: float = 0.05,
    words: Iterable[str] = (),
    cutoff: float = 0.0,
) -> NgramModel:
    """The model of n-gram ``counts`` (:func:`count`'s, or expected counts, which may be
    fractions: a count under one is discounted in proportion, D x c, so a pair seen in a
    fifth of a sentence keeps a share of its own; whole counts as in :func:`train`).
    Bigrams and trigrams counted under ``cutoff`` are left out, their mass to the back-off
    (count cut-offs, as SRILM's ``-gtNmin``).

    >>> m = estimate([{("a",): 1.0, ("</s>",): 1.0}, {("<s>", "a"): 0.2, ("a", "</s>"): 1.0}, {}])
    >>> round(m.p("a", ["<s>"]), 2)
    0.5
    """
    prob: dict[tuple[str, ...], float] = {}
    # Unigrams: add-half smoothed domain estimate, mixed with the background.
    uni = {g[0]: c for g, c in counts[0].items() if c > 0}
    for w in words:
        if w not in (BOS, EOS):
            uni.setdefault(w, 0)
    total = sum(uni.values())
    bg = {w: p for w, p in (background or {}).items() if p > 0 and w not in (BOS, EOS)}
    bg_total = sum(bg.values())
    weight = background_weight if bg_total > 0 else 0.0
    vocab = set(uni) | set(bg)
    for w in vocab:
        dom = (uni[w] + 0.5) / (total + 0.5 * len(uni)) if w in uni else 0.0
        prob[(w,)] = (1 - weight) * dom + weight * bg.get(w, 0.0) / max(bg_total, 1e-300)
    norm = sum(prob.values())
    for k in prob:
        prob[k] /= norm
    prob[(BOS,)] = 0.0
    backoff: dict[tuple[str, ...], float] = {}
    followers: dict[tuple[str, ...], list[str]] = defaultdict(list)
    for n in (2, 3):
        hist_count: dict[tuple[str, ...], float] = defaultdict(float)
        for gram, c in counts[n - 1].items():
            hist_count[gram[:-1]] += c
        for gram, c in counts[n - 1].items():
            if c <= 0 or c < cutoff:
                continue
            prob[gram] = (c - DISCOUNT * min(1.0, c)) / hist_count[gram[:-1]]
            followers[gram[:-1]].append(gram[-1])
    model = NgramModel(prob, backoff)
    # Back-off weights (Katz's alpha): the mass left after discounting, spread over the lower
    # order's words not seen after the history; lower orders first, as higher ones use them.
    for h in sorted(followers, key=len):
        seen = followers[h]
        left = 1.0 - sum(prob[(*h, w)] for w in seen)
        lower = 1.0 - sum(model.p(w, h[1:]) for w in seen)
        backoff[h] = left / lower if lower > 1e-12 else 1.0
    return model


def said_together(model: NgramModel, words: Sequence[str]) -> bool:
    """Whether each word of ``words`` follows the one before it in the model's bigrams (not
    through the back-off to the unigrams alone): a sequence the task says.

    >>> m = train([("put", "them", "in", "the", "box")])
    >>> said_together(m, ["in", "the", "box"]), said_together(m, ["put", "box"])
    (True, False)
    """
    return all((a, b) in model.prob for a, b in pairwise(words))


#: The least probability a word of :func:`fit` counts for (-12 in log10): one the model lacks.
FLOOR = 1e-12

#: A phrase of a word class and the phrases the model has in that class's slot.
Classes = Mapping[tuple[str, ...], Sequence[tuple[str, ...]]]


def fit(model: NgramModel, words: Sequence[str], classes: Classes | None = None) -> float:
    """How well ``words`` read as a sentence of the model: the mean log10 probability per
    word (the sentence's end counted as one), each given the two before; -12 a word at most
    (one the model does not have). Per word, so a long sentence is not worse for its length.

    ``classes``: a phrase that fills a slot of the task (an object's name: "kiwis") counts
    as its class, the sentence's probability summed over the phrase itself and the class's
    phrases the model has in that slot (the scene's names), as a class-based model would
    score it; the choice of the name is no part of whether the sentence reads as the task.
    A class can only raise the fit (the phrase itself is among the sum's terms).

    >>> m = train([("put", "it", "here")] * 3)
    >>> fit(m, ["put", "it", "here"]) > fit(m, ["here", "it", "put"])
    True
    >>> m = train([("how", "many", "apples")] * 3, words=["kiwis"])
    >>> round(fit(m, ["how", "many", "kiwis"]), 1), round(fit(m, ["how", "many", "apples"]), 1)
    (-0.7, -0.1)
    >>> cls = {("kiwis",): [("apples",)], ("apples",): [("apples",)]}
    >>> round(fit(m, ["how", "many", "kiwis"], cls), 2), round(fit(m, ["how", "many", "apples"]), 2)
    (-0.08, -0.08)
    """
    slots = _slots(tuple(words), classes or {})
    # the sum over every choice of the slots' phrases, by its last two words (the trigram's
    # history): a forward pass, exact and linear in the sentence's length
    states: dict[tuple[str, ...], float] = {(BOS,): 1.0}
    for alternatives in [*slots, ((EOS,),)]:
        nxt: dict[tuple[str, ...], float] = defaultdict(float)
        for history, mass in states.items():
            for phrase in alternatives:
                h, p = list(history), mass
                for w in phrase:
                    p *= max(model.p(w, h[-2:]), FLOOR)
                    h.append(w)
                nxt[tuple(h[-2:])] += p
        states = nxt
    total = sum(states.values())
    return max(math.log10(max(total, 1e-300)), -12.0 * (len(words) + 1)) / (len(words) + 1)


def _slots(words: tuple[str, ...], classes: Classes) -> list[tuple[tuple[str, ...], ...]]:
    """The sentence as its slots: each word alone, or a class's phrase (the longest found
    first, left to right) with its class's phrases as the alternatives."""
    longest = max((len(k) for k in classes), default=0)
    out: list[tuple[tuple[str, ...], ...]] = []
    i = 0
    while i < len(words):
        for n in range(min(longest, len(words) - i), 0, -1):
            phrase = words[i : i + n]
            if phrase in classes:
                out.append(tuple(dict.fromkeys([phrase, *classes[phrase]])))
                i += n
                break
        else:
            out.append((words[i : i + 1],))
            i += 1
    return out


def to_arpa(model: NgramModel) -> str:
    """The model as ARPA text (log10 probabilities and back-off weights)."""
    by_order: list[list[tuple[str, ...]]] = [[], [], []]
    for gram in model.prob:
        by_order[len(gram) - 1].append(gram)
    lines = ["\\data\\"] + [f"ngram {n + 1}={len(g)}" for n, g in enumerate(by_order) if g]
    for n, grams in enumerate(by_order):
        if not grams:
            continue
        lines += ["", f"\\{n + 1}-grams:"]
        for gram in sorted(grams):
            p = model.prob[gram]
            lp = -99.0 if p <= 0 else math.log10(p)
            row = f"{lp:.6f}\t{' '.join(gram)}"
            if n < 2 and gram in model.backoff:
                row += f"\t{math.log10(max(model.backoff[gram], 1e-99)):.6f}"
            lines.append(row)
    lines += ["", "\\end\\", ""]
    return "\n".join(lines)
