"""Errors of the perception package."""

from typing import TypeVar

from sortbot.errors import SortbotError

T = TypeVar("T")


class PerceptionError(SortbotError, ValueError):
    """Input the perception pipeline cannot use: bad shapes, no table, missing models."""


def given(value: T | None, what: str) -> T:
    """``value``, which an earlier stage guarantees; if it is missing, an error naming it (not
    an ``assert``, which ``python -O`` strips)."""
    if value is None:
        raise PerceptionError(f"internal: {what} is missing")
    return value
