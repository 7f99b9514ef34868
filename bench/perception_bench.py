"""Benchmark: perception accuracy over simulated scenes of each kind real tables hold (Kinect
noise), per kind, and time per 640x480 frame stage by stage next to the same pipeline built on
PCL, in the same run; and the first frame of a fresh process next to the warm ones.

Kinds (``sortbot.sim.scene_kinds``): random, crowded (14-16 objects), containers (objects lying
in them), edge (cut by the image border), angled (elongated objects at any yaw), sizes (each
class at its smallest or largest size), lookalike (classes sharing a mesh side by side), lying
(objects in any of their resting poses), beyond (each class at a size beyond its bands, as far
as it is supported), containers_beyond (containers at or towards the ends of their supported
sizes, holding a few objects). Targets (issue 15): >= 99.5 % fully right (name, colour, size within 10 %) on every kind, none
invented, median position error <= 3 mm; warm frame <= 100 ms and a fresh process's first frame
<= 250 ms on 2 cores, faster than PCL. An object cut by the image border counts as right when
it is named, or reported as an unidentified object at its place when too little of it is seen.
PCL's side needs Debian ``libpcl-dev`` (``bench/pcl_ref/pcl_ref.cpp`` is compiled here).

    python bench/perception_bench.py [--scenes 20] [--seed 1000] [--kinds edge,sizes]
        [--frames 3] [--json OUT.json]
    python bench/perception_bench.py --scene-files 'data/heldout*/scenes/*.xml'

``--scene-files``: scene maps written by others, rendered with the workcell's camera and scored
the same way, per scene and per row (loose, edge, in containers, containers); what the
simulator cannot place is counted per reason (``scene_files``).
"""

from __future__ import annotations

import argparse
import glob
import hashlib
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import zlib
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import cast

import numpy as np
import numpy.typing as npt
from tqdm import tqdm

from sortbot.cli.errors import one_line
from sortbot.perception.errors import PerceptionError
from sortbot.perception.models import ObjectModel, database_bytes, default_models_dir, load_models
from sortbot.perception.pipeline import UNIDENTIFIED, perceive, perceive_frames
from sortbot.scene import SceneError, SceneObject, SemanticMap, read_map
from sortbot.sensor import RGBDFrame
from sortbot.sensor.pcd import write_pcd
from sortbot.sim.camera import KinectCamera
from sortbot.sim.errors import SimError
from sortbot.sim.random_scene import random_scene
from sortbot.sim.scene_kinds import SCENE_KINDS, SceneKind, scene_of_kind
from sortbot.sim.world import World
from sortbot.workcell import TABLE, WorkcellError
from sortbot.workcell.objects import color_word, object_class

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


def score(
    truth: SemanticMap,
    seen: SemanticMap,
    mask: npt.NDArray[np.integer],
    hidden: set[int],
    tag: str,
    rows: dict[int, str],
    stats: dict[str, dict[str, int]],
    pos_err: dict[str, list[float]],
    wrong: list[str],
) -> int:
    """Score one frame's map against the truth (``tag``: the frame, in the ``wrong`` lines),
    each true object in the row ``rows`` names
    (the scene's kind, or where a scene file's object lies); returns the invented count (seen
    objects matched to no true one). Fully right: name, colour (the map's words, Chinese ones
    through the registry) and size within 10 %; an unidentified object is right where the
    image border cuts the true one; a hidden object (fewer than ``MIN_VISIBLE_PIXELS``) is
    counted as hidden, neither right nor missed."""
    pairs, _, invented = match(truth, seen)
    found = {ti: (si, d) for ti, si, d in pairs}
    for t in truth:
        row = rows[t.id]
        st = stats.setdefault(row, _new_stats())
        errs = pos_err.setdefault(row, [])
        where = tag if row in tag else f"{tag} ({row})"
        if t.id in hidden:
            st["hidden"] += 1
            continue
        st["objects"] += 1
        if t.id not in found:
            st["missed"] += 1
            wrong.append(f"{where}: {t.color} {t.name} {t.size:.3f} missed")
            continue
        si, d = found[t.id]
        s = seen.by_id(si)
        errs.append(d)
        if s.extra.get(UNIDENTIFIED) == "true":  # "something here I cannot make out"
            cut = cut_by_border(mask, t.id)
            st["unidentified"] += 1
            st["right"] += cut  # right only for what the image border really cuts
            if not cut:
                wrong.append(f"{where}: {t.color} {t.name} only 'unidentified'")
            continue
        name, color = _words(t)
        ok_name = name == s.name
        ok_color = color == s.color
        ok_size = abs(s.size - t.size) <= SIZE_TOLERANCE * t.size
        st["name"] += ok_name
        st["color"] += ok_color
        st["size"] += ok_size
        st["right"] += ok_name and ok_color and ok_size
        if not (ok_name and ok_color and ok_size):
            wrong.append(
                f"{where}: {t.color} {t.name} {t.size:.3f} seen as {s.color} {s.name} {s.size:.3f}"
            )
    return invented


