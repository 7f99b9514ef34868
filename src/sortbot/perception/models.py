"""The object model database of eq. 5: ``C_n = {(x_i, y_i, z_i, f_i), label, size, color}``.

One model per object class and size band: keypoints in the object's own frame (origin at its
reference point, the bounding-box centre, as the semantic map's x y z), their CSHOT descriptors
(float16 on disk) and frames, the registered model cloud (for verification), label, shape,
nominal size and the colours the class comes in. On disk: ``<dir>/index.json`` plus one
compressed ``.npz`` per model.
"""

from __future__ import annotations

import functools
import json
import os
import re
import unicodedata
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from sortbot import data_dir
from sortbot.perception import modelcache
from sortbot.perception.arrays import Points, as_colors, as_points
from sortbot.perception.errors import PerceptionError, given
from sortbot.perception.features import FeatureParams, describe
from sortbot.perception.grid import Grid
from sortbot.perception.matching import SetStats, set_stats, squared_norms, support
from sortbot.perception.normals import estimate_normals
from sortbot.perception.pose import model_grid
from sortbot.perception.preprocess import voxel_grid
from sortbot.perception.shot import DESCRIPTOR_LEN, rgb_to_lab

INDEX = "index.json"
FORMAT = 1


@dataclass(frozen=True, eq=False)
class ModelRest:
    """One way the object rests on a table: ``rotation`` takes the object frame to the table's
    (z up, x along the rested footprint's long side), ``origin`` is where the object's origin
    then is (x y from the footprint's centre, z above the table) and ``height`` the measured
    height above the table, both at the model's size (m)."""

    rotation: npt.NDArray[np.float64]
    origin: tuple[float, float, float]
    height: float

    @property
    def up(self) -> npt.NDArray[np.float64]:
        """The table's normal (up) in the object frame."""
        out: npt.NDArray[np.float64] = self.rotation[2]
        return out


#: The upright rest of a model without others (a scan): as it stands in its own frame.
UPRIGHT = np.eye(3)


