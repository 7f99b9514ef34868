"""Errors of the scene package."""


class SceneError(ValueError):
    """A semantic map (or a frame transform) could not be read or is invalid."""
