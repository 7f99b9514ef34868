"""Errors of the simulation package."""

from sortbot.errors import SortbotError


class SimError(SortbotError, ValueError):
    """A simulated world, scene or camera could not be built or used (bad input, no simulator)."""