@dataclass(frozen=True, eq=False)
class ObjectModel:
    label: str
    shape: str
    size: float
    colors: tuple[str, ...]
    keypoints: Points  # (K, 3) object frame
    #: (K, 1344), as stored: the database's float16 stays so until a cluster may be this model
    descriptors: npt.NDArray[np.floating[Any]]
    frames: npt.NDArray[np.float32]  # (K, 9)
    cloud: Points  # (M, 3) registered model cloud, object frame
    name: str = ""  # file stem; defaults to label + size
    #: Calibration of the cluster measurements (geometry.py) on this model's own views:
    #: true size / measured size, and true centre height - measured (m, along the table normal).
    size_scale: float = 1.0
    height_offset: float = 0.0
    #: The sizes instances of this model come in (m); (0, 0) means "about ``size``".
    size_range: tuple[float, float] = (0.0, 0.0)
    #: The sRGB of each of ``colors`` (eq. 5's colour, absolute: CSHOT's is relative), or ().
    rgb: tuple[tuple[int, int, int], ...] = ()
    #: Its measured height above the table at ``size`` (m; 0: unknown, e.g. a scan).
    height: float = 0.0
    #: The ways it rests on a table besides upright (a pear on its side): what pose
    #: hypotheses cover beside the upright footprint's.
    rests: tuple[ModelRest, ...] = ()

    #: The sizes its class comes in, every model of the label together (m): a class's
    #: models are built at its size bands, but a tomato between them is a tomato all the
    #: same; (0, 0): this model's own ``sizes``.
    class_range: tuple[float, float] = (0.0, 0.0)
    #: Whether its band is one of the sizes its class usually comes in (the bands random
    #: scenes draw from), or one beyond them that it is supported at too (a 6.5 cm cup).
    usual: bool = True
    #: The sizes its class usually comes in, its usual models' bands together (m; none: as
    #: ``class_sizes``): a size beyond them is believed when no other class explains the
    #: cluster as well at a size it usually comes in (verify.unusual).
    usual_bands: tuple[tuple[float, float], ...] = ()

    @property
    def sizes(self) -> tuple[float, float]:
        """The size band an instance may have (nominal +-15% when none was given)."""
        lo, hi = self.size_range
        return (lo, hi) if hi > 0 else (0.85 * self.size, 1.15 * self.size)

    @property
    def usual_sizes(self) -> tuple[tuple[float, float], ...]:
        """The sizes an instance of its class usually has (``usual_bands``), or
        ``class_sizes``."""
        return self.usual_bands or (self.class_sizes,)

    @property
    def class_sizes(self) -> tuple[float, float]:
        """The sizes an instance of its class may have: from its smallest model's band to
        its largest's (``class_range``), or this model's band."""
        lo, hi = self.class_range
        return (lo, hi) if hi > 0 else self.sizes

    def __post_init__(self) -> None:
        k = len(self.keypoints)
        if self.descriptors.shape != (k, DESCRIPTOR_LEN) or self.frames.shape != (k, 9):
            raise PerceptionError(f"model {self.label}: keypoints/descriptors/frames disagree")
        if k == 0:
            raise PerceptionError(f"model {self.label}: no descriptors")
        if not self.size > 0:
            raise PerceptionError(f"model {self.label}: size must be positive")
        if self.rgb and len(self.rgb) != len(self.colors):
            raise PerceptionError(f"model {self.label}: one rgb per colour name is needed")

    @property
    def stem(self) -> str:
        return model_stem(self.name or f"{self.label}-{round(self.size * 1000)}mm")

    @functools.cached_property
    def descriptors32(self) -> npt.NDArray[np.float32]:
        """``descriptors`` in float32 (descriptor correspondences), converted once."""
        return np.asarray(self.descriptors, dtype=np.float32)

    @functools.cached_property
    def norms2(self) -> npt.NDArray[np.float32]:
        """Each of ``descriptors32``'s squared norms (descriptor correspondences), once."""
        return squared_norms(self.descriptors32)

    @functools.cached_property
    def support(self) -> npt.NDArray[np.int64]:
        """The descriptor dimensions some of the model's descriptors use (matching.support)."""
        return support(self.descriptors32)

    @functools.cached_property
    def supported(self) -> npt.NDArray[np.float32]:
        """``descriptors32`` on its ``support`` only: what correspondences compare, once."""
        return np.ascontiguousarray(self.descriptors32[:, self.support])

    @functools.cached_property
    def _stats(self) -> SetStats:
        return set_stats(self.descriptors)

    def stats(self) -> SetStats:
        """Eq. 7's centroid and deviations of the model's descriptor set (computed once)."""
        return self._stats

    @functools.cached_property
    def width(self) -> float:
        """The footprint's narrower side (m): the model cloud's smaller extent across z (up)."""
        return float(np.ptp(self.cloud[:, :2], axis=0).min()) if len(self.cloud) else self.size

    def rest_of(self, rotation: npt.ArrayLike, normal: npt.ArrayLike) -> ModelRest | None:
        """The rest (of ``rests``) nearest a pose ``rotation`` (object to cloud frame) on a
        table of ``normal``, or None when upright is nearer."""
        up = np.asarray(rotation, dtype=np.float64).T @ np.asarray(normal, dtype=np.float64)
        best, cos = None, float(up[2])  # upright: the table's normal along the object's z
        for r in self.rests:
            c = float(up @ r.up)
            if c > cos:
                best, cos = r, c
        return best

    @functools.cached_property
    def half_footprint(self) -> tuple[float, float]:
        """Half the cloud's extent along x and y about its origin (the largest |x|, |y|):
        the outline within which a container holds what lies in it, computed once."""
        if not len(self.cloud):
            return (0.0, 0.0)
        hx, hy = np.abs(self.cloud[:, :2]).max(axis=0)
        return (float(hx), float(hy))

    @functools.cached_property
    def grid(self) -> Grid:
        """The neighbour-search grid of ``cloud`` (ICP and residuals), built once."""
        return model_grid(self.cloud)

    @functools.cached_property
    def lab_values(self) -> tuple[tuple[float, float, float], ...]:
        """``lab`` as plain numbers, one (L, a, b) per colour."""
        return tuple((float(r[0]), float(r[1]), float(r[2])) for r in self.lab)

    @functools.cached_property
    def lab(self) -> npt.NDArray[np.float64]:
        """CIELab of ``rgb`` (L 0-100, a and b about -120-120)."""
        if not self.rgb:
            return np.zeros((0, 3))
        n = rgb_to_lab(np.array(self.rgb, dtype=np.uint8)).astype(np.float64)
        out: npt.NDArray[np.float64] = n * np.array([100.0, 120.0, 120.0])
        return out


