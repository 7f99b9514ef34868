"""``sortbot sim render`` and ``sortbot sim random`` (contracts §4).

render: ground-truth map -> simulated world -> one Kinect frame (npz) and/or an organized PCD
(x y z rgba in the camera frame, like a Kinect's), and optionally the settled ground truth.
``--seed`` changes the depth noise and nothing else. Output paths are checked before the world
is built; outputs are written all or nothing.
"""

from __future__ import annotations

import argparse
import contextlib
from pathlib import Path

import numpy as np

from sortbot.cli.errors import CommandFailed, ExitCode, one_line, warn
from sortbot.cli.outputs import (
    atomic_path,
    check_output_file,
    check_outputs_differ,
    non_negative_int,
)
from sortbot.scene import SceneError, format_map, read_map
from sortbot.sensor import SensorError, save_npz
from sortbot.sim.errors import SimError


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``sim`` and its subcommands to the ``sortbot`` command line."""
    sim = subparsers.add_parser("sim", help="the simulated world and its Kinect-like camera")
    sub = sim.add_subparsers(dest="sim_command", required=True, metavar="{render,random}")
    render = sub.add_parser("render", help="render one camera frame of a ground-truth scene")
    render.add_argument("--scene", required=True, type=Path, help="ground-truth map (XML)")
    render.add_argument("--out", type=Path, help="frame file (.npz): rgb, depth, K, mount")
    render.add_argument("--pcd", type=Path, help="organized PCD, x y z rgba, camera frame")
    render.add_argument("--truth", type=Path, help="the map after the objects settled (XML)")
    render.add_argument(
        "--seed", type=non_negative_int, default=0, help="depth-noise seed (default 0)"
    )
    render.add_argument("--no-noise", action="store_true", help="exact depth, no Kinect noise")
    render.add_argument("--ascii", action="store_true", help="write the PCD as ascii")
    rand = sub.add_parser("random", help="write a random ground-truth scene")
    rand.add_argument("--seed", type=non_negative_int, required=True)
    rand.add_argument("--out", required=True, type=Path, help="map file (XML)")
    rand.add_argument(
        "--objects", type=non_negative_int, default=None, help="loose objects (default 3-8)"
    )
    sim.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run a ``sim`` subcommand; bad input is one line on stderr (exit codes: cli/errors.py)."""
    try:
        if args.sim_command == "render":
            return _render(args)
        return _random(args)
    except (SceneError, SensorError) as err:
        raise CommandFailed(str(err)) from None
    except (SimError, OSError) as err:
        raise CommandFailed(one_line(err), ExitCode.FAILED) from None


def _render(args: argparse.Namespace) -> int:
    from sortbot.robot.scene_check import check_scene
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.world import World

    outputs = [p for p in (args.out, args.pcd, args.truth) if p is not None]
    if args.out is None and args.pcd is None:
        raise CommandFailed("nothing to write: give --out FRAME.npz and/or --pcd FRAME.pcd")
    for path in outputs:
        check_output_file(path)
    check_outputs_differ(*outputs)
    scene = read_map(args.scene)
    camera = KinectCamera(noise=None) if args.no_noise else KinectCamera()
    world = World(scene)  # a scene the simulator cannot build fails here
    for problem in check_scene(scene, camera).problems():
        warn("sortbot sim render", f"warning: {problem}")
    with world:
        render = camera.render(world, seed=args.seed)
        truth = world.truth()

    # All or nothing: each output is staged next to its target and renamed only once all of
    # them are complete.
    with contextlib.ExitStack() as stack:
        if args.out is not None:
            save_npz(render.frame, stack.enter_context(atomic_path(args.out)))
        if args.pcd is not None:
            from sortbot.sensor.pcd import format_pcd

            data = format_pcd(render.frame.points(), render.frame.rgb, binary=not args.ascii)
            stack.enter_context(atomic_path(args.pcd)).write_bytes(data)
        if args.truth is not None:
            stack.enter_context(atomic_path(args.truth)).write_text(
                format_map(truth), encoding="utf-8"
            )
    valid = float(np.mean(render.frame.depth > 0))
    print(
        f"rendered {len(scene)} objects, {valid:.0%} valid depth -> {', '.join(map(str, outputs))}"
    )
    return 0


def _random(args: argparse.Namespace) -> int:
    from sortbot.scene import write_map
    from sortbot.sim.random_scene import random_scene

    check_output_file(args.out, "map")
    scene = random_scene(args.seed, n_objects=args.objects)
    write_map(scene, args.out)
    print(f"wrote {len(scene)} objects -> {args.out}")
    return 0
