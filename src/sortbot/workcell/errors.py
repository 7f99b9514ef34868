"""Errors of the workcell package."""

from __future__ import annotations


class WorkcellError(ValueError):
    """An object the workcell has no class for, or a size or colour it cannot have."""
