"""``sortbot models``: the object model database (eq. 5).

``sortbot models build [--models DIR]`` models every simulated object class from simulated
views (needs the ``sim`` extra); ``sortbot models add NAME FILE.pcd [--color C] [--shape S]
[--size M] [--models DIR]`` adds a model from a point cloud of one object (e.g. a real scan).
"""

from __future__ import annotations

import argparse
import unicodedata
from dataclasses import replace
from pathlib import Path
from typing import Any

from sortbot.cli.errors import CommandFailed
from sortbot.cli.outputs import check_output_folder, non_negative_int
from sortbot.datafile import MAX_DATA_BYTES, parse_json_object, read_bytes_capped
from sortbot.errors import missing_extra


def add_parser(subparsers: Any) -> None:
    p = subparsers.add_parser("models", help="build or extend the object model database")
    sub = p.add_subparsers(dest="models_command", metavar="ACTION")
    sub.required = True
    b = sub.add_parser("build", help="model every simulated object class")
    b.add_argument(
        "--models", type=Path, default=None, help="database folder (default: the shipped models)"
    )
    b.add_argument(
        "--views", type=non_negative_int, default=6, help="azimuths per object (default 6)"
    )
    b.add_argument("--only", default=None, help="comma-separated class names to (re)build")
    b.add_argument(
        "--missing", action="store_true", help="build only the models the database lacks"
    )
    a = sub.add_parser("add", help="add a model from a point cloud of one object")
    a.add_argument("name", help="the object's name (label), e.g. mug")
    a.add_argument("file", type=Path, help="PCD file of the object (camera frame)")
    a.add_argument("--color", default=None, help="its colour (default: measured)")
    a.add_argument("--shape", default="object", help="its shape word (default: object)")
    a.add_argument(
        "--models", type=Path, default=None, help="database folder (default: the shipped models)"
    )
    a.add_argument("--replace", action="store_true", help="replace a scan of the same name")


def run(args: argparse.Namespace) -> int:
    try:
        from sortbot.perception.errors import PerceptionError
    except ImportError as err:  # pragma: no cover
        raise missing_extra(err, "sortbot models", "perception") from None
    try:
        if args.models_command == "build":
            return _build(args)
        return _add(args)
    except PerceptionError as err:
        raise CommandFailed(str(err)) from None


def _build(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from sortbot.perception.models import (
        build_model,
        database_bytes,
        default_models_dir,
        indexed,
        model_stem,
        save_models,
    )

    try:
        from sortbot.perception.simviews import model_rests, model_specs, rests_viewed, sim_views

        specs = model_specs()
    except ImportError as err:
        raise missing_extra(err, "building models", "sim") from None
    if args.only:
        wanted = {w.strip() for w in args.only.split(",")}
        specs = [s for s in specs if s.label in wanted]
        if not specs:
            raise CommandFailed(f"no simulated class among {sorted(wanted)}")
    folder = args.models or default_models_dir()
    if args.missing:  # a spec's model file is named as build_model names it
        have = indexed(folder)
        specs = [
            s
            for s in specs
            if f"{model_stem(f'{s.label}-{round(s.size * 1000)}mm')}.npz" not in have
        ]
    for spec in tqdm(specs, desc="models", unit="model"):
        seen = list(sim_views(spec, azimuths=args.views))
        view_rests = [0] * len(seen)
        rests = model_rests(spec)
        for k, rest in enumerate(rests if rests_viewed(spec) else [], start=1):
            lying = list(sim_views(spec, azimuths=args.views, rest=rest))
            seen += lying
            view_rests += [k] * len(lying)
        model = build_model(
            spec.label,
            spec.shape,
            spec.size,
            spec.colors,
            seen,
            size_range=spec.size_range,
            rgb=spec.rgb,
            rests=[(r.rotation, r.height * spec.size) for r in rests],
            view_rests=view_rests,
        )
        save_models([replace(model, usual=spec.usual)], folder)
    print(f"{len(specs)} models in {folder} ({database_bytes(folder) / 1e6:.1f} MB)")
    return 0


def _add(args: argparse.Namespace) -> int:
    import numpy as np

    from sortbot.perception.color import ColorTable, cluster_color, median_color
    from sortbot.perception.models import build_model, default_models_dir, save_models
    from sortbot.perception.preprocess import pass_through
    from sortbot.sensor.errors import SensorError
    from sortbot.sensor.pcd import read_pcd

    name = model_name(args.name)
    folder = args.models or default_models_dir()
    check_output_folder(folder, "model database")
    try:
        cloud = read_pcd(args.file)
    except SensorError as err:
        raise CommandFailed(str(err)) from None
    if cloud.rgb is None:
        raise CommandFailed(f"{args.file}: the cloud has no colour (rgb/rgba field)")
    xyz = cloud.xyz.reshape(-1, 3).astype(np.float64)
    rgb = cloud.rgb.reshape(-1, 3)
    keep = pass_through(xyz, 2, 0.05, 10.0)
    if keep.sum() < 50:
        raise CommandFailed(f"{args.file}: only {int(keep.sum())} valid points, need at least 50")
    pts, col = xyz[keep], rgb[keep]
    centre = (pts.min(axis=0) + pts.max(axis=0)) / 2  # the object frame: its box centre
    to_obj = np.eye(4)
    to_obj[:3, 3] = -centre
    color = args.color or cluster_color(col, ColorTable.load())
    r, g, b = (int(v) for v in median_color(col))
    size = float(np.ptp(pts, axis=0).max())
    model = build_model(name, args.shape, size, (color,), [(pts, col, to_obj)], rgb=[(r, g, b)])
    model = replace(model, name=f"{name}-scan")
    _refuse_replacing(model, folder, args.replace)
    folder = save_models([model], folder)
    print(f"added {name} ({color}, {size:.3f} m, {len(model.keypoints)} descriptors) to {folder}")
    return 0


def model_name(raw: str) -> str:
    """The label a new model gets: a word or words, the way maps write names (contracts §1).

    >>> model_name("  Mug ")
    'mug'
    """
    name = " ".join(unicodedata.normalize("NFC", raw).split()).lower()
    if not name:
        raise CommandFailed("the model's name is empty: give the object's name, e.g. mug")
    if any(unicodedata.category(ch)[0] in "CZ" and ch != " " for ch in name) or "/" in name:
        raise CommandFailed(f"{raw!r}: a model's name is letters and digits, not control signs")
    if len(name) > 64:
        raise CommandFailed(f"{raw[:20]!r}...: a model's name is at most 64 characters")
    return name


def _refuse_replacing(model: Any, folder: Path, replace_ok: bool) -> None:
    """A model whose file another (or the same) name already uses is not silently replaced."""
    from sortbot.perception.models import INDEX

    index = folder / INDEX
    if not index.exists():
        return
    raw = parse_json_object(
        read_bytes_capped(index, MAX_DATA_BYTES, "model index", CommandFailed),
        str(index),
        "model index",
        CommandFailed,
    )
    entries = raw.get("models")
    for e in entries if isinstance(entries, list) else []:
        if isinstance(e, dict) and e.get("file") == f"{model.stem}.npz":
            if e.get("label") != model.label:
                raise CommandFailed(
                    f"{folder}: the model {e.get('label')!r} already uses {e['file']}; "
                    "choose a name that differs in more than punctuation"
                )
            if not replace_ok:
                raise CommandFailed(
                    f"{folder}: a scanned {model.label!r} is already there ({e['file']}): "
                    "--replace to replace it"
                )
