"""Errors of the scene package."""

from sortbot.errors import SortbotError


class SceneError(SortbotError, ValueError):
    """A semantic map (or a frame transform) could not be read or is invalid."""
