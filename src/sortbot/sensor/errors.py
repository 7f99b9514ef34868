"""Errors of the sensor package."""

from sortbot.errors import SortbotError


class SensorError(SortbotError, ValueError):
    """A frame or point-cloud file could not be read, or is malformed."""