def _words(t: SceneObject) -> tuple[str, str]:
    """A true object's class and colour in the words perception reports (a map may say them
    in Chinese: 苹果, 红色)."""
    try:
        return object_class(t.name).name, color_word(t.color)
    except WorkcellError:
        return t.name, t.color


def _unsimulated(obj: SceneObject) -> str | None:
    """Why the simulator cannot place ``obj`` (a class, colour or size it lacks), or None."""
    try:
        cls = object_class(obj.name)
    except WorkcellError:
        return "class"
    try:
        cls.rgba(color_word(obj.color))
    except WorkcellError:
        return "colour"
    try:
        cls.geometry(obj.size)
    except WorkcellError:
        return "size"
    return None


def scene_files(
    paths: Sequence[Path], models: Sequence[ObjectModel], seed: int, frames: int
) -> dict[str, object]:
    """Score perception on scene files written by others, each rendered with the workcell's
    camera as ``sortbot sim render`` renders it (the objects settle first). Objects the
    simulator cannot place (a class, colour or size it lacks) are left out of the world and
    counted per reason; of the placed ones, each is scored in one row: ``containers`` (the
    baskets, boxes, trays, bins themselves), ``in containers`` (lying in one), ``edge`` (the
    image border cuts it), ``loose`` (the rest), or not scored: ``out of view`` (not a pixel
    of it in the image), ``off the table`` (it fell), ``hidden`` in its row (fewer than
    ``MIN_VISIBLE_PIXELS``, behind a taller one). Invented objects are counted per scene.
    Each scene's noise is drawn from ``seed`` and its file's name (``_noise_seed``)."""
    camera = KinectCamera()
    stats: dict[str, dict[str, int]] = {}
    pos_err: dict[str, list[float]] = {}
    wrong: list[str] = []
    left_out: dict[str, list[str]] = {"class": [], "colour": [], "size": []}
    scenes: list[dict[str, object]] = []
    for path in tqdm(paths, desc="scene files", unit="scene"):
        tag = str(path)
        try:
            scene = read_map(path)
        except (SceneError, OSError) as err:
            wrong.append(f"{tag}: not read ({one_line(err)})")
            continue
        placed = []
        for obj in scene:
            reason = _unsimulated(obj)
            if reason is None:
                placed.append(obj)
            else:
                left_out[reason].append(f"{obj.color} {obj.name} {obj.size:g}")
        row: dict[str, object] = {"scene": tag, "objects": len(scene), "placed": len(placed)}
        scenes.append(row)
        if not placed:
            continue
        try:
            with World(SemanticMap(objects=tuple(placed), frame=scene.frame)) as world:
                world.settle()
                truth = world.truth()
                inside = {o.id for o in truth if world.container_of(o.id) is not None}
                noise = _noise_seed(seed, path)
                renders = [camera.render(world, seed=noise + f) for f in range(frames)]
        except SimError as err:
            wrong.append(f"{tag}: the simulator failed ({one_line(err)})")
            continue
        mask = renders[0].mask
        pixels = np.bincount(mask.ravel(), minlength=max(o.id for o in truth) + 1)
        hidden = {o.id for o in truth if pixels[o.id] < MIN_VISIBLE_PIXELS}

        rows = {t.id: _row_of(t, pixels[t.id], t.id in inside, mask) for t in truth}

        try:
            if frames > 1:
                result = perceive_frames([r.frame for r in renders], models)
            else:
                result = perceive(renders[0].frame, models)
        except PerceptionError as err:
            wrong.append(f"{tag}: {err}")
            continue
        mine: dict[str, dict[str, int]] = {}
        errs: dict[str, list[float]] = {}
        invented = score(truth, result.map, mask, hidden, tag, rows, mine, errs, wrong)
        if invented:
            wrong.append(f"{tag}: {invented} invented")
        for key, st in mine.items():
            total = stats.setdefault(key, _new_stats())
            for k, v in st.items():
                total[k] += v
            pos_err.setdefault(key, []).extend(errs.get(key, []))
        stats.setdefault("all", _new_stats())["invented"] += invented
        row.update(
            scored=sum(st["objects"] for st in mine.values()),
            right=sum(st["right"] for st in mine.values()),
            missed=sum(st["missed"] for st in mine.values()),
            invented=invented,
            position_mm=1000 * statistics.median(e for v in errs.values() for e in v)
            if any(errs.values())
            else None,
        )
    return {
        "per_row": stats,
        "position_errors": pos_err,
        "left_out": left_out,
        "scenes": scenes,
        "wrong": wrong,
    }


def _noise_seed(seed: int, path: Path) -> int:
    """A scene file's camera-noise seed: from ``seed`` and the file's name, so that a scene
    sees the same noise whichever other files are scored with it."""
    return (seed * 7 + zlib.crc32(path.as_posix().encode("utf-8"))) % 2**31


def _row_of(t: SceneObject, pixels: int, inside: bool, mask: npt.NDArray[np.integer]) -> str:
    """The row of ``scene_files``' table a placed object is scored in."""
    if t.z < TABLE.top - 0.02:
        return "off the table"
    if pixels == 0:
        return "out of view"
    if object_class(t.name).container is not None:
        return "containers"
    if inside:
        return "in containers"
    return "edge" if cut_by_border(mask, t.id) else "loose"


