"""Property tests: no input makes the English layer raise, and every Parse is well-formed."""

from __future__ import annotations

from typing import Any, get_args

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sortbot.language.base import Location, Mention, Parse, Sentence, Vocabulary
from sortbot.language.en.wordnet import wordnet_available

pytestmark = pytest.mark.skipif(
    not wordnet_available(),
    reason="WordNet 3.0 is not installed (run 'bash scripts/setup.sh': apt package wordnet-base)",
)

VOCAB = Vocabulary(
    frozenset({"apple", "lemon", "basket", "box"}), frozenset({"basket", "box"}), frozenset({"red"})
)
WORDS = st.sampled_from(
    [
        "grab",
        "take",
        "put",
        "the",
        "a",
        "two",
        "three",
        "all",
        "of",
        "them",
        "it",
        "one",
        "ones",
        "left",
        "right",
        "basket",
        "box",
        "bin",
        "apple",
        "apples",
        "red",
        "green",
        "small",
        "big",
        "into",
        "in",
        "on",
        "to",
        "no",
        "yes",
        "not",
        "any",
        "which",
        "what",
        "how",
        "many",
        "where",
        "please",
        "um",
        "I'd",
        "don't",
        ",",
        ".",
        "?",
        "!",
        "florp",
        "kiwi",
        "table",
        "fruit",
        "things",
        "that",
        "this",
        "those",
    ]
)
SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _valid(p: Parse, text: str) -> None:
    assert isinstance(p, Parse)
    assert isinstance(p.sentence, Sentence)
    assert p.sentence.text == text
    assert -1 <= p.sentence.central < max(len(p.sentence.tokens), 1)
    assert p.interrogative in (None, "what", "how_many", "where")
    assert p.qty is None or p.qty == "all" or (isinstance(p.qty, int) and p.qty > 0)
    assert p.affirm in (None, True, False)
    for m in (p.obj, p.dest, p.ask_location):
        if m is None:
            continue
        assert isinstance(m, Mention)
        assert m.names <= VOCAB.names
        assert m.color is None or isinstance(m.color, str)
        assert m.size in (None, "big", "small")
        assert m.location is None or m.location in get_args(Location)
    assert all(isinstance(u, str) and u for u in p.unknown)


@SETTINGS
@given(st.text(max_size=300))
def test_any_text_parses(en: Any, text: str) -> None:
    _valid(en.parse(text, VOCAB), text)
    en.analyse(text)


@SETTINGS
@given(st.lists(WORDS, max_size=25).map(" ".join))
def test_word_salad_parses(en: Any, text: str) -> None:
    _valid(en.parse(text, VOCAB), text)


@pytest.mark.parametrize(
    "text",
    [
        "x" * 10_000,
        "🍎" * 3000,
        "\x00\x01\x02\x7f" * 100,
        "'; DROP TABLE apples; --",
        "<?xml version='1.0'?><a><b>apple</b></a>",
        "...,,,???!!!",
        "'" * 500,
        "don't " * 2000,
        "9" * 5000,
        "the the the the of of of into into",
        "\u202e\u200bgrab\ufeff apple",
    ],
)
def test_hostile_inputs(en: Any, text: str) -> None:
    _valid(en.parse(text, VOCAB), text)


def test_hypothesis_runs_fixture_once(en: Any) -> None:
    assert en.code == "en"


def test_each_end_is_a_place_the_parse_may_give(en: Any) -> None:
    """ "AECH/END" (Hypothesis's find): spelled back to "each end", the place at both ends of
    a row, one of the places a mention may say."""
    _valid(en.parse("AECH/END", VOCAB), "AECH/END")
