"""Errors of the evaluation package."""


class EvalError(ValueError):
    """An evaluation file or episode is malformed."""
