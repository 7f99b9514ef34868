"""An object's colour name from its own points (CSHOT's colour part is relative: it cannot).

The cluster's per-channel median colour, in the HSV cone (hue as angle, saturation x value as
radius, value as height: greys meet on the axis), against the prototypes of a data table
(``sortbot/data/perception/colors.json``); the nearest prototype names the colour.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from sortbot import data_dir
from sortbot.perception.arrays import median_rows
from sortbot.perception.errors import PerceptionError


def hsv_cone(rgb: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """(N, 3) points of the HSV cone for uint8 or [0, 1] colours (N, 3)."""
    c = np.asarray(rgb, dtype=np.float64).reshape(-1, 3)
    if c.max(initial=0.0) > 1.0:
        c = c / 255.0
    v = c.max(axis=1)
    mn = c.min(axis=1)
    chroma = v - mn
    safe = np.where(chroma > 0, chroma, 1.0)
    r, g, b = c[:, 0], c[:, 1], c[:, 2]
    h = np.where(
        v == r, ((g - b) / safe) % 6.0, np.where(v == g, (b - r) / safe + 2.0, (r - g) / safe + 4.0)
    )
    h = np.where(chroma > 0, h / 6.0, 0.0)
    ang = 2.0 * np.pi * h
    return np.stack((chroma * np.cos(ang), chroma * np.sin(ang), v), axis=1)


@dataclass(frozen=True, eq=False)
class ColorTable:
    names: tuple[str, ...]
    prototypes: npt.NDArray[np.float64]  # (M, 3) HSV-cone points
    owner: npt.NDArray[np.int64]  # (M,) index into names

    @classmethod
    def load(cls, path: Path | None = None) -> ColorTable:
        """The table in ``path`` (default: the package's), read once while the file is
        unchanged (``perceive`` asks for it every frame; its arrays are read-only)."""
        p = path or data_dir() / "perception" / "colors.json"
        try:
            stamp = p.stat().st_mtime_ns
        except FileNotFoundError:
            raise PerceptionError(f"{p}: colour table is missing") from None
        except OSError as err:
            raise PerceptionError(f"{p}: cannot read colour table ({err})") from None
        kept = _LOADED.get(p)
        if kept is None or kept[0] != stamp:
            kept = _LOADED[p] = (stamp, cls._read(p))
        return kept[1]

    @classmethod
    def _read(cls, p: Path) -> ColorTable:
        try:
            raw = json.loads(p.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise PerceptionError(f"{p}: colour table is missing") from None
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
            raise PerceptionError(f"{p}: cannot read colour table ({err})") from None
        names: list[str] = []
        protos: list[npt.NDArray[np.float64]] = []
        owner: list[int] = []
        for name, rgbs in raw.items():
            if name.startswith("_"):
                continue
            arr = np.asarray(rgbs, dtype=np.float64)
            if arr.ndim != 2 or arr.shape[1] != 3 or not ((arr >= 0) & (arr <= 255)).all():
                raise PerceptionError(f"{p}: colour {name!r} must be a list of [r, g, b] 0-255")
            owner += [len(names)] * len(arr)
            names.append(name)
            protos.append(hsv_cone(arr.clip(0, 255) / 255.0))
        if not names:
            raise PerceptionError(f"{p}: colour table is empty")
        prototypes, owners = np.vstack(protos), np.array(owner, dtype=np.int64)
        prototypes.setflags(write=False)
        owners.setflags(write=False)
        return cls(tuple(names), prototypes, owners)

    def name_of(self, rgb: npt.ArrayLike) -> str:
        """The colour name of one sRGB colour (uint8 triple)."""
        q = hsv_cone(np.asarray(rgb, dtype=np.float64).reshape(1, 3) / 255.0)
        d = np.linalg.norm(self.prototypes - q, axis=1)
        return self.names[int(self.owner[int(np.argmin(d))])]


#: Each colour table read (by path): its file's modification time and the table.
_LOADED: dict[Path, tuple[int, ColorTable]] = {}


def median_color(rgb: npt.ArrayLike) -> npt.NDArray[np.uint8]:
    """Per-channel median of a cluster's colours (robust to highlights and edge pixels)."""
    c = np.asarray(rgb)
    if c.ndim != 2 or c.shape[1] != 3 or len(c) == 0:
        raise PerceptionError(f"colours must be a non-empty (N, 3) array, got {c.shape}")
    out: npt.NDArray[np.uint8] = median_rows(c).round().astype(np.uint8)
    return out


def cluster_color(rgb: npt.ArrayLike, table: ColorTable) -> str:
    """Colour name of a cluster from its points' colours (N, 3) uint8.

    >>> cluster_color([[200, 30, 35], [190, 40, 30]], ColorTable.load())
    'red'
    """
    return table.name_of(median_color(rgb))
