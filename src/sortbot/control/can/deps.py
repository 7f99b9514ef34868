"""The optional extra ``can`` (python-can, canopen), imported only when a bus is opened."""

from __future__ import annotations

from types import ModuleType

from sortbot.control.errors import ControlError

INSTALL_HINT = "pip install 'sortbot[can]'"


def require_can() -> tuple[ModuleType, ModuleType]:
    """Import ``can`` and ``canopen``, or say which extra to install."""
    try:
        import can
        import canopen
    except ImportError as err:
        raise ControlError(
            "communication",
            f"the CAN backend needs python-can and canopen (the extra 'can'): {INSTALL_HINT}",
        ) from err
    return can, canopen
