"""Errors of the robot package."""

from __future__ import annotations


class RobotError(RuntimeError):
    """The robot cannot be built or used as asked (e.g. an arm it does not have)."""
