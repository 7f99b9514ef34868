"""Errors of the reasoning package."""

from sortbot.errors import SortbotError


class CaseBaseError(SortbotError, ValueError):
    """A case-base file is missing, malformed, or cannot be written."""


class ReasoningError(SortbotError, RuntimeError):
    """The reasoning reached a state it cannot handle (a bug, reported instead of a crash)."""