def model_stem(name: str) -> str:
    """The file stem of a model named ``name`` (a simulated one's: label-size in mm).

    >>> model_stem("苹果 big-90mm")
    '苹果_big-90mm'
    """
    # Letters of any script stay (苹果 and 梨 are two files, not one "_"); the rest is "_".
    return re.sub(r"[^\w.-]+", "_", unicodedata.normalize("NFC", name)).lstrip(".") or "_"


#: A table in an object's frame: its unit normal and the origin's height above it (m).
Table = tuple[npt.NDArray[np.float64], float]
#: One view of an object: points (camera frame), colours, camera -> object 4x4, and where
#: known the table under it.
View = (
    tuple[Points, npt.NDArray[np.uint8], npt.NDArray[np.float64]]
    | tuple[Points, npt.NDArray[np.uint8], npt.NDArray[np.float64], Table]
)


def build_model(
    label: str,
    shape: str,
    size: float,
    colors: Sequence[str],
    views: Sequence[View],
    params: FeatureParams | None = None,
    max_descriptors: int = 400,
    seed: int = 0,
    size_range: tuple[float, float] = (0.0, 0.0),
    rgb: Sequence[tuple[int, int, int]] = (),
    rests: Sequence[tuple[npt.NDArray[np.float64], float]] = (),
    view_rests: Sequence[int] = (),
) -> ObjectModel:
    """A model from views of one object: each ``(points_camera, colors, camera_to_object)``,
    or with a fourth, ``table``.

    Descriptors are computed per view (as the robot will see the object: one side at a time);
    keypoints and clouds are moved into the object frame by the 4x4 ``camera_to_object`` (the
    views' registration) and merged. ``rests``: the other ways it rests on a table, each the
    rotation object -> table (z up) and its origin's height above the table (m); the view
    ``view_rests[i]`` says which of them view i shows (0: upright, k: ``rests[k - 1]``). The
    calibration is measured on the upright views. A view's ``table``, where known (a
    simulator's views), is the table under the object in the object frame (its normal and the
    origin's height above it): the view is measured against it, else against the lowest
    upright view point and its rest's given height.
    """
    params = (params or FeatureParams()).for_size(size)
    kps, descs, frames, clouds = [], [], [], []
    kept_rests: list[int] = []
    kept_tables: list[Table | None] = []
    for v, (pts, col, to_obj, *table) in enumerate(views):
        p = as_points(pts)
        c = as_colors(col, len(p))
        vp, vc = voxel_grid(p, c, params.resolution)
        vc = given(vc, "the colours of a view's downsampled points")
        if len(vp) < 20:
            continue
        f = describe(vp, vc, params, estimate_normals(vp, params.normal_radius))
        rot, tr = to_obj[:3, :3], to_obj[:3, 3]
        kps.append(f.points[f.keypoints] @ rot.T + tr)
        descs.append(f.descriptors)
        frames.append((f.frames @ rot.T).reshape(-1, 9))  # axes (rows) into the object frame
        clouds.append(vp @ rot.T + tr)
        kept_rests.append(view_rests[v] if view_rests else 0)
        kept_tables.append(table[0] if table else None)
    if not descs:
        raise PerceptionError(f"model {label}: no usable view")
    kp = np.vstack(kps)
    de = np.vstack(descs)
    fr = np.vstack(frames)
    limit = max_descriptors * len(set(kept_rests))  # as many per rest viewed as upright
    if len(kp) > limit:
        pick = np.sort(np.random.default_rng(seed).choice(len(kp), limit, replace=False))
        kp, de, fr = kp[pick], de[pick], fr[pick]
    # the verification cloud: ~40 voxels across the object is plenty (keeps the database small)
    cell = max(params.resolution, size / 40)
    cloud, _ = voxel_grid(np.vstack(clouds), None, cell)
    if size < params.large:  # a container's 9 mm voxels average its noise already
        cloud = smooth_cloud(cloud, SMOOTHING * cell)
    up_k = [i for i, r in enumerate(kept_rests) if r == 0] or list(range(len(clouds)))
    bottom = float(np.vstack([clouds[i] for i in up_k])[:, 2].min())  # no table given: this
    sizes, centres, tops = np.array(
        [_measure(clouds[i], shape, bottom, kept_tables[i]) for i in up_k]
    ).T
    model_rests = []
    for k, (rotation, origin_height) in enumerate(rests, start=1):
        shown = [i for i, r in enumerate(kept_rests) if r == k]
        model_rests.append(
            _rest(
                cloud,
                [(clouds[i], kept_tables[i]) for i in shown],
                np.asarray(rotation),
                origin_height,
                shape,
            )
        )
    return ObjectModel(
        label,
        shape,
        float(size),
        tuple(colors),
        kp,
        de.astype(np.float32),
        fr.astype(np.float32),
        cloud,
        size_scale=float(size / np.median(sizes)),
        height_offset=float(-np.median(centres)),
        size_range=size_range,
        rgb=tuple(rgb),
        height=float(np.median(tops)),
        rests=tuple(model_rests),
    )


