"""Errors of the simulation package."""


class SimError(ValueError):
    """A simulated world, scene or camera could not be built or used (bad input, no simulator)."""
