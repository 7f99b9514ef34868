"""Errors of the perception package."""


class PerceptionError(ValueError):
    """Input the perception pipeline cannot use: bad shapes, no table, missing models."""
