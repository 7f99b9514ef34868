"""Tokens, lemmas, POS, global qualifiers and the central word; word and sentence similarity."""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Token, Vocabulary
from sortbot.language.en.resources import load_words
from sortbot.language.en.tokens import norms, tokenize
from sortbot.language.errors import LanguageError

WORDS = load_words()


def _norms(text: str) -> tuple[str, ...]:
    return norms(tokenize(text, WORDS.contractions, WORDS.suffixes))


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Don't grab it!", ("do", "not", "grab", "it")),
        ("I'd like 2 apples", ("i", "would", "like", "2", "apples")),
        ("what's on the left-hand side?", ("what", "is", "on", "the", "left", "hand", "side")),
        ("dont  GRAB\tthe   APPLE", ("do", "not", "grab", "the", "apple")),
        ("can’t", ("can", "not")),
        ("3apples", ("3", "apples")),
        ("let's go", ("let", "us", "go")),
        ("", ()),
        ("!!!???", ()),
        ("\x00\x07grab\x1b[0m", ("grab", "0", "m")),
        ("🍎 apple 🍏", ("apple",)),
    ],
)
def test_tokenize(text: str, expected: tuple[str, ...]) -> None:
    assert _norms(text) == expected


def test_tokenize_caps_length() -> None:
    assert len(tokenize("apple " * 5000, WORDS.contractions, WORDS.suffixes)) <= 200


def test_missing_word_list(tmp_path: Any) -> None:
    with pytest.raises(LanguageError, match="not found"):
        load_words(tmp_path / "nope.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{", encoding="utf-8")
    with pytest.raises(LanguageError, match="malformed JSON at line 1"):
        load_words(bad)
    bad.write_text("{}", encoding="utf-8")
    with pytest.raises(LanguageError, match="malformed"):
        load_words(bad)


def _lemmas(en: Any, text: str) -> list[tuple[str, str]]:
    return [(t.lemma, t.pos) for t in en.analyse(text).tokens]


def test_lemmas_and_pos(en: Any) -> None:
    got = dict(_lemmas(en, "grabbed the apples and boxes"))
    assert got["grab"] == "VERB"
    assert got["apple"] == "NOUN"
    assert got["box"] == "NOUN"
    assert dict(_lemmas(en, "the"))["the"] == "DET"


def test_orange_noun_or_adjective(en: Any) -> None:
    assert ("orange", "NOUN") in _lemmas(en, "grab an orange")
    assert ("orange", "ADJ") in _lemmas(en, "grab the orange apple")


def test_imperative_verb_and_numbers(en: Any) -> None:
    toks = en.analyse("Place two apples in the box").tokens
    assert (toks[0].lemma, toks[0].pos) == ("place", "VERB")
    assert (toks[1].lemma, toks[1].pos) == ("2", "NUM")
    assert en.analyse("put 3 apples").tokens[1].lemma == "3"


def test_qualifiers_removed(en: Any) -> None:
    s = en.analyse("Um, could you please just grab the red apple, thanks")
    assert [t.lemma for t in s.tokens] == ["grab", "the", "red", "apple"]
    assert s.tokens[s.central].lemma == "grab"


@pytest.mark.parametrize(
    ("text", "central"),
    [
        ("grab two small green apples and put them into the right basket", "grab"),
        ("I want small green apples", "want"),
        ("how many small green apples on the platform", "apple"),
        ("what is that on the platform", "what"),
        ("the right basket", "basket"),
        ("which fruit is the biggest", "fruit"),
    ],
)
def test_central_word(en: Any, text: str, central: str) -> None:
    s = en.analyse(text)
    assert s.central >= 0
    assert s.tokens[s.central].lemma == central
    assert s.positions[s.central] == 0


def test_no_content_word(en: Any) -> None:
    assert en.analyse("").central == -1
    assert en.analyse("?!").tokens == ()


def _tok(lemma: str, pos: str) -> Token:
    return Token(lemma, lemma, pos)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("a", "b", "pos", "value"),
    [
        ("grab", "take", "VERB", 0.40),
        ("basket", "bin", "NOUN", 0.875),
        ("apple", "fruit", "NOUN", 0.90),
        ("apple", "basket", "NOUN", 0.42),
        ("apple", "apple", "NOUN", 1.0),
    ],
)
def test_word_similarity(en: Any, a: str, b: str, pos: str, value: float) -> None:
    assert en.word_similarity(_tok(a, pos), _tok(b, pos)) == pytest.approx(value, abs=0.005)


def test_word_similarity_needs_matching_pos(en: Any) -> None:
    assert en.word_similarity(_tok("apple", "NOUN"), _tok("grab", "VERB")) == 0.0
    assert en.word_similarity(_tok("the", "DET"), _tok("a", "DET")) == 0.0
    assert 0.0 < en.word_similarity(_tok("red", "ADJ"), _tok("green", "ADJ")) < 1.0


def test_sentence_similarity_prefers_paraphrase(en: Any) -> None:
    case = en.analyse("grab two small green apples and put them into the right basket")
    para = en.analyse("please take 2 little green apples and drop them in the right bin")
    other = en.analyse("what is that on the platform")
    assert en.sentence_similarity(case, case) == pytest.approx(1.0)
    assert en.sentence_similarity(case, para) > en.sentence_similarity(case, other)
    assert 0.0 <= en.sentence_similarity(para, other) <= 1.0


def test_instances_do_not_share_caches(en: Any) -> None:
    from sortbot.language.en import EnglishLanguage

    other = EnglishLanguage()
    other.parse("grab the apple", Vocabulary(frozenset({"apple"}), frozenset()))
    assert other._info is not en._info
    assert other._names is not en._names
    assert other.wordnet is not en.wordnet
