"""Errors of the dialogue package."""

from sortbot.errors import SortbotError


class DialogueError(SortbotError, ValueError):
    """A dialogue resource (phrasebook) is missing or malformed, or a language is unknown."""