def _report_scene_files(out: dict[str, object]) -> None:
    scenes = cast(list[dict[str, object]], out["scenes"])
    stats = cast(dict[str, dict[str, int]], out["per_row"])
    pos_err = cast(dict[str, list[float]], out["position_errors"])
    left_out = cast(dict[str, list[str]], out["left_out"])
    print(
        f"\n{'scene':<44} {'in file':>7} {'placed':>6} {'scored':>6} {'right':>6} "
        f"{'missed':>6} {'invent':>6} {'pos mm':>6}"
    )
    for sc in scenes:
        if "scored" not in sc:
            print(f"{sc['scene']:<44} {sc['objects']:>7} {sc['placed']:>6}")
            continue
        pos = sc["position_mm"]
        print(
            f"{sc['scene']:<44} {sc['objects']:>7} {sc['placed']:>6} {sc['scored']:>6} "
            f"{sc['right']:>6} {sc['missed']:>6} {sc['invented']:>6} "
            f"{'-' if pos is None else f'{pos:.1f}':>6}"
        )
    print(
        f"\n{'row':>13} {'objects':>7} {'right':>7} {'name':>6} {'colour':>6} {'size':>6} "
        f"{'missed':>6} {'invent':>6} {'unid.':>5} {'pos mm':>6} {'p95 mm':>6} {'hidden':>6}"
    )
    every = _new_stats()
    for key in ("loose", "edge", "in containers", "containers", "out of view", "off the table"):
        if key in stats:
            for k in every:
                every[k] += stats[key][k]
            _row(key, stats[key], pos_err.get(key, []), width=13, hidden=True)
    every["invented"] = stats.get("all", _new_stats())["invented"]
    _row("all", every, [e for v in pos_err.values() for e in v], width=13, hidden=True)
    print("targets: right >= 99.5 % on every row, 0 invented, position median <= 3 mm")
    n = sum(len(v) for v in left_out.values())
    print(f"\nnot simulated, left out of the worlds: {n} objects")
    for reason, objs in left_out.items():
        if objs:
            common = ", ".join(f"{k} x{c}" for k, c in Counter(objs).most_common(8))
            print(f"  a {reason} the simulator lacks: {len(objs)} ({common}, ...)")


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
    ap.add_argument(
        "--scene-files",
        nargs="+",
        default=None,
        metavar="GLOB",
        help="score scene XML maps written by others instead of the kinds (e.g. "
        "'data/heldout*/scenes/*.xml'); --seed and each file's name then draw its noise",
    )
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
    if args.scene_files is not None:
        paths = sorted({Path(f) for g in args.scene_files for f in glob.glob(g)} or set())
        if not paths:
            print(f"perception_bench: no scene file matches {' '.join(args.scene_files)}")
            return 2
        scored = scene_files(paths, models, args.seed, args.frames)
        if args.json:
            args.json.write_text(json.dumps(scored, indent=1, ensure_ascii=False), encoding="utf-8")
        _report_scene_files(scored)
        for line in cast(list[str], scored["wrong"]):
            print("  " + line)
        return 0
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

    per_kind: dict[str, dict[str, int]] = {k: _new_stats() for k in kinds}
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
            tag = f"{kind} {seed}"
            invented = score(
                truth,
                result.map,
                render.mask,
                hidden,
                tag,
                dict.fromkeys((o.id for o in truth), kind),
                per_kind,
                pos_err,
                wrong,
            )
            stats["invented"] += invented
            if invented:
                wrong.append(f"{tag}: {invented} invented")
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
    width = max(11, *(len(k) for k in kinds))
    print(
        f"{'kind':>{width}} {'objects':>7} {'right':>7} {'name':>6} {'colour':>6} {'size':>6} "
        f"{'missed':>6} {'invent':>6} {'unid.':>5} {'pos mm':>6} {'p95 mm':>6}"
    )
    every = _new_stats()
    for kind in kinds:
        st = per_kind[kind]
        for key in every:
            every[key] += st[key]
        _row(kind, st, pos_err[kind], width=width)
    _row("all", every, [e for v in pos_err.values() for e in v], width=width)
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


def _row(
    kind: str, st: dict[str, int], errs: list[float], width: int = 11, hidden: bool = False
) -> None:
    n = max(st["objects"], 1)
    med = 1000 * statistics.median(errs) if errs else float("nan")
    p95 = 1000 * float(np.percentile(errs, 95)) if errs else float("nan")
    print(
        f"{kind:>{width}} {st['objects']:>7} {st['right'] / n:>7.1%} {st['name'] / n:>6.1%} "
        f"{st['color'] / n:>6.1%} {st['size'] / n:>6.1%} {st['missed']:>6} {st['invented']:>6} "
        f"{st['unidentified']:>5} {med:>6.1f} {p95:>6.1f}"
        + (f" {st['hidden']:>6}" if hidden else "")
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
