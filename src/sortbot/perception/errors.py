"""Errors of the perception package."""

from sortbot.errors import SortbotError


class PerceptionError(SortbotError, ValueError):
    """Input the perception pipeline cannot use: bad shapes, no table, missing models."""
