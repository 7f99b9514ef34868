"""Errors of the dialogue package."""


class DialogueError(ValueError):
    """A dialogue resource (phrasebook) is missing or malformed, or a language is unknown."""
