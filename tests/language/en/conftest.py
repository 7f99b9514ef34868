"""Shared fixtures for the English layer: one EnglishLanguage per test module."""

from __future__ import annotations

import pytest

from sortbot.language.en.wordnet import wordnet_available

needs_wordnet = pytest.mark.skipif(
    not wordnet_available(),
    reason="WordNet 3.0 is not installed (run 'bash scripts/setup.sh': apt package wordnet-base)",
)


@pytest.fixture(scope="module")
def en():  # type: ignore[no-untyped-def]
    if not wordnet_available():
        pytest.skip("WordNet 3.0 is not installed (run 'bash scripts/setup.sh')")
    from sortbot.language.en import EnglishLanguage

    return EnglishLanguage()
