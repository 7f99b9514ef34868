"""Errors of the language package."""


class LanguageError(ValueError):
    """A language resource is missing or malformed, or a language is not supported."""
