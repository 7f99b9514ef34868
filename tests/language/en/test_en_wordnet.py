"""The WordNet reader: lookup, morphy, Wu-Palmer; raced against nltk's reader on the same files."""

from __future__ import annotations

import shutil
import warnings
from pathlib import Path
from typing import Any

import pytest

from sortbot.language.en.wordnet import WordNet, wordnet_available, wordnet_root
from sortbot.language.errors import LanguageError

pytestmark = pytest.mark.skipif(
    not wordnet_available(),
    reason="WordNet 3.0 is not installed (run 'bash scripts/setup.sh': apt package wordnet-base)",
)

HERE = Path(__file__).parent


@pytest.fixture(scope="module")
def wn() -> WordNet:
    return WordNet()


@pytest.fixture(scope="module")
def nltk_wn(tmp_path_factory: pytest.TempPathFactory) -> Any:
    """nltk's reader over a copy of the same files (field notes: copies, lexnames, no map_wn)."""
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    class LocalReader(WordNetCorpusReader):  # type: ignore[misc]
        def map_wn(self, version: str = "wordnet") -> None:
            return None

    root = tmp_path_factory.mktemp("wordnet")
    for f in wordnet_root().iterdir():
        if f.is_file():
            shutil.copy(f, root / f.name)
    shutil.copy(HERE / "lexnames", root / "lexnames")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return LocalReader(str(root), None)


@pytest.mark.parametrize(
    ("form", "pos", "base"),
    [
        ("apples", "n", "apple"),
        ("boxes", "n", "box"),
        ("grabbed", "v", "grab"),
        ("took", "v", "take"),
        ("picking", "v", "pick"),
        ("happier", "a", "happy"),
        ("mice", "n", "mouse"),
        ("baskets", "n", "basket"),
        ("florps", "n", None),
        ("", "n", None),
    ],
)
def test_morphy(wn: WordNet, form: str, pos: str, base: str | None) -> None:
    assert wn.morphy(form, pos) == base


@pytest.mark.parametrize(
    ("a", "b", "pos", "value"),
    [
        ("grab", "take", "v", 0.40),
        ("basket", "bin", "n", 0.875),
        ("apple", "fruit", "n", 0.90),
        ("apple", "basket", "n", 0.42),
    ],
)
def test_field_note_values(wn: WordNet, a: str, b: str, pos: str, value: float) -> None:
    best = max(wn.wup(x.key, y.key) for x in wn.synsets(a, pos) for y in wn.synsets(b, pos))
    assert best == pytest.approx(value, abs=0.005)


PAIRS = [
    ("apple", "lemon", "n"),
    ("apple", "banana", "n"),
    ("kiwi", "apple", "n"),
    ("box", "crate", "n"),
    ("bin", "bucket", "n"),
    ("tray", "basket", "n"),
    ("cup", "mug", "n"),
    ("table", "platform", "n"),
    ("dog", "apple", "n"),
    ("red", "green", "n"),
    ("grab", "grasp", "v"),
    ("put", "place", "v"),
    ("move", "carry", "v"),
    ("give", "take", "v"),
    ("sort", "drop", "v"),
    ("throw", "deposit", "v"),
    ("want", "need", "v"),
    ("know", "grab", "v"),
]


@pytest.mark.parametrize(("a", "b", "pos"), PAIRS)
def test_wup_matches_nltk(wn: WordNet, nltk_wn: Any, a: str, b: str, pos: str) -> None:
    for x, sx in zip(wn.synsets(a, pos), nltk_wn.synsets(a, pos), strict=True):
        assert x.key[1] == sx.offset()
        for y, sy in zip(wn.synsets(b, pos), nltk_wn.synsets(b, pos), strict=True):
            assert wn.wup(x.key, y.key) == pytest.approx(sx.wup_similarity(sy) or 0.0), (sx, sy)


@pytest.mark.parametrize(
    "word", ["apples", "grabbed", "boxes", "leaves", "better", "ran", "oranges"]
)
def test_morphy_matches_nltk(wn: WordNet, nltk_wn: Any, word: str) -> None:
    for pos in "nva":
        assert wn.morphy(word, pos) == nltk_wn.morphy(word, pos)


def test_lookup_edges(wn: WordNet) -> None:
    assert wn.offsets("", "n") == ()
    assert wn.offsets("a b", "n") == ()
    assert wn.offsets("苹果", "n") == ()
    assert wn.offsets("zzzz", "x") == ()
    assert wn.has("production_line", "n")
    assert wn.synset_named("move.v.02") is not None
    assert wn.synset_named("nonsense") is None
    assert wn.synset_named("apple.n.99") is None


def test_missing_wordnet_says_how_to_install(tmp_path: Path) -> None:
    with pytest.raises(LanguageError, match=r"bash scripts/setup\.sh.*wordnet-base"):
        WordNet(tmp_path)


def test_missing_wordnet_from_language(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from sortbot.language.en import EnglishLanguage

    monkeypatch.setenv("SORTBOT_WORDNET", str(tmp_path))
    with pytest.raises(LanguageError, match="wordnet-base"):
        EnglishLanguage()
