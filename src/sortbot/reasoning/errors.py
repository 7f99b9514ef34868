"""Errors of the reasoning package."""


class CaseBaseError(ValueError):
    """A case-base file is missing, malformed, or cannot be written."""


class ReasoningError(RuntimeError):
    """The reasoning reached a state it cannot handle (a bug, reported instead of a crash)."""
