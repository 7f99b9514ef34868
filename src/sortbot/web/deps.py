"""The web extra: imported behind one guard so its absence is one clear line."""

from __future__ import annotations

from sortbot.errors import MissingExtraError


def require_web() -> None:
    """Raise :class:`~sortbot.errors.MissingExtraError` naming the ``web`` extra when starlette, uvicorn or websockets is absent."""
    missing = []
    for module in ("starlette", "uvicorn", "websockets"):
        try:
            __import__(module)
        except ImportError:
            missing.append(module)
    if missing:
        raise MissingExtraError("web", ", ".join(missing), "the web console")
