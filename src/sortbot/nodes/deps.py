"""The optional middleware: ``cyclonedds`` (the ``dds`` extra), imported behind one guard."""

from __future__ import annotations

from types import ModuleType

from sortbot.errors import missing_extra_message
from sortbot.nodes.errors import NodesError

MISSING = missing_extra_message("dds", "cyclonedds", "the node graph")


def require_dds() -> ModuleType:
    """The ``cyclonedds`` package, or NodesError("missing_extra") with one clear line."""
    try:
        import cyclonedds
        import cyclonedds.domain  # the C library loads here
    except ImportError:
        raise NodesError("missing_extra", MISSING) from None
    return cyclonedds


def dds_available() -> bool:
    try:
        require_dds()
    except NodesError:
        return False
    return True
