"""Relative-position-offset sentence similarity (the paper's eqs. 3-4, Fig. 8).

Language-neutral: a language supplies the analysed sentences (tokens and positions relative to
the central word) and a word-similarity function over its lexical knowledge base.

Eq. 3 sums ``Sim(W1i, W2j) * Wpos`` over word pairs and divides by ``Max(m, n)``. Summed over
*all* pairs the value is unbounded (a sentence of ten "apple"s would beat an exact match), so,
as the usual reading of the formula does, each word contributes its best-aligned partner: for
word ``i`` of S1, ``max_j Sim(W1i, W2j) * Wpos(i, j)``. The score is made symmetric by averaging
both directions, which keeps it in [0, 1] with 1 for identical sentences.

Words are weighted by their part of speech: function words (articles, prepositions,
pronouns, conjunctions) carry a fraction of a content word's weight. With every weight 1 this
is eq. 3 exactly; the weights let "a small red apple ... right basket" find the case about
small red apples rather than the one that shares its "a", "and", "it" and "in".
"""

from __future__ import annotations

from collections.abc import Callable

from sortbot.language.base import Sentence, Token

WordSim = Callable[[Token, Token], float]

#: Weight of a word in eq. 3 by POS; unlisted tags weigh 1.
POS_WEIGHT = {
    "DET": 0.3,
    "ADP": 0.3,
    "PRON": 0.3,
    "CONJ": 0.2,
    "PART": 0.2,
    "PUNCT": 0.0,
    "INTJ": 0.1,
}


def word_weight(token: Token) -> float:
    return POS_WEIGHT.get(token.pos, 1.0)


def position_weight(pos1: int, pos2: int, length: int) -> float:
    """Eq. 4: ``Wpos = 1 - |pos(W1) - pos(W2)| / Max(m, n)``, floored at 0."""
    if length <= 0:
        return 0.0
    return max(0.0, 1.0 - abs(pos1 - pos2) / length)


def _directed(
    s1: tuple[Token, ...],
    p1: tuple[int, ...],
    w1: tuple[float, ...],
    s2: tuple[Token, ...],
    p2: tuple[int, ...],
    word_sim: WordSim,
    length: int,
    norm: float,
) -> float:
    """One direction of eq. 3: each word of ``s1`` (weights ``w1``) with its best-aligned
    partner in ``s2``; ``p1``, ``p2`` their positions (eq. 4's ``Wpos`` written out, as
    :func:`position_weight` computes it)."""
    total = 0.0
    pairs = tuple(zip(s2, p2, strict=True))
    for a, pos_a, weight in zip(s1, p1, w1, strict=True):
        best = 0.0
        for b, pos_b in pairs:
            sim = word_sim(a, b)
            if sim <= best:
                continue
            wpos = 1.0 - abs(pos_a - pos_b) / length
            score = sim * (wpos if wpos > 0.0 else 0.0)  # eq. 3 term
            if score > best:
                best = score
        total += weight * best
    return total / norm  # eq. 3 normalisation by Max(m, n), counted in word weights


def sentence_similarity(s1: Sentence, s2: Sentence, word_sim: WordSim) -> float:
    """Eqs. 3-4 similarity of two analysed sentences, in [0, 1].

    >>> from sortbot.language.base import Sentence, Token
    >>> t = lambda w: Token(w, w, "NOUN")
    >>> a = Sentence("red apple", (t("red"), t("apple")), 1)
    >>> exact = lambda x, y: 1.0 if x.lemma == y.lemma else 0.0
    >>> sentence_similarity(a, a, exact)
    1.0
    >>> b = Sentence("green apple", (t("green"), t("apple")), 1)
    >>> sentence_similarity(a, b, exact)
    0.5
    """
    t1, t2 = s1.tokens, s2.tokens
    length = max(len(t1), len(t2))
    if length == 0:
        return 0.0
    w1, w2 = tuple(map(word_weight, t1)), tuple(map(word_weight, t2))
    norm = max(sum(w1), sum(w2))
    if norm <= 0:
        return 0.0
    p1, p2 = s1.positions, s2.positions
    forward = _directed(t1, p1, w1, t2, p2, word_sim, length, norm)
    backward = _directed(t2, p2, w2, t1, p1, word_sim, length, norm)
    return min(1.0, (forward + backward) / 2.0)
