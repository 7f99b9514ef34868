"""How numba runs here: where it keeps the compiled perception kernels, and how its worker
threads wait.

By default numba writes them next to the package sources (``__pycache__``). A user who does not
own the installation cannot write there; numba then tries its own per-user folder and, when that
is not writable either (no home, an unwritable working folder), raises on the first kernel. So
before any kernel module is imported the folder is chosen here: ``NUMBA_CACHE_DIR`` if the user
set it, else next to the sources when writable, else ``cache_dir()/numba`` (``~/.cache/sortbot``),
else a private folder in the system's temporary directory.

The kernels run their loops on all cores through OpenMP; between the ~50 short parallel loops
of a frame GNU OpenMP's workers spin by default, which on a machine whose cores are busy with
other work doubled the CPU time of a frame (460 ms instead of 240) and its wall time.
``OMP_WAIT_POLICY=passive`` (unless set) lets them sleep.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

from sortbot import cache_dir

ENV = "NUMBA_CACHE_DIR"


def _writable(folder: Path) -> bool:
    """Whether files can be created in ``folder`` (made if missing)."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            return True
    except OSError:
        return False


def configure(package_dir: Path | None = None) -> Path | None:
    """Choose the kernel cache folder (idempotent); returns it, or None for numba's default
    (next to the sources). Call before numba compiles or loads any kernel."""
    os.environ.setdefault("OMP_WAIT_POLICY", "passive")
    chosen = os.environ.get(ENV)
    if chosen:
        return Path(chosen)
    here = package_dir or Path(__file__).resolve().parent
    if _writable(here / "__pycache__"):
        return None
    uid = os.getuid() if hasattr(os, "getuid") else 0
    candidates = [cache_dir() / "numba", Path(tempfile.gettempdir()) / f"sortbot-numba-{uid}"]
    for folder in candidates:
        if _writable(folder):
            os.environ[ENV] = str(folder)
            config = sys.modules.get("numba.core.config")
            if config is not None:  # numba already imported: it read the variable before
                vars(config)["CACHE_DIR"] = str(folder)
            return folder
    return None
