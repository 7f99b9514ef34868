"""What the colour and size tests before eq. 6 read of every model, as arrays (a row a model):
a cluster is matched against all of them at once instead of model by model (~95 models, each
cluster of each frame). The numbers are :func:`~sortbot.perception.verify.color_match`'s and
:func:`~sortbot.perception.verify.size_outside`'s, the same operations in the same order."""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.models import ObjectModel


@dataclass(frozen=True, eq=False)
class ModelTable:
    models: tuple[ObjectModel, ...]
    lab: npt.NDArray[np.float64]  # (M, C, 3) each model's colours in CIELab, +inf after them
    plain: tuple[int, ...]  # the models without colour values (matched by name only)
    sphere: npt.NDArray[np.bool_]  # (M,) round models (sized by the sphere fit)
    scale: npt.NDArray[np.float64]  # (M,) size calibrations
    low: npt.NDArray[np.float64]  # (M,) the sizes each model's class comes in
    high: npt.NDArray[np.float64]

    def color_matches(
        self, cielab: tuple[float, float, float], name: str
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]:
        """Per model, the ΔE of its colour nearest ``cielab`` (a cluster's median colour) and
        which of its colours that is (the first of equals); a model without colour values
        matches by ``name`` only (ΔE 0 or infinite)."""
        cl, ca, cb = cielab
        lab = self.lab
        dl, da, db = lab[:, :, 0] - cl, lab[:, :, 1] - ca, lab[:, :, 2] - cb
        d = np.sqrt(dl * dl + da * da + db * db)
        k = np.argmin(d, axis=1)
        de = d[np.arange(len(d)), k]
        for i in self.plain:
            colors = self.models[i].colors
            de[i] = 0.0 if (not colors or name in colors) else np.inf
        return de, k

    def size_outside(
        self, size: npt.NDArray[np.float64], partial: bool = False
    ) -> npt.NDArray[np.float64]:
        """Per model, :func:`~sortbot.perception.verify.size_outside` of its measured size."""
        low = np.zeros_like(size) if partial else self.low - size
        out: npt.NDArray[np.float64] = (
            100.0 * np.maximum(np.maximum(0.0, low), size - self.high) / size
        )
        return out


_TABLES: dict[int, tuple[Sequence[ObjectModel], ModelTable]] = {}
_LOCK = threading.Lock()


def model_table(models: Sequence[ObjectModel]) -> ModelTable:
    """The table of a model database, made once per database object (the frames of a process
    share one)."""
    kept = _TABLES.get(id(models))
    if kept is not None and kept[0] is models:
        return kept[1]
    with _LOCK:
        table = _table(tuple(models))
        if len(_TABLES) > 8:  # a process that loads databases again and again
            _TABLES.clear()
        _TABLES[id(models)] = (models, table)
    return table


def _table(models: tuple[ObjectModel, ...]) -> ModelTable:
    width = max((len(m.lab_values) for m in models if m.rgb), default=1)
    lab = np.full((len(models), width, 3), np.inf)
    for i, m in enumerate(models):
        for j, values in enumerate(m.lab_values if m.rgb else ()):
            lab[i, j] = values
    lab.setflags(write=False)
    return ModelTable(
        models,
        lab,
        tuple(i for i, m in enumerate(models) if not m.rgb),
        np.array([m.shape == "sphere" for m in models]),
        np.array([m.size_scale for m in models], dtype=np.float64),
        np.array([m.class_sizes[0] for m in models], dtype=np.float64),
        np.array([m.class_sizes[1] for m in models], dtype=np.float64),
    )
