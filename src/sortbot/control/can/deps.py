"""The optional extra ``can`` (python-can, canopen), imported only when a bus is opened."""

from __future__ import annotations

from types import ModuleType

from sortbot.control.errors import ControlError
from sortbot.errors import missing_extra_message


def require_can() -> tuple[ModuleType, ModuleType]:
    """Import ``can`` and ``canopen``, or say which extra to install."""
    try:
        import can
        import canopen
    except ImportError as err:
        message = missing_extra_message("can", err.name or "python-can", "the CAN backend")
        raise ControlError("communication", message) from err
    return can, canopen
