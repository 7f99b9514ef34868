"""A warm frame's CPU time on saved frames, the same frames for every tree compared: each frame
perceived once, then its least CPU time (this process's, ms) over ``--reps`` passes; prints
their sum and median, and each frame's map as JSON lines with ``--maps`` (to check that a
change of speed changed no result). Run two trees alternately (``PYTHONPATH``) at one load.

    python bench/warm_frames.py --save DIR --seed 1000 --per-kind 2   # render (sim extra)
    SORTBOT_THREADS=1 python bench/warm_frames.py DIR --reps 2 [--maps MAPS.jsonl]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path


def save(folder: Path, seed: int, per_kind: int) -> None:
    """Render ``per_kind`` scenes of each bench kind from ``seed`` (noise ``seed * 7``, as the
    bench draws it) into ``folder`` as ``KIND-SEED.npz``."""
    from sortbot.sensor.frame import save_npz
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.scene_kinds import SCENE_KINDS, scene_of_kind
    from sortbot.sim.world import World

    folder.mkdir(parents=True, exist_ok=True)
    camera = KinectCamera()
    for kind in SCENE_KINDS:
        for s in range(seed, seed + per_kind):
            with World(scene_of_kind(kind, s)) as world:
                world.settle()
                rendered = camera.render(world, seed=s * 7)
            save_npz(rendered.frame, folder / f"{kind}-{s}.npz")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path)
    parser.add_argument("--save", action="store_true", help="render the frames into FOLDER")
    parser.add_argument("--seed", type=int, default=1000)
    parser.add_argument("--per-kind", type=int, default=2)
    parser.add_argument("--reps", type=int, default=2)
    parser.add_argument("--maps", type=Path, help="write each frame's map here (JSON lines)")
    args = parser.parse_args()
    if args.save:
        save(args.folder, args.seed, args.per_kind)
        return 0
    from sortbot.perception import kernels
    from sortbot.perception.models import load_models
    from sortbot.perception.pipeline import perceive
    from sortbot.sensor import load_npz

    files = sorted(args.folder.glob("*.npz"))
    if not files:
        print(f"warm_frames: no .npz frames in {args.folder}")
        return 2
    models = load_models()
    frames = [load_npz(f) for f in files]
    maps = [perceive(frame, models).map for frame in frames]  # warm: each frame once
    best = [float("inf")] * len(frames)
    for _ in range(max(1, args.reps)):
        for k, frame in enumerate(frames):
            start = time.process_time()
            perceive(frame, models)
            best[k] = min(best[k], (time.process_time() - start) * 1000.0)
    print(
        f"kernels {kernels.mode()}: {len(frames)} frames, each one's least CPU of {args.reps}: "
        f"sum {sum(best):.0f} ms, median {statistics.median(best):.0f} ms"
    )
    if args.maps:
        with args.maps.open("w", encoding="utf-8") as out:
            for f, smap in zip(files, maps, strict=True):
                objects = [(o.name, o.color, o.shape, o.x, o.y, o.z, o.size) for o in smap]
                out.write(json.dumps({"frame": f.stem, "objects": objects}) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
