"""Errors of the robot package."""

from __future__ import annotations

from sortbot.errors import SortbotError


class RobotError(SortbotError, RuntimeError):
    """The robot cannot be built or used as asked (e.g. an arm it does not have)."""
