"""Benchmark: perception accuracy over random simulated scenes with Kinect noise, and time per
640x480 frame stage by stage next to the same pipeline built on PCL, in the same run.

Accuracy (issue 4 targets): objects fully right (name, colour and size) >= 99%, none invented,
median position error <= 5 mm. Time: a frame <= 150 ms on 2 cores and faster than PCL; peak
memory <= 1 GB; the model database <= 50 MB. PCL's side needs Debian ``libpcl-dev`` (the
reference program ``bench/pcl_ref/pcl_ref.cpp`` is compiled here); without it only ours is timed.

    python bench/perception_bench.py [--scenes 100] [--models DIR] [--json OUT.json]
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from tqdm import tqdm

from sortbot.perception.errors import PerceptionError
from sortbot.perception.models import database_bytes, default_models_dir, load_models
from sortbot.perception.pipeline import perceive
from sortbot.scene import SemanticMap
from sortbot.sensor.pcd import write_pcd
from sortbot.sim.camera import KinectCamera
from sortbot.sim.random_scene import random_scene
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
    exe = Path(tempfile.gettempdir()) / "sortbot_pcl_ref_bench"
    src = ROOT / "bench/pcl_ref/pcl_ref.cpp"
    if not exe.exists() or exe.stat().st_mtime < src.stat().st_mtime:
        subprocess.run(
            ["g++", "-O2", "-fopenmp", "-std=c++17", str(src), "-o", str(exe), *res.stdout.split()],
            check=True,
        )
    return exe


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1000, help="first scene seed")
    ap.add_argument("--models", type=Path, default=None)
    ap.add_argument("--pcl-every", type=int, default=10, help="time PCL on every Nth frame")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()

    models = load_models(args.models)
    camera = KinectCamera()
    exe = pcl_reference()
    with World(random_scene(0)) as world:  # warm-up: numba's cached kernels load once
        world.settle()
        perceive(camera.render(world, seed=0).frame, models)

    stats = {
        "objects": 0,
        "right": 0,
        "name": 0,
        "color": 0,
        "size": 0,
        "missed": 0,
        "invented": 0,
        "errors": 0,
        "hidden": 0,
    }
    pos_err: list[float] = []
    by_class: dict[str, list[float]] = {}
    ours: dict[str, list[float]] = {}
    theirs: dict[str, list[float]] = {}
    wrong: list[str] = []
    for k in tqdm(range(args.scenes), desc="scenes", unit="scene"):
        seed = args.seed + k
        with World(random_scene(seed)) as world:
            world.settle()
            truth = world.truth()
            render = camera.render(world, seed=seed)
            frame = render.frame
        pixels = np.bincount(render.mask.ravel(), minlength=max(o.id for o in truth) + 1)
        hidden = {o.id for o in truth if pixels[o.id] < MIN_VISIBLE_PIXELS}
        try:
            result = perceive(frame, models)
        except PerceptionError as err:
            stats["errors"] += 1
            wrong.append(f"scene {seed}: {err}")
            continue
        for name, ms in result.timings.items():
            ours.setdefault(name, []).append(ms)
        pairs, missed, invented = match(truth, result.map)
        missed -= len(hidden) - sum(ti in hidden for ti, _, _ in pairs)  # hidden: not missed
        stats["hidden"] += len(hidden)
        stats["objects"] += len(truth) - len(hidden)
        stats["missed"] += missed
        stats["invented"] += invented
        for ti, si, d in pairs:
            if ti in hidden:
                continue
            t, s = truth.by_id(ti), result.map.by_id(si)
            ok_name = t.name == s.name
            ok_color = t.color == s.color
            ok_size = abs(s.size - t.size) <= SIZE_TOLERANCE * t.size
            stats["name"] += ok_name
            stats["color"] += ok_color
            stats["size"] += ok_size
            stats["right"] += ok_name and ok_color and ok_size
            pos_err.append(d)
            by_class.setdefault(t.name, []).append(d)
            if not (ok_name and ok_color and ok_size):
                wrong.append(
                    f"scene {seed}: {t.color} {t.name} {t.size:.3f} seen as "
                    f"{s.color} {s.name} {s.size:.3f}"
                )
        if missed or invented:
            wrong.append(f"scene {seed}: {missed} missed, {invented} invented")
        if exe is not None and k % args.pcl_every == 0:
            with tempfile.TemporaryDirectory() as tmp:
                pcd = Path(tmp) / "frame.pcd"
                write_pcd(pcd, frame.points(), frame.rgb)
                out = subprocess.run(
                    [str(exe), "pipeline", str(pcd), "3"],
                    capture_output=True,
                    text=True,
                    check=True,
                ).stdout
            for name, ms in json.loads(out).items():
                if name not in ("clusters", "keypoints"):
                    theirs.setdefault(name, []).append(float(ms))

    n = max(stats["objects"], 1)
    print(
        f"\n{args.scenes} scenes, {stats['objects']} visible objects "
        f"(+{stats['hidden']} hidden behind others: fewer than {MIN_VISIBLE_PIXELS} pixels)"
    )
    print(
        f"fully right {stats['right'] / n:.1%} (target >= 99%)   name {stats['name'] / n:.1%}"
        f"   colour {stats['color'] / n:.1%}   size {stats['size'] / n:.1%}"
    )
    print(
        f"missed {stats['missed']}   invented {stats['invented']} (target 0)   "
        f"frames refused {stats['errors']}"
    )
    if pos_err:
        print(
            f"position error median {1000 * statistics.median(pos_err):.1f} mm (target <= 5)"
            f"   p95 {1000 * float(np.percentile(pos_err, 95)):.1f} mm"
        )
    print(
        "position error by class (median mm): "
        + ", ".join(f"{k} {1000 * statistics.median(v):.1f}" for k, v in sorted(by_class.items()))
    )
    print(f"\n{'stage':>14} {'ours ms':>9} {'PCL ms':>9} {'PCL/ours':>9}")
    for name in ours:
        a = statistics.median(ours[name])
        b = statistics.median(theirs[name]) if name in theirs else float("nan")
        print(f"{name:>14} {a:9.1f} {b:9.1f} {b / a if a else float('nan'):9.2f}")
    for name in theirs:
        if name not in ours:
            print(f"{name:>14} {'':>9} {statistics.median(theirs[name]):9.1f}")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    db = database_bytes(args.models or default_models_dir()) / 1e6
    print(
        f"\npeak memory {peak:.0f} MB (target <= 1024; includes the simulator)   "
        f"model database {db:.1f} MB (target <= 50)"
    )
    for line in wrong[:40]:
        print("  " + line)
    if args.json:
        args.json.write_text(
            json.dumps(
                {
                    "stats": stats,
                    "position_errors": pos_err,
                    "ours_ms": ours,
                    "pcl_ms": theirs,
                    "wrong": wrong,
                },
                indent=1,
            ),
            encoding="utf-8",
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
