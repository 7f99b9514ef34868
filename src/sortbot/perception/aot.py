"""``python -m sortbot.perception.aot``: compile the perception kernels ahead of time.

Runs the pipeline in numba (which also fills numba's own cache) on the warm-up's synthetic
scene, as a frame, as an organized cloud and as a plain cloud, with the touching-object
splitters; records each kernel's signatures; and compiles exactly those with numba's
ahead-of-time compiler into one extension module (:mod:`~sortbot.perception.kernels` says how it
is found and used). ``scripts/setup.sh`` runs it; ~2 min on 2 cores. Needs a C compiler.

The compiled functions release the interpreter's lock while they run (numba's ``nogil``, which
its ahead-of-time compiler does not offer: its compile flags are given ``release_gil`` here),
as the kernels in numba do: the compiled loops run on one core each, so the pipeline recognises
clusters on as many threads as there are cores (``kernels.threads``).
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
import time
import warnings
from pathlib import Path

os.environ["SORTBOT_KERNELS"] = "jit"  # before any kernel module: record numba's signatures

from sortbot.perception import kernels


def workload() -> None:
    """Every kernel a frame can call, at the argument types frames give it."""
    import numpy as np

    from sortbot.perception.grid import cell_candidates
    from sortbot.perception.matching import set_stats
    from sortbot.perception.models import load_models
    from sortbot.perception.pipeline import perceive, perceive_frames
    from sortbot.perception.pose import model_grid
    from sortbot.perception.warmup import synthetic_frame, warm_up
    from sortbot.sensor.pcd import PointCloud

    models = load_models()
    warm_up(models)
    frame = synthetic_frame()
    perceive_frames([frame, synthetic_frame(seed=1), synthetic_frame(seed=2)], models)
    perceive(frame, models, frame="camera")
    xyz = frame.points()  # what a PCD file gives: organized, then as a plain list
    perceive(PointCloud(xyz=xyz, rgb=frame.rgb), models, frame="camera")
    perceive(PointCloud(xyz=xyz.reshape(-1, 3), rgb=frame.rgb.reshape(-1, 3)), models, "camera")
    # what a database loaded afresh computes once per model (its cache keeps it after that)
    grid = model_grid(models[0].cloud)
    cell_candidates(grid.ordered, grid.cells, grid.gaps)
    set_stats(models[0].descriptors.astype(np.float64))  # a set given as float64


def _release_gil() -> None:
    """Make numba's ahead-of-time compiler wrap each export so that it releases the GIL (as
    ``njit(nogil=True)`` does): the kernels touch no Python object while they run."""
    import numba.pycc.compiler as pycc_compiler
    from numba.core.compiler import Flags

    class NoGilFlags(Flags):
        def __init__(self, *args: object, **kwargs: object) -> None:
            super().__init__(*args, **kwargs)  # type: ignore[no-untyped-call]
            setattr(self, "release_gil", True)  # noqa: B010 (numba types its options loosely)

    pycc_compiler.Flags = NoGilFlags  # type: ignore[attr-defined]


def build(folder: Path | None = None) -> Path:
    """Run :func:`workload` in numba, then compile its signatures; returns the module's path."""
    from numba.pycc.cc import CC

    _release_gil()

    if kernels.mode() != "jit":
        raise RuntimeError("the kernels must run in numba to be recorded")
    workload()
    name = kernels.module_name()
    out = folder or kernels.kernel_folder()
    out.mkdir(parents=True, exist_ok=True)
    cc = CC(name)  # type: ignore[no-untyped-call]
    cc.target_cpu = "host"  # built where it runs (the module's name has the processor in it)
    cc.verbose = False
    table: dict[str, dict[str, dict[str, str]]] = {}
    n = 0
    for qualname, dispatcher in sorted(kernels.dispatchers().items()):
        for sig in dispatcher.signatures:
            key = kernels.numba_type_key(sig)
            if key is None:
                continue
            export = f"k{n}"
            n += 1
            exporter = cc.export(export, dispatcher.overloads[sig].signature)  # type: ignore[no-untyped-call]
            exporter(dispatcher.py_func)
            table.setdefault(qualname, {"exports": {}})["exports"][key] = export
    with tempfile.TemporaryDirectory() as tmp:
        cc.output_dir = tmp
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # pycc's pending deprecation
            cc.compile()
        (built,) = Path(tmp).glob(f"{name}*")
        target = out / built.name
        table_path = out / f"{name}.json"
        part = table_path.with_name(f"{table_path.name}.{os.getpid()}")
        part.write_text(json.dumps(table, indent=1, sort_keys=True), encoding="utf-8")
        os.replace(part, table_path)
        staged = target.with_name(f"{target.name}.{os.getpid()}")
        shutil.copyfile(built, staged)
        os.replace(staged, target)
    return target


def main() -> int:
    start = time.perf_counter()
    print("compiling the perception kernels ahead of time (~2 min)", flush=True)
    try:
        path = build()
    except Exception as err:
        print(f"perception kernels: not compiled ahead of time ({err})", file=sys.stderr)
        return 1
    print(f"perception kernels compiled: {path} ({time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