#: The radius of :func:`smooth_cloud` on a model cloud, in its voxels (not on a container's:
#: its voxels are 9 mm, and a plane 27 mm across merged a basket's thin wall with its rim, its
#: centre then 2-3 mm off).
SMOOTHING = 3.0


def smooth_cloud(cloud: npt.ArrayLike, radius: float) -> Points:
    """Each point moved onto the plane fitted to its neighbours within ``radius`` (weights
    1 - (d / radius)^2; first-order moving least squares, PCL's ``MovingLeastSquares``
    without the polynomial): the union of a model's views is a shell as thick as their depth
    noise (a 45 mm cube's faces 7 mm thick, 5th-95th percentile; 2.2 mm after), which posed
    models the camera saw through at their outline and fitted touching objects worse (a long
    banana in a crowded group). A point with fewer than 6 neighbours stays."""
    from scipy.spatial import cKDTree  # building models only: a frame never needs scipy

    pts = np.asarray(cloud, dtype=np.float64)
    out = pts.copy()
    for i, near in enumerate(cKDTree(pts).query_ball_point(pts, radius)):
        if len(near) < 6:
            continue
        q = pts[near]
        w = 1.0 - (np.linalg.norm(q - pts[i], axis=1) / radius) ** 2
        c = (w[:, None] * q).sum(axis=0) / w.sum()
        d = q - c
        normal = np.linalg.eigh((w[:, None] * d).T @ d)[1][:, 0]
        out[i] = pts[i] - float((pts[i] - c) @ normal) * normal
    return out


def _rest(
    cloud: Points,
    shown: Sequence[tuple[Points, Table | None]],
    rotation: npt.NDArray[np.float64],
    origin_height: float,
    shape: str,
) -> ModelRest:
    """A rest of the model: its rotation turned so the rested footprint's long side is x,
    where the origin then is, and the height measured on the views that show it (none: on
    the model cloud itself)."""
    flat = cloud @ rotation.T
    xy = flat[:, :2] - flat[:, :2].mean(axis=0)
    major = np.linalg.eigh(xy.T @ xy)[1][:, 1]
    a = -float(np.arctan2(major[1], major[0]))
    turn = np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])
    rot = turn @ rotation
    flat = cloud @ rot.T
    mid = (flat[:, :2].max(axis=0) + flat[:, :2].min(axis=0)) / 2
    up = rot[2]
    # no view shows it: the whole model cloud, put down so, as one view from everywhere
    views = shown or [(cloud, None)]
    tops = [_measure(c, shape, 0.0, table or (up, origin_height))[2] for c, table in views]
    return ModelRest(rot, (-float(mid[0]), -float(mid[1]), origin_height), float(np.median(tops)))


