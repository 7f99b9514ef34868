"""jieba, imported without ``pkg_resources``.

jieba 0.42's ``_compat`` imports ``pkg_resources`` only to open its own data files, and falls
back to opening them by path when that import fails. Importing ``pkg_resources`` scans every
installed distribution (0.3-0.7 s here, a third of a Chinese session's start), so it is held
back while jieba loads: an entry of None in ``sys.modules`` makes that one import fail
(Python's documented way). A process that has already imported it keeps it.
"""

from __future__ import annotations

import sys

_HELD_BACK = "pkg_resources" not in sys.modules
if _HELD_BACK:
    sys.modules["pkg_resources"] = None  # type: ignore[assignment]
try:
    import jieba
finally:
    if _HELD_BACK:
        del sys.modules["pkg_resources"]

__all__ = ["jieba"]
