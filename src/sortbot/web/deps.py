"""The web extra: imported behind one guard so its absence is one clear line."""

from __future__ import annotations

from sortbot.web.errors import WebError

EXTRA_HINT = "pip install 'sortbot[web]' (or bash scripts/setup.sh)"


def require_web() -> None:
    """Raise :class:`WebError` naming the extra when starlette, uvicorn or websockets is absent."""
    missing = []
    for module in ("starlette", "uvicorn", "websockets"):
        try:
            __import__(module)
        except ImportError:
            missing.append(module)
    if missing:
        raise WebError(
            f"the web console needs the web extra ({', '.join(missing)} missing): {EXTRA_HINT}",
            "missing_extra",
        )
