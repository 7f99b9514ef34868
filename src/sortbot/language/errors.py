"""Errors of the language package."""

from sortbot.errors import SortbotError


class LanguageError(SortbotError, ValueError):
    """A language resource is missing or malformed, or a language is not supported."""
