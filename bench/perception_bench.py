"""Benchmark: perception accuracy over simulated scenes of each kind real tables hold (Kinect
noise), per kind, and time per 640x480 frame stage by stage next to the same pipeline built on
PCL, in the same run; and the first frame of a fresh process next to the warm ones.

Kinds (``sortbot.sim.scene_kinds``): random, crowded (14-16 objects), containers (objects lying
in them), edge (cut by the image border), angled (elongated objects at any yaw), sizes (each
class at its smallest or largest size), lookalike (classes sharing a mesh side by side).
Targets (issue 15): >= 99.5 % fully right (name, colour, size within 10 %) on every kind, none
invented, median position error <= 3 mm; warm frame <= 100 ms and a fresh process's first frame
<= 250 ms on 2 cores, faster than PCL. An object cut by the image border counts as right when
it is named, or reported as an unidentified object at its place when too little of it is seen.
PCL's side needs Debian ``libpcl-dev`` (``bench/pcl_ref/pcl_ref.cpp`` is compiled here).

    python bench/perception_bench.py [--scenes 20] [--seed 1000] [--kinds edge,sizes]
        [--frames 3] [--json OUT.json]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import numpy.typing as npt
from tqdm import tqdm

from sortbot.perception.errors import PerceptionError
from sortbot.perception.models import ObjectModel, database_bytes, default_models_dir, load_models
from sortbot.perception.pipeline import UNIDENTIFIED, perceive, perceive_frames
from sortbot.scene import SemanticMap
from sortbot.sensor import RGBDFrame
from sortbot.sensor.pcd import write_pcd
from sortbot.sim.camera import KinectCamera
from sortbot.sim.random_scene import random_scene
from sortbot.sim.scene_kinds import SCENE_KINDS, SceneKind, scene_of_kind
from sortbot.sim.world import World

ROOT = Path(__file__).resolve().parents[1]
SIZE_TOLERANCE = 0.10  # relative: 0.065 vs 0.090 apples stay apart
#: An object the camera sees on fewer pixels than this (e.g. behind a can) cannot make a
#: cluster (the pipeline's smallest is 100 points): it is counted as hidden, not as missed.
MIN_VISIBLE_PIXELS = 100


def match(truth: SemanticMap, seen: SemanticMap) -> tuple[list[tuple[int, int, float]], int, int]:
    """Greedy nearest matching (within half the true size, at least 3 cm): pairs (truth id,
    seen id, distance), missed count, invented count."""
    pairs = []
    for t in truth:
        for s in seen:
            d = float(np.linalg.norm(np.array(t.xyz) - np.array(s.xyz)))
            if d < max(0.03, 0.5 * t.size):
                pairs.append((d, t.id, s.id))
    pairs.sort()
    used_t: set[int] = set()
    used_s: set[int] = set()
    out = []
    for d, ti, si in pairs:
        if ti not in used_t and si not in used_s:
            used_t.add(ti)
            used_s.add(si)
            out.append((ti, si, d))
    return out, len(truth) - len(out), len(seen) - len(out)


def pcl_reference() -> Path | None:
    """Compile the PCL reference program if PCL is installed."""
    libs = [
        "pcl_common",
        "pcl_io",
        "pcl_features",
        "pcl_search",
        "pcl_kdtree",
        "pcl_keypoints",
        "pcl_filters",
        "pcl_segmentation",
        "pcl_sample_consensus",
        "pcl_surface",
    ]
    res = subprocess.run(
        ["pkg-config", "--cflags", "--libs", *libs], capture_output=True, text=True, check=False
    )
    if res.returncode != 0:
        return None
    src = ROOT / "bench/pcl_ref/pcl_ref.cpp"
    # named by its source: a checkout newer than the program (another worktree) is no reason
    # to compile PCL's headers again (minutes on a busy machine)
    digest = hashlib.sha256(src.read_bytes()).hexdigest()[:12]
    exe = Path(tempfile.gettempdir()) / f"sortbot_pcl_ref_bench-{digest}"
    if not exe.exists():
        part = exe.with_name(f"{exe.name}.{os.getpid()}")  # two benches at once: one file each
        subprocess.run(
            [
                "g++",
                "-O2",
                "-fopenmp",
                "-std=c++17",
                str(src),
                "-o",
                str(part),
                *res.stdout.split(),
            ],
            check=True,
        )
        os.replace(part, exe)
    return exe


def first_frame(frames: int) -> dict[str, float]:
    """In this fresh process: import, load the models, perceive one frame (the first), then
    more (warm); with and without the warm-up ``sortbot run`` starts while it sets up."""
    t0 = time.perf_counter()
    from sortbot.perception.warmup import warm_up

    models = load_models()
    t1 = time.perf_counter()
    with World(random_scene(7)) as world:
        world.settle()
        frame = KinectCamera().render(world, seed=7).frame
    out = {"import_and_models_ms": (t1 - t0) * 1000.0}
    if frames == 0:  # the first frame pays for loading the kernels
        out["first_ms"], out["first_cpu_ms"] = _timed(frame, models)
    else:
        out["warm_up_ms"] = warm_up(models) * 1000.0
        out["first_after_warm_up_ms"], out["first_after_warm_up_cpu_ms"] = _timed(frame, models)
    warm = [_timed(frame, models) for _ in range(3)]
    out["warm_ms"] = statistics.median(w for w, _ in warm)
    out["warm_cpu_ms"] = statistics.median(c for _, c in warm)
    return out


def _timed(frame: RGBDFrame, models: Sequence[ObjectModel]) -> tuple[float, float]:
    """A frame's wall time (ms, the pipeline's own) and this process's CPU time for it (ms,
    all its threads): the CPU figure moves less with other work on the machine."""
    start = time.process_time()
    wall = perceive(frame, models).timings["total"]
    return wall, (time.process_time() - start) * 1000.0


def _fresh(after_warm_up: bool) -> dict[str, float]:
    res = subprocess.run(
        [sys.executable, __file__, "--first-frame", "1" if after_warm_up else "0"],
        capture_output=True,
        text=True,
        check=True,
    )
    return dict(json.loads(res.stdout.strip().splitlines()[-1]))


def _new_stats() -> dict[str, int]:
    keys = ("objects", "right", "name", "color", "size", "missed", "invented", "errors")
    return dict.fromkeys((*keys, "hidden", "unidentified"), 0)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=20, help="scenes per kind")
    ap.add_argument("--seed", type=int, default=1000, help="first scene seed")
    ap.add_argument("--kinds", default=",".join(SCENE_KINDS), help="comma-separated kinds")
    ap.add_argument("--frames", type=int, default=1, help="frames fused per scene (1: none)")
    ap.add_argument("--models", type=Path, default=None)
    ap.add_argument("--pcl-every", type=int, default=10, help="time PCL on every Nth frame")
    ap.add_argument("--no-first-frame", action="store_true", help="skip the fresh processes")
    ap.add_argument("--first-frame", type=int, default=None, help=argparse.SUPPRESS)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    if args.first_frame is not None:
        print(json.dumps(first_frame(args.first_frame)))
        return 0
    kinds: list[SceneKind] = []
    for k in args.kinds.split(","):
        if k not in SCENE_KINDS:
            print(f"perception_bench: unknown kind {k!r} ({', '.join(SCENE_KINDS)})")
            return 2
        kinds.append(k)

    models = load_models(args.models)
    camera = KinectCamera()
    exe = pcl_reference()
    if exe is None:
        print(
            "PCL's reference is left out: it needs Debian's libpcl-dev "
            "(SORTBOT_WITH_PCL=1 scripts/setup.sh, or apt install libpcl-dev)"
        )
    with World(random_scene(0)) as world:  # warm-up: numba's cached kernels load once
        world.settle()
        perceive(camera.render(world, seed=0).frame, models)

    per_kind = {k: _new_stats() for k in kinds}
    pos_err: dict[str, list[float]] = {k: [] for k in kinds}
    ours: dict[str, list[float]] = {}
    ours_cpu: list[float] = []  # CPU ms per frame, all threads
    theirs: dict[str, list[float]] = {}
    wrong: list[str] = []
    total = len(kinds) * args.scenes
    bar = tqdm(total=total, desc="scenes", unit="scene")
    for kind in kinds:
        stats = per_kind[kind]
        for k in range(args.scenes):
            seed = args.seed + k
            bar.update()
            with World(scene_of_kind(kind, seed)) as world:
                world.settle()
                truth = world.truth()
                renders = [camera.render(world, seed=seed * 7 + f) for f in range(args.frames)]
            render = renders[0]
            pixels = np.bincount(render.mask.ravel(), minlength=max(o.id for o in truth) + 1)
            hidden = {o.id for o in truth if pixels[o.id] < MIN_VISIBLE_PIXELS}
            cpu = time.process_time()
            try:
                if args.frames > 1:
                    result = perceive_frames([r.frame for r in renders], models)
                else:
                    result = perceive(render.frame, models)
            except PerceptionError as err:
                stats["errors"] += 1
                wrong.append(f"{kind} {seed}: {err}")
                continue
            ours_cpu.append((time.process_time() - cpu) * 1000.0)
            for name, ms in result.timings.items():
                ours.setdefault(name, []).append(ms)
            pairs, missed, invented = match(truth, result.map)
            missed -= len(hidden) - sum(ti in hidden for ti, _, _ in pairs)  # hidden: not missed
            stats["hidden"] += len(hidden)
            stats["objects"] += len(truth) - len(hidden)
            stats["missed"] += missed
            for ti, si, d in pairs:
                t, s = truth.by_id(ti), result.map.by_id(si)
                if ti in hidden:
                    continue
                if s.extra.get(UNIDENTIFIED) == "true":  # "something here I cannot make out"
                    cut = cut_by_border(render.mask, ti)
                    stats["unidentified"] += 1
                    stats["right"] += cut  # right only for what the image border really cuts
                    if not cut:
                        wrong.append(f"{kind} {seed}: {t.color} {t.name} only 'unidentified'")
                    pos_err[kind].append(d)
                    continue
                ok_name = t.name == s.name
                ok_color = t.color == s.color
                ok_size = abs(s.size - t.size) <= SIZE_TOLERANCE * t.size
                stats["name"] += ok_name
                stats["color"] += ok_color
                stats["size"] += ok_size
                stats["right"] += ok_name and ok_color and ok_size
                pos_err[kind].append(d)
                if not (ok_name and ok_color and ok_size):
                    wrong.append(
                        f"{kind} {seed}: {t.color} {t.name} {t.size:.3f} seen as "
                        f"{s.color} {s.name} {s.size:.3f}"
                    )
            stats["invented"] += invented
            if missed or invented:
                wrong.append(f"{kind} {seed}: {missed} missed, {invented} invented")
            if exe is not None and (k % args.pcl_every == 0):
                with tempfile.TemporaryDirectory() as tmp:
                    pcd = Path(tmp) / "frame.pcd"
                    write_pcd(pcd, render.frame.points(), render.frame.rgb)
                    out = subprocess.run(
                        [str(exe), "pipeline", str(pcd), "3"],
                        capture_output=True,
                        text=True,
                        check=True,
                    ).stdout
                for name, ms in json.loads(out).items():
                    if name not in ("clusters", "keypoints"):
                        theirs.setdefault(name, []).append(float(ms))
    bar.close()

    print(f"\n{args.scenes} scenes per kind from seed {args.seed}, {args.frames} frame(s) each")
    print(
        f"{'kind':>11} {'objects':>7} {'right':>7} {'name':>6} {'colour':>6} {'size':>6} "
        f"{'missed':>6} {'invent':>6} {'unid.':>5} {'pos mm':>6} {'p95 mm':>6}"
    )
    every = _new_stats()
    for kind in kinds:
        st = per_kind[kind]
        for key in every:
            every[key] += st[key]
        _row(kind, st, pos_err[kind])
    _row("all", every, [e for v in pos_err.values() for e in v])
    print("targets: right >= 99.5 % on every kind, 0 invented, position median <= 3 mm")

    print(f"\n{'stage':>14} {'ours ms':>9} {'PCL ms':>9} {'PCL/ours':>9}")
    for name in ours:
        a = statistics.median(ours[name])
        b = statistics.median(theirs[name]) if name in theirs else float("nan")
        print(f"{name:>14} {a:9.1f} {b:9.1f} {b / a if a else float('nan'):9.2f}")
    for name in theirs:
        if name not in ours:
            print(f"{name:>14} {'':>9} {statistics.median(theirs[name]):9.1f}")
    if "total" in theirs:
        front = statistics.median(theirs["total"])
        mine = statistics.median(ours["total"])
        print(
            f"PCL's front stages {front:.0f} ms vs our whole frame {mine:.0f} ms: x{front / mine:.2f}"
        )
    if ours_cpu:
        print(
            f"our frame's CPU time (both cores' threads) {statistics.median(ours_cpu):.0f} ms median"
        )
    fresh: dict[str, dict[str, float]] = {}
    if not args.no_first_frame:
        fresh = {"cold": _fresh(False), "warmed_up": _fresh(True)}
        c, w = fresh["cold"], fresh["warmed_up"]
        print(
            f"\nfresh process: first frame {c['first_ms']:.0f} ms (then {c['warm_ms']:.0f} warm), "
            f"CPU {c['first_cpu_ms']:.0f} ms (then {c['warm_cpu_ms']:.0f}); with the warm-up 'run' "
            f"does while it sets up ({w['warm_up_ms']:.0f} ms): first frame "
            f"{w['first_after_warm_up_ms']:.0f} ms (then {w['warm_ms']:.0f}), CPU "
            f"{w['first_after_warm_up_cpu_ms']:.0f} ms (then {w['warm_cpu_ms']:.0f}); "
            f"import + models {c['import_and_models_ms']:.0f} ms"
        )
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    db = database_bytes(args.models or default_models_dir()) / 1e6
    print(
        f"peak memory {peak:.0f} MB (target <= 1024; includes the simulator)   "
        f"model database {db:.1f} MB (target <= 50)"
    )
    for line in wrong[:60]:
        print("  " + line)
    if args.json:
        args.json.write_text(
            json.dumps(
                {
                    "per_kind": per_kind,
                    "position_errors": pos_err,
                    "ours_ms": ours,
                    "ours_cpu_ms": ours_cpu,
                    "pcl_ms": theirs,
                    "fresh": fresh,
                    "wrong": wrong,
                },
                indent=1,
            ),
            encoding="utf-8",
        )
    return 0


def _row(kind: str, st: dict[str, int], errs: list[float]) -> None:
    n = max(st["objects"], 1)
    med = 1000 * statistics.median(errs) if errs else float("nan")
    p95 = 1000 * float(np.percentile(errs, 95)) if errs else float("nan")
    print(
        f"{kind:>11} {st['objects']:>7} {st['right'] / n:>7.1%} {st['name'] / n:>6.1%} "
        f"{st['color'] / n:>6.1%} {st['size'] / n:>6.1%} {st['missed']:>6} {st['invented']:>6} "
        f"{st['unidentified']:>5} {med:>6.1f} {p95:>6.1f}"
    )


def cut_by_border(mask: npt.NDArray[np.integer], body: int) -> bool:
    """Whether the image border cuts the object (its pixels reach the border)."""
    rows, cols = np.nonzero(mask == body)
    h, w = mask.shape
    return bool(len(rows)) and bool(
        rows.min() == 0 or cols.min() == 0 or rows.max() == h - 1 or cols.max() == w - 1
    )


if __name__ == "__main__":
    sys.exit(main())
