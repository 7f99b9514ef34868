"""The model database as a fresh process needs it, kept uncompressed in the kernel cache folder.

Loading the database decompresses 42 ``.npz`` files (~54 MB of descriptors), and the first
frame then computes, for each model its clusters may be, eq. 7's statistics (~5 ms a model),
the descriptors in float32 and the ICP search grid (2-8 ms each, and its cells' lists of
nearest-point candidates ~50 ms): ~0.5 s of a first frame. So :func:`store` writes each of
those arrays, for all models, into one ``.npy`` per kind (float32 descriptors, float64 points,
the statistics, the grid's arrays and its cells' lists) and :func:`load` maps them
(copy-on-write: writable, read from disk only where touched). The folder is named by a digest of
the database (its index and each file's size and modification time), so an edited or rebuilt
database is loaded afresh, and its cache written again. What is stored is what the models
compute themselves: the maps are the same either way.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from sortbot.perception.grid import Grid
from sortbot.perception.matching import SetStats

FORMAT = 4  # 4: the grids' lists reach grid.LISTED_GAP = 7 cells (3: 2)
#: Per model: each an array whose first axis is concatenated over the models.
KINDS = (
    "keypoints",
    "descriptors",
    "frames",
    "cloud",
    "centroid",
    "std",
    "grid_origin",
    "grid_dims",
    "grid_order",
    "grid_starts",
    "grid_gaps",
    "grid_heads",
    "grid_rows",
    "norms2",
    "support",
)
Arrays = dict[str, npt.NDArray[Any]]


def folder(root: Path, index_file: Path) -> Path:
    """The cache folder of the database in ``root`` as its files are now."""
    from sortbot.perception.kernels import kernel_folder

    h = hashlib.sha256(f"{FORMAT} {root.resolve()}".encode())
    h.update(index_file.read_bytes())
    for p in sorted(root.glob("*.npz")):
        st = p.stat()
        h.update(f"{p.name} {st.st_size} {st.st_mtime_ns}".encode())
    return kernel_folder() / f"models-{h.hexdigest()[:16]}"


def load(where: Path) -> dict[str, tuple[Arrays, float, int]] | None:
    """Each model file's arrays, grid cell and descriptor count, or None (not cached)."""
    try:
        layout = json.loads((where / "layout.json").read_text(encoding="utf-8"))
        maps = {k: np.load(where / f"{k}.npy", mmap_mode="c") for k in KINDS}
    except (OSError, ValueError):
        return None
    out = {}
    for file, entry in layout["models"].items():
        arrays = {k: np.asarray(maps[k][a:b]) for k, (a, b) in entry["spans"].items()}
        out[file] = (arrays, float(entry["cell"]), int(entry["count"]))
    return out


def arrays_of(model: Any) -> tuple[Arrays, float, int]:
    """What :func:`store` keeps of a model (computing its statistics and grid)."""
    stats: SetStats = model.stats()
    grid: Grid = model.grid
    arrays = {
        "keypoints": model.keypoints,
        "descriptors": model.descriptors32,
        "frames": model.frames,
        "cloud": model.cloud,
        "centroid": stats.centroid[None],
        "std": stats.std[None],
        "grid_origin": grid.origin[None],
        "grid_dims": grid.dims[None],
        "grid_order": grid.order,
        "grid_starts": grid.starts,
        "grid_gaps": grid.gaps,
        "grid_heads": grid.listed[0],
        "grid_rows": grid.listed[1],
        "norms2": model.norms2,
        "support": model.support,
    }
    return arrays, grid.cell, stats.count


def store(where: Path, models: Sequence[tuple[str, Any]], root: Path) -> bool:
    """Write the cache of the ``(file, model)`` pairs of the database in ``root`` to ``where``
    (atomically: a folder renamed into place), and remove that database's older caches; False
    when it cannot be written (a read-only cache folder: loading works without it)."""
    if where.exists():
        return True
    try:
        where.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=".models-", dir=where.parent))
    except OSError:
        return False
    try:
        parts: dict[str, list[npt.NDArray[Any]]] = {k: [] for k in KINDS}
        starts = dict.fromkeys(KINDS, 0)
        layout: dict[str, Any] = {"format": FORMAT, "root": str(root.resolve()), "models": {}}
        for file, model in models:
            arrays, cell, count = arrays_of(model)
            spans = {}
            for k in KINDS:
                a = np.ascontiguousarray(arrays[k])
                parts[k].append(a)
                spans[k] = (starts[k], starts[k] + len(a))
                starts[k] += len(a)
            layout["models"][file] = {"spans": spans, "cell": cell, "count": count}
        for k in KINDS:
            np.save(tmp / f"{k}.npy", np.concatenate(parts[k]))
        (tmp / "layout.json").write_text(json.dumps(layout), encoding="utf-8")
        os.rename(tmp, where)
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
        return where.exists()  # another process may have put it there first
    for old in where.parent.glob("models-*"):
        if old != where and _root_of(old) == str(root.resolve()):
            shutil.rmtree(old, ignore_errors=True)
    return True


def _root_of(cache: Path) -> str | None:
    try:
        root = json.loads((cache / "layout.json").read_text(encoding="utf-8")).get("root")
    except (OSError, ValueError, AttributeError):
        return None
    return str(root) if root is not None else None
