"""``sortbot perceive FRAME.(npz|pcd) [--models DIR] [--frame robot|camera] --out MAP.xml
[--debug DIR]``: one frame to a semantic map (contracts §1, §4)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from sortbot.cli.errors import CommandFailed, ExitCode, one_line
from sortbot.cli.outputs import check_output_file, check_output_folder
from sortbot.errors import missing_extra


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


def run(args: argparse.Namespace) -> int:
    check_output_file(args.out, "map")
    if args.debug is not None:
        check_output_folder(args.debug, "debug image folder")
    try:
        from sortbot.perception.errors import PerceptionError
        from sortbot.perception.models import load_models
        from sortbot.perception.pipeline import perceive
        from sortbot.perception.warmup import announced
    except ImportError as err:  # pragma: no cover
        raise missing_extra(err, "sortbot perceive", "perception") from None
    from sortbot.scene import SceneError, write_map
    from sortbot.sensor import SensorError, load_npz
    from sortbot.sensor.pcd import read_pcd

    path: Path = args.frame
    suffix = path.suffix.lower()
    if suffix not in (".npz", ".pcd"):
        raise CommandFailed(f"{path}: expected a .npz frame or a .pcd cloud")
    try:
        source = load_npz(path) if suffix == ".npz" else read_pcd(path)
    except SensorError as err:
        raise CommandFailed(str(err)) from None
    if suffix == ".pcd" and args.coords == "robot":
        raise CommandFailed(
            f"{path}: a PCD file has no camera mount (eq. 12), so its objects cannot be "
            "put in the robot frame: use --frame camera"
        )
    try:
        models = load_models(args.models)
    except PerceptionError as err:
        raise CommandFailed(str(err)) from None
    try:
        with announced(lambda m: print(f"sortbot perceive: {m}", file=sys.stderr)):
            result = perceive(source, models, frame=args.coords)
    except PerceptionError as err:
        raise CommandFailed(f"{path}: {err}", ExitCode.FAILED) from None
    try:
        write_map(result.map, args.out)
    except (OSError, SceneError) as err:
        raise CommandFailed(f"{args.out}: cannot write the map ({err})", ExitCode.FAILED) from None
    if args.debug is not None:
        from sortbot.perception.debug import write_debug_images

        try:
            write_debug_images(result, args.debug)
        except OSError as err:  # the map is written and stays
            raise CommandFailed(
                f"{args.debug}: the map is in {args.out}, the debug images failed "
                f"({one_line(err)})",
                ExitCode.FAILED,
            ) from None
    if args.timings:
        print(" ".join(f"{k}={v:.1f}" for k, v in result.timings.items()))
    print(f"{len(result.map)} objects -> {args.out}")
    return 0
