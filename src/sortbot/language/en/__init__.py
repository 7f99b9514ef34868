"""The English language layer: WordNet-based tokens, similarity and slot extraction."""

from sortbot.language.en.language import EnglishLanguage

__all__ = ["EnglishLanguage"]