def _measure(
    points_obj: Points,
    shape: str,
    bottom: float,
    table: tuple[npt.NDArray[np.float64], float] | None = None,
) -> tuple[float, float, float]:
    """The pipeline's size, centre-height and height-above-table estimates on one view in the
    object frame (the table is the plane ``z = bottom`` under it, or ``table``: its normal in
    the object frame and the origin's height above it)."""
    from sortbot.perception.geometry import extent_on_table, sphere_extent
    from sortbot.perception.plane import Plane

    up, over = table if table is not None else (np.array([0.0, 0.0, 1.0]), -bottom)
    plane = Plane((float(up[0]), float(up[1]), float(up[2])), over)
    above = points_obj[plane.heights(points_obj) > 0.008]  # as the pipeline cuts the table
    if len(above) < 10:
        above = points_obj
    ext = sphere_extent(above, plane) if shape == "sphere" else extent_on_table(above, plane)
    return ext.size, ext.center[2], ext.height


def save_models(models: Sequence[ObjectModel], folder: str | os.PathLike[str]) -> Path:
    """Write models (npz each) and the index; models already in the index are kept."""
    root = Path(folder)
    root.mkdir(parents=True, exist_ok=True)
    index: dict[str, Any] = {"format": FORMAT, "models": []}
    if (root / INDEX).exists():
        index = _read_index(root)
    entries = {e["file"]: e for e in index["models"]}
    for m in models:
        file = f"{m.stem}.npz"
        tmp = root / f".{file}.tmp.npz"
        np.savez_compressed(
            tmp,
            keypoints=m.keypoints.astype(np.float32),
            descriptors=m.descriptors.astype(np.float16),
            frames=m.frames.astype(np.float16),
            cloud=m.cloud.astype(np.float32),
        )
        os.replace(tmp, root / file)
        entries[file] = {
            "file": file,
            "label": m.label,
            "shape": m.shape,
            "size": round(m.size, 4),
            "colors": list(m.colors),
            "keypoints": len(m.keypoints),
            "size_scale": round(m.size_scale, 5),
            "height_offset": round(m.height_offset, 5),
            "size_range": [round(v, 4) for v in m.size_range],
            "rgb": [list(c) for c in m.rgb],
            "height": round(m.height, 4),
            "usual": m.usual,
            "rests": [
                {
                    "rotation": [round(float(v), 6) for v in r.rotation.ravel()],
                    "origin": [round(v, 5) for v in r.origin],
                    "height": round(r.height, 5),
                }
                for r in m.rests
            ],
        }
    index["models"] = sorted(entries.values(), key=lambda e: e["file"])
    tmp = root / f".{INDEX}.tmp"
    tmp.write_text(json.dumps(index, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    os.replace(tmp, root / INDEX)
    return root


def indexed(folder: str | os.PathLike[str]) -> set[str]:
    """The model files a database folder's index lists (none: no database there yet)."""
    root = Path(folder)
    if not (root / INDEX).exists():
        return set()
    return {str(e.get("file")) for e in _read_index(root)["models"] if isinstance(e, dict)}


def _read_index(root: Path) -> dict[str, Any]:
    p = root / INDEX
    try:
        raw = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise PerceptionError(
            f"{root}: no model database here (no {INDEX}); build one with 'sortbot models build'"
        ) from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise PerceptionError(f"{p}: cannot read the model index ({err})") from None
    if not isinstance(raw, dict) or not isinstance(raw.get("models"), list):
        raise PerceptionError(f"{p}: model index must be an object with a 'models' list")
    return raw


def load_models(folder: str | os.PathLike[str] | None = None) -> tuple[ObjectModel, ...]:
    """All models of a database folder (default ``sortbot/data/models``), from the cache of
    the database as loaded (:mod:`~sortbot.perception.modelcache`) when there is one; else
    from its files, then that cache is written for the next process."""
    root = Path(folder) if folder is not None else default_models_dir()
    index = _read_index(root)
    cache = _cache_folder(root)
    cached = modelcache.load(cache) if cache is not None else None
    out = []
    files = []
    ranges = class_ranges(index["models"])
    usual = usual_bands(index["models"])
    entry: Any
    for entry in index["models"]:
        e: dict[str, Any] = entry
        if not isinstance(e, dict):
            raise PerceptionError(f"{root / INDEX}: a model entry is not an object")
        try:
            file = str(e["file"])
            derived = cached.get(file) if cached is not None else None
            if derived is not None:
                arrays = derived[0]
            else:
                with np.load(root / file, allow_pickle=False) as z:
                    arrays = {
                        k: np.asarray(z[k]) for k in ("keypoints", "descriptors", "frames", "cloud")
                    }
            model = ObjectModel(
                label=str(e["label"]),
                shape=str(e["shape"]),
                size=float(e["size"]),
                colors=tuple(str(c) for c in e.get("colors", [])),
                keypoints=arrays["keypoints"].astype(np.float64, copy=False),
                descriptors=arrays[
                    "descriptors"
                ],  # float16 (float32 cached): converted when needed
                frames=arrays["frames"].astype(np.float32, copy=False),
                cloud=arrays["cloud"].astype(np.float64, copy=False),
                name=Path(file).stem,
                size_scale=float(e.get("size_scale", 1.0)),
                height_offset=float(e.get("height_offset", 0.0)),
                size_range=_pair(e.get("size_range", (0.0, 0.0))),
                rgb=tuple(_rgb(c) for c in e.get("rgb", [])),
                height=float(e.get("height", 0.0)),
                rests=tuple(_model_rest(r) for r in e.get("rests", [])),
                class_range=ranges.get(str(e["label"]), (0.0, 0.0)),
                usual=_usual(e),
                usual_bands=usual.get(str(e["label"]), ()),
            )
        except KeyError as err:
            raise PerceptionError(f"{root}: model entry or file lacks {err}") from None
        except (OSError, ValueError, zipfile.BadZipFile, EOFError) as err:
            raise PerceptionError(f"{root}: cannot read model {e.get('file')!r} ({err})") from None
        if derived is not None:
            _derived(model, *derived)
        out.append(model)
        files.append(file)
    if not out:
        raise PerceptionError(f"{root}: the model database is empty")
    if cache is not None and cached is None:
        modelcache.store(cache, list(zip(files, out, strict=True)), root)
    return tuple(out)


#: Models this large are containers (``FeatureParams.large``): a basket's walls keep their
#: height whatever its size, so between its bands it is not itself scaled (a 0.273 basket
#: lies in a bin's sizes and only the bands, interleaved, tell them apart).
CONTAINER_SIZE = 0.22


def class_ranges(entries: Any) -> dict[str, tuple[float, float]]:
    """Each label's sizes over the index ``entries`` that give a band: the smallest band's
    low end to the largest band's high end; left out: labels without bands and containers
    (``CONTAINER_SIZE``), whose shape does not scale with their size as a fruit's does."""
    out: dict[str, tuple[float, float]] = {}
    for e in entries if isinstance(entries, list) else []:
        try:
            label = str(e["label"])
            lo, hi = _pair(e.get("size_range", (0.0, 0.0)))
            size = float(e["size"])
        except (KeyError, TypeError, ValueError, AttributeError):
            continue  # the model loop says what is wrong with the entry
        if hi <= 0 or size >= CONTAINER_SIZE:
            continue
        a, b = out.get(label, (lo, hi))
        out[label] = (min(a, lo), max(b, hi))
    return out


def usual_bands(entries: Any) -> dict[str, tuple[tuple[float, float], ...]]:
    """Each label's usual sizes over the index ``entries`` (``class_ranges``' entries, of
    those not marked unusual): their bands, a gap between two no wider than ``bands.MAX_GAP``
    (one that got no band of its own) joined into one.

    >>> usual_bands([{"label": "ball", "size": 0.06, "size_range": [0.055, 0.065]},
    ...     {"label": "ball", "size": 0.1, "size_range": [0.095, 0.105]},
    ...     {"label": "ball", "size": 0.08, "size_range": [0.065, 0.095], "usual": False},
    ...     {"label": "apple", "size": 0.064, "size_range": [0.06, 0.068]},
    ...     {"label": "apple", "size": 0.09, "size_range": [0.085, 0.095]}])
    {'ball': ((0.055, 0.065), (0.095, 0.105)), 'apple': ((0.06, 0.095),)}
    """
    from sortbot.perception.bands import MAX_GAP

    bands: dict[str, list[tuple[float, float]]] = {}
    for e in entries if isinstance(entries, list) else []:
        if not _usual(e):
            continue
        for label, band in class_ranges([e]).items():
            bands.setdefault(label, []).append(band)
    out = {}
    for label, found in bands.items():
        joined: list[tuple[float, float]] = []
        for lo, hi in sorted(found):
            if joined and lo <= MAX_GAP * joined[-1][1]:
                joined[-1] = (joined[-1][0], max(hi, joined[-1][1]))
            else:
                joined.append((lo, hi))
        out[label] = tuple(joined)
    return out


def _usual(entry: Any) -> bool:
    """Whether an index entry's band is a usual size of its class (unsaid: it is)."""
    return not isinstance(entry, dict) or entry.get("usual", True) is not False


#: A database smaller than this (a test's, a few scans) loads fast enough uncached.
CACHE_FROM_BYTES = 1_000_000


def _cache_folder(root: Path) -> Path | None:
    try:
        if database_bytes(root) < CACHE_FROM_BYTES:
            return None
        return modelcache.folder(root, root / INDEX)
    except OSError:
        return None


def _derived(model: ObjectModel, arrays: dict[str, Any], cell: float, count: int) -> None:
    """Give a model loaded from the cache the derived data it would compute on first use (its
    cached properties): eq. 7's statistics, float32 descriptors, the search grid with its gaps and cells' lists,
    the descriptors' squared norms and support."""
    space = vars(model)  # a cached_property's value lives here (the dataclass is frozen)
    space["_stats"] = SetStats(arrays["centroid"][0], arrays["std"][0], count)
    space["descriptors32"] = np.asarray(model.descriptors, dtype=np.float32)
    grid = Grid(
        model.cloud,
        arrays["grid_origin"][0],
        cell,
        arrays["grid_dims"][0],
        arrays["grid_order"],
        arrays["grid_starts"],
    )
    vars(grid)["gaps"] = arrays["grid_gaps"]  # its cached properties, as computed
    vars(grid)["listed"] = (arrays["grid_heads"], arrays["grid_rows"])
    space["grid"] = grid
    space["norms2"] = arrays["norms2"]
    space["support"] = arrays["support"]


def _model_rest(entry: Any) -> ModelRest:
    rotation = np.array([float(v) for v in entry["rotation"]], dtype=np.float64).reshape(3, 3)
    if not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-4):
        raise ValueError("a rest's rotation is not a rotation")
    ox, oy, oz = (float(v) for v in entry["origin"])
    return ModelRest(rotation, (ox, oy, oz), float(entry["height"]))


def _pair(value: Any) -> tuple[float, float]:
    lo, hi = (float(v) for v in value)
    return (lo, hi)


def _rgb(value: Any) -> tuple[int, int, int]:
    r, g, b = (int(v) for v in value)
    if not all(0 <= v <= 255 for v in (r, g, b)):
        raise ValueError(f"rgb {value} is not 0-255")
    return (r, g, b)


def default_models_dir() -> Path:
    return data_dir() / "models"


def database_bytes(folder: str | os.PathLike[str]) -> int:
    """Size of a model database on disk."""
    return sum(p.stat().st_size for p in Path(folder).iterdir() if p.is_file())
