"""``sortbot perceive FRAME.(npz|pcd) [--models DIR] [--frame robot|camera] --out MAP.xml
[--debug DIR]``: one frame to a semantic map (contracts §1, §4)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any


def add_parser(subparsers: Any) -> None:
    p = subparsers.add_parser("perceive", help="turn one camera frame into a semantic map")
    p.add_argument("frame", type=Path, help="an RGB-D frame (.npz) or an organized cloud (.pcd)")
    p.add_argument(
        "--models", type=Path, default=None, help="model database (default: the shipped models)"
    )
    p.add_argument(
        "--frame",
        dest="coords",
        choices=("robot", "camera"),
        default="robot",
        help="coordinates of the map (default robot, eq. 12)",
    )
    p.add_argument("--out", type=Path, required=True, help="the semantic map to write (XML)")
    p.add_argument("--debug", type=Path, default=None, help="folder for images of each stage")
    p.add_argument("--timings", action="store_true", help="print stage timings (ms)")


def _fail(message: str) -> int:
    print(f"sortbot perceive: {message}", file=sys.stderr)
    return 1


def run(args: argparse.Namespace) -> int:
    try:
        from sortbot.perception.errors import PerceptionError
        from sortbot.perception.models import load_models
        from sortbot.perception.pipeline import perceive
    except ImportError as err:  # pragma: no cover
        return _fail(f"needs the perception extra ({err.name} missing): pip install .[perception]")
    from sortbot.scene import SceneError, write_map
    from sortbot.sensor import SensorError, load_npz
    from sortbot.sensor.pcd import read_pcd

    path: Path = args.frame
    suffix = path.suffix.lower()
    if suffix not in (".npz", ".pcd"):
        return _fail(f"{path}: expected a .npz frame or a .pcd cloud")
    try:
        source = load_npz(path) if suffix == ".npz" else read_pcd(path)
    except SensorError as err:
        return _fail(str(err))
    if suffix == ".pcd" and args.coords == "robot":
        return _fail(
            f"{path}: a PCD file has no camera mount (eq. 12), so its objects cannot be "
            "put in the robot frame: use --frame camera"
        )
    try:
        models = load_models(args.models)
        result = perceive(source, models, frame=args.coords)
    except PerceptionError as err:
        return _fail(f"{path}: {err}")
    try:
        write_map(result.map, args.out)
    except (OSError, SceneError) as err:
        return _fail(f"{args.out}: cannot write the map ({err})")
    if args.debug is not None:
        from sortbot.perception.debug import write_debug_images

        write_debug_images(result, args.debug)
    if args.timings:
        print(" ".join(f"{k}={v:.1f}" for k, v in result.timings.items()))
    print(f"{len(result.map)} objects -> {args.out}")
    return 0
