"""Errors of the evaluation package."""

from sortbot.errors import SortbotError


class EvalError(SortbotError, ValueError):
    """An evaluation file or episode is malformed."""
