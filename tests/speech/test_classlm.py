"""The patterns of phrase classes and their expected n-gram counts (issue 12, session 13)."""

from __future__ import annotations

from collections import defaultdict
from itertools import product

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sortbot.speech.classlm import ClassCorpus, Pattern, PhraseClass, distinct, expected_counts
from sortbot.speech.ngram import BOS, EOS, count, estimate

WORDS = st.sampled_from(["put", "the", "apple", "in", "basket", "red", "two", "yes"])
PHRASES = st.lists(st.lists(WORDS, max_size=3).map(tuple), min_size=1, max_size=4)
PATTERNS = st.lists(
    st.tuples(st.lists(PHRASES, min_size=1, max_size=4), st.floats(0.1, 20.0)),
    min_size=1,
    max_size=3,
)


Raw = list[tuple[list[list[tuple[str, ...]]], float]]


def _patterns(raw: Raw) -> list[Pattern]:
    return [Pattern(tuple(PhraseClass.uniform(c) for c in cs), m) for cs, m in raw]


def _enumerated(patterns: list[Pattern]) -> list[dict[tuple[str, ...], float]]:
    """The reference: every sentence of every pattern written out, counted at its weight."""
    out: list[dict[tuple[str, ...], float]] = [defaultdict(float) for _ in range(3)]
    for pattern in patterns:
        for choice in product(*(c.phrases for c in pattern.classes)):
            weight = pattern.mass
            words: list[str] = []
            for phrase, w in choice:
                weight *= w
                words += phrase
            for n, order in enumerate(count([words])):
                for gram, c in order.items():
                    out[n][gram] += weight * c
    return out


@settings(max_examples=60, deadline=None)
@given(PATTERNS)
def test_the_counts_are_those_of_every_sentence_written_out(raw: Raw) -> None:
    patterns = _patterns(raw)
    got, want = expected_counts(patterns), _enumerated(patterns)
    for g, w in zip(got, want, strict=True):
        keys = {k for k, v in g.items() if v > 1e-12} | {k for k, v in w.items() if v > 1e-12}
        for k in keys:
            assert g.get(k, 0.0) == pytest.approx(w.get(k, 0.0), rel=1e-9, abs=1e-12), k


@settings(max_examples=40, deadline=None)
@given(PATTERNS, st.sampled_from([0.0, 0.3, 1.0]))
def test_every_history_of_expected_counts_gives_a_distribution(raw: Raw, cutoff: float) -> None:
    corpus = ClassCorpus(tuple(_patterns(raw)))
    m = estimate(corpus.counts(), {"hello": 1.0}, 0.1, cutoff=cutoff)
    vocab = sorted(m.vocabulary | {EOS})
    histories = {(BOS,)} | {g[:-1] for g in m.prob if len(g) > 1}
    for h in histories:
        assert sum(m.p(w, list(h)) for w in vocab) == pytest.approx(1.0, abs=1e-9), h


def test_a_pattern_generates_its_sentences_and_no_others() -> None:
    verbs = PhraseClass.uniform([("put",), ("move",)])
    things = PhraseClass.uniform([("the", "apple"), ("it",), ()])
    corpus = ClassCorpus((Pattern((verbs, things), 2.0),)) + ClassCorpus.of([("yes",)])
    assert ("move", "the", "apple") in corpus and ("put",) in corpus and ("yes",) in corpus
    assert ("move", "apple") not in corpus and ("the", "apple") not in corpus
    assert corpus.vocabulary == {"put", "move", "the", "apple", "it", "yes"}


def test_a_spoken_variant_is_a_sentence_more() -> None:
    # "what is" and "what's": as the contracted copy of a sentence was, the variant adds to
    # the phrase's weight instead of taking half of it
    asks = PhraseClass.uniform([("what", "is"), ("where", "is")])
    short: dict[tuple[str, ...], tuple[str, ...]] = {("what", "is"): ("what's",)}
    variant = asks.rewritten(lambda p: short.get(p, p))
    assert dict(variant.phrases) == {("what", "is"): 0.5, ("what's",): 0.5, ("where", "is"): 0.5}


def test_a_count_under_one_keeps_a_share_and_a_cutoff_drops_it() -> None:
    lead = PhraseClass.uniform([("could", "you"), ("please",)])
    verbs = PhraseClass.uniform([(v,) for v in ("put", "move", "grab", "take", "lift")])
    counts = expected_counts([Pattern((lead, verbs), 4.0)])  # 0.4 of each pair
    assert counts[2][("could", "you", "move")] == pytest.approx(0.4)
    assert counts[2][(BOS, "please", "move")] == pytest.approx(0.4)
    kept, cut = estimate(counts), estimate(counts, cutoff=0.5)
    assert ("could", "you", "move") in kept.prob and ("could", "you", "move") not in cut.prob
    assert kept.p("move", ["could", "you"]) == pytest.approx(kept.p("lift", ["could", "you"]))
    assert cut.p("move", ["could", "you"]) > 0


def test_the_mass_of_a_pattern_is_what_its_random_fills_gave() -> None:
    assert distinct(1, 150) == 1.0 and distinct(5, 0) == 0.0
    assert distinct(3, 150) == pytest.approx(3.0)
    assert 149 < distinct(10**6, 150) < 150
