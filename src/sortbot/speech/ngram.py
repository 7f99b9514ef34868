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
    counts: list[Counter[tuple[str, ...]]] = [Counter(), Counter(), Counter()]
    for sent in sentences:
        toks = [BOS, *sent, EOS]
        for n in (1, 2, 3):
            for i in range(len(toks) - n + 1):
                gram = tuple(toks[i : i + n])
                if gram != (BOS,):
                    counts[n - 1][gram] += 1
    prob: dict[tuple[str, ...], float] = {}
    # Unigrams: add-half smoothed domain estimate, mixed with the background.
    uni = {g[0]: c for g, c in counts[0].items()}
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
        hist_count: Counter[tuple[str, ...]] = Counter()
        for gram, c in counts[n - 1].items():
            hist_count[gram[:-1]] += c
        for gram, c in counts[n - 1].items():
            prob[gram] = (c - DISCOUNT) / hist_count[gram[:-1]]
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


def fit(model: NgramModel, words: Sequence[str]) -> float:
    """How well ``words`` read as a sentence of the model: the mean log10 probability per
    word (the sentence's end counted as one), each given the two before; -12 a word at most
    (one the model does not have). Per word, so a long sentence is not worse for its length.

    >>> m = train([("put", "it", "here")] * 3)
    >>> fit(m, ["put", "it", "here"]) > fit(m, ["here", "it", "put"])
    True
    """
    history = [BOS]
    logs = []
    for w in [*words, EOS]:
        logs.append(max(math.log10(max(model.p(w, history[-2:]), 1e-300)), -12.0))
        history.append(w)
    return sum(logs) / len(logs)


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
