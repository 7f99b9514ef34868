"""Errors of the sensor package."""


class SensorError(ValueError):
    """A frame or point-cloud file could not be read, or is malformed."""
