"""A fresh process's start-up, stage by stage: importing the pipeline, loading the models, the
first frame, then a warm one (wall and this process's CPU time, ms), and which way the kernels
ran (``aot``: compiled ahead of time; ``jit``: numba) and whether numba or scipy got imported.

    python bench/first_frame.py FRAME.npz            # as a user's fresh process runs
    SORTBOT_KERNELS=jit python bench/first_frame.py FRAME.npz   # numba from its cache
"""

from __future__ import annotations

import sys
import time


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: python bench/first_frame.py FRAME.npz")
        return 2
    t0, c0 = time.perf_counter(), time.process_time()
    from sortbot.perception import kernels
    from sortbot.perception.models import load_models
    from sortbot.perception.pipeline import perceive
    from sortbot.sensor import SensorError, load_npz

    t1, c1 = time.perf_counter(), time.process_time()
    models = load_models()
    t2, c2 = time.perf_counter(), time.process_time()
    try:
        frame = load_npz(sys.argv[1])
    except SensorError as err:
        print(f"first_frame: {err}")
        return 2
    t3, c3 = time.perf_counter(), time.process_time()
    first = perceive(frame, models)
    t4, c4 = time.perf_counter(), time.process_time()
    warm = perceive(frame, models)
    t5, c5 = time.perf_counter(), time.process_time()
    ms = 1000.0
    print(
        f"kernels {kernels.mode()}: import {ms * (t1 - t0):.0f} ms (CPU {ms * (c1 - c0):.0f}), "
        f"models {ms * (t2 - t1):.0f} ({ms * (c2 - c1):.0f}), first frame {ms * (t4 - t3):.0f} "
        f"({ms * (c4 - c3):.0f}), warm {ms * (t5 - t4):.0f} ({ms * (c5 - c4):.0f}); numba "
        f"imported: {'numba' in sys.modules}, scipy: {any(m.startswith('scipy') for m in sys.modules)}, "
        f"numpy.ma: {'numpy.ma' in sys.modules}"
    )
    for name, result in (("first", first), ("warm", warm)):
        print(f"{name:>6}: " + " ".join(f"{k}={v:.0f}" for k, v in result.timings.items()))
    if kernels.fallbacks():
        print("switched to numba for: " + ", ".join(kernels.fallbacks()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
