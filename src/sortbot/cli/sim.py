"""``sortbot sim render`` and ``sortbot sim random`` (contracts §4).

render: ground-truth map -> simulated world -> one Kinect frame (npz) and/or an organized PCD
(x y z rgba in the camera frame, like a Kinect's), and optionally the settled ground truth.
``--seed`` changes the depth noise and nothing else. Outputs are written all or nothing.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

from sortbot.scene import SceneError, format_map, read_map
from sortbot.sensor import SensorError, save_npz
from sortbot.sim.errors import SimError

_ERRORS = (SceneError, SimError, SensorError, OSError)


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``sim`` and its subcommands to the ``sortbot`` command line."""
    sim = subparsers.add_parser("sim", help="the simulated world and its Kinect-like camera")
    sub = sim.add_subparsers(dest="sim_command", required=True, metavar="{render,random}")
    render = sub.add_parser("render", help="render one camera frame of a ground-truth scene")
    render.add_argument("--scene", required=True, type=Path, help="ground-truth map (XML)")
    render.add_argument("--out", type=Path, help="frame file (.npz): rgb, depth, K, mount")
    render.add_argument("--pcd", type=Path, help="organized PCD, x y z rgba, camera frame")
    render.add_argument("--truth", type=Path, help="the map after the objects settled (XML)")
    render.add_argument("--seed", type=int, default=0, help="depth-noise seed (default 0)")
    render.add_argument("--no-noise", action="store_true", help="exact depth, no Kinect noise")
    render.add_argument("--ascii", action="store_true", help="write the PCD as ascii")
    rand = sub.add_parser("random", help="write a random ground-truth scene")
    rand.add_argument("--seed", type=int, required=True)
    rand.add_argument("--out", required=True, type=Path, help="map file (XML)")
    rand.add_argument("--objects", type=int, default=None, help="loose objects (default 3-8)")
    sim.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run a ``sim`` subcommand; bad input is one line on stderr and exit code 1."""
    try:
        if args.sim_command == "render":
            return _render(args)
        return _random(args)
    except _ERRORS as err:
        print(f"sortbot sim {args.sim_command}: {_one_line(err)}", file=sys.stderr)
        return 1


def _one_line(err: BaseException) -> str:
    if isinstance(err, OSError) and err.filename is not None:
        return f"{err.filename}: {err.strerror or err}"
    return " ".join(str(err).split())


def _check_writable(path: Path) -> None:
    parent = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise SimError(f"{path}: is a directory")
    if not parent.exists():
        raise SimError(f"{path}: folder {parent} does not exist")
    if not parent.is_dir():
        raise SimError(f"{path}: {parent} is not a folder")
    if not os.access(parent, os.W_OK):
        raise SimError(f"{path}: folder {parent} is not writable")


def _render(args: argparse.Namespace) -> int:
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.world import World

    outputs = [p for p in (args.out, args.pcd, args.truth) if p is not None]
    if args.out is None and args.pcd is None:
        raise SimError("nothing to write: give --out FRAME.npz and/or --pcd FRAME.pcd")
    for path in outputs:
        _check_writable(path)
    scene = read_map(args.scene)
    camera = KinectCamera(noise=None) if args.no_noise else KinectCamera()
    with World(scene) as world:
        render = camera.render(world, seed=args.seed)
        truth = world.truth()

    staged: list[tuple[Path, Path]] = []
    try:
        if args.out is not None:
            tmp = _temp_next_to(args.out, ".npz")
            save_npz(render.frame, tmp)
            staged.append((tmp, args.out))
        if args.pcd is not None:
            from sortbot.sensor.pcd import format_pcd

            tmp = _temp_next_to(args.pcd, ".pcd")
            tmp.write_bytes(
                format_pcd(render.frame.points(), render.frame.rgb, binary=not args.ascii)
            )
            staged.append((tmp, args.pcd))
        if args.truth is not None:
            tmp = _temp_next_to(args.truth, ".xml")
            tmp.write_text(format_map(truth), encoding="utf-8")
            staged.append((tmp, args.truth))
        for tmp, final in staged:
            os.replace(tmp, final)
    finally:
        for tmp, _ in staged:
            tmp.unlink(missing_ok=True)
    valid = float(np.mean(render.frame.depth > 0))
    print(
        f"rendered {len(scene)} objects, {valid:.0%} valid depth -> {', '.join(map(str, outputs))}"
    )
    return 0


def _temp_next_to(path: Path, suffix: str) -> Path:
    # In the same folder, so the final rename is atomic; ordinary permissions (umask).
    return path.with_name(f".{path.name}.{os.getpid()}.tmp{suffix}")


def _random(args: argparse.Namespace) -> int:
    from sortbot.scene import write_map
    from sortbot.sim.random_scene import random_scene

    _check_writable(args.out)
    scene = random_scene(args.seed, n_objects=args.objects)
    write_map(scene, args.out)
    print(f"wrote {len(scene)} objects -> {args.out}")
    return 0
