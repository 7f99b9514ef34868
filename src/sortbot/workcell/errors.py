"""Errors of the workcell package."""

from __future__ import annotations

from sortbot.errors import SortbotError


class WorkcellError(SortbotError, ValueError):
    """An object the workcell has no class for, or a size or colour it cannot have."""
