"""The optional middleware: ``cyclonedds`` (the ``dds`` extra), imported behind one guard."""

from __future__ import annotations

from types import ModuleType

from sortbot.errors import MissingExtraError, missing_extra_message, require

MISSING = missing_extra_message("dds", "cyclonedds", "the node graph")


def require_dds() -> ModuleType:
    """The ``cyclonedds`` package, or :class:`~sortbot.errors.MissingExtraError` naming the
    ``dds`` extra."""
    cyclonedds = require("cyclonedds", "dds", "the node graph")
    require("cyclonedds.domain", "dds", "the node graph")  # the C library loads here
    return cyclonedds


def dds_available() -> bool:
    try:
        require_dds()
    except MissingExtraError:
        return False
    return True
