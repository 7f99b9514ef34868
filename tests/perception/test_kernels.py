"""The kernels compiled ahead of time: exact argument types, the same maps as numba's, and a
switch to numba (never a wrong call) for argument types the compiled module lacks."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sortbot.perception import kernels

ROOT = Path(__file__).resolve().parents[2]


def _arguments() -> list[tuple[object, ...]]:
    a = np.arange(12, dtype=np.float64).reshape(3, 4)
    frozen = a.copy()
    frozen.setflags(write=False)
    return [
        (a, 1.0, 2),
        (a.astype(np.float32), np.float32(1.0), True),
        (np.asfortranarray(a), a[:, ::2], a[0]),
        (np.arange(5), np.arange(5, dtype=np.int32), np.zeros(3, np.bool_), np.zeros(2, np.uint8)),
        (frozen, None, (a[0], 0.5, np.arange(3))),
        (np.int64(3), np.float64(0.25), np.bool_(False)),
    ]


def test_type_keys_are_numbas_types() -> None:
    from numba import typeof

    for args in _arguments():
        assert kernels.type_key(args) == kernels.numba_type_key([typeof(a) for a in args])  # type: ignore[no-untyped-call]


def test_types_the_compiled_module_cannot_take_have_no_key() -> None:
    big_endian = np.arange(3, dtype=">f8")
    assert kernels.type_key((big_endian,)) == "?"
    assert kernels.type_key(([1.0, 2.0],)) == "?"  # a list: numba's reflected list
    assert kernels.type_key((np.zeros(2, np.complex128),)) == "?"


def test_a_kernel_outside_the_kernel_modules_is_refused() -> None:
    def stray(x: float) -> float:
        return x

    with pytest.raises(RuntimeError, match="KERNEL_MODULES"):
        kernels.kernel(stray)


def test_small_svd_and_least_squares_are_numpys() -> None:
    from sortbot.perception.linalg import det3, lstsq_small, svd_small

    rng = np.random.default_rng(0)
    for trial in range(200):
        n = 3 + trial % 2
        a = rng.normal(size=(n, n))
        if trial % 5 == 0:
            a[:, -1] = 2 * a[:, 0]  # rank deficient
        u, s, vt = svd_small(a)
        assert np.allclose(u @ np.diag(s) @ vt, a, atol=1e-12)
        assert np.allclose(s, np.linalg.svd(a)[1], atol=1e-12)
        assert np.allclose(u.T @ u, np.eye(n), atol=1e-12)
        assert np.allclose(vt @ vt.T, np.eye(n), atol=1e-12)
        b = rng.normal(size=n)
        if trial % 5:
            assert np.allclose(lstsq_small(a, b), np.linalg.lstsq(a, b, rcond=None)[0])
        if n == 3:
            assert abs(det3(a) - np.linalg.det(a)) < 1e-12


def _run(code: str, mode: str) -> dict[str, object]:
    env = {**os.environ, kernels.MODE_ENV: mode, "PYTHONPATH": str(ROOT / "src")}
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env
    ).stdout
    result: dict[str, object] = json.loads(out.strip().splitlines()[-1])
    return result


_PERCEIVE = """
import json, sys
from sortbot.perception import kernels
from sortbot.perception.models import load_models
from sortbot.perception.pipeline import perceive
from sortbot.perception.warmup import synthetic_frame
m = perceive(synthetic_frame(), load_models()).map
print(json.dumps({"mode": kernels.mode(), "numba": "numba" in sys.modules,
    "scipy": any(name.startswith("scipy") for name in sys.modules),
    "numpy.ma": "numpy.ma" in sys.modules,
    "fallbacks": kernels.fallbacks(),
    "objects": [(o.name, o.color, o.x, o.y, o.z, o.size) for o in m]}))
"""


def _compiled() -> bool:
    name = kernels.module_name()
    return (kernels.kernel_folder() / f"{name}.json").exists()


@pytest.mark.skipif(not _compiled(), reason="run python -m sortbot.perception.aot first")
def test_the_compiled_kernels_give_numbas_map_without_numba() -> None:
    aot = _run(_PERCEIVE, "auto")
    jit = _run(_PERCEIVE, "jit")
    assert aot["mode"] == "aot" and not aot["numba"] and aot["fallbacks"] == []
    assert not aot["scipy"]  # no LAPACK or BLAS call in a kernel (they import scipy.linalg)
    assert not aot["numpy.ma"]  # np.unique imports it (~40 ms of a first frame): arrays.unique
    assert jit["mode"] == "jit" and jit["numba"]
    assert aot["objects"] == jit["objects"] and jit["objects"]


@pytest.mark.skipif(not _compiled(), reason="run python -m sortbot.perception.aot first")
def test_arguments_never_compiled_switch_to_numba() -> None:
    code = """
import json
import numpy as np
from sortbot.perception import kernels
from sortbot.perception.front import pass_through_pixels
depth = np.array([[0.1, 0.5], [np.nan, 2.0]])  # float64: the module has float32 depth only
before = kernels.mode()
idx = pass_through_pixels(depth, 0.3, 3.0)
print(json.dumps({"before": before, "after": kernels.mode(), "idx": idx.tolist(),
    "fallbacks": len(kernels.fallbacks())}))
"""
    out = _run(code, "auto")
    assert out == {"before": "aot", "after": "jit", "idx": [1, 3], "fallbacks": 1}


@pytest.mark.parametrize(
    ("cores", "cap", "expected"),
    [
        (6, None, 6),  # a thread per core
        (12, None, kernels.MAX_THREADS),  # at most MAX_THREADS
        (6, "2", 2),  # SORTBOT_THREADS caps them
        (6, "1", 1),
        (2, "4", 2),  # the cap is no more than a cap
        (6, "0", 6),  # not a positive number: no cap
        (6, "many", 6),
    ],
)
def test_threads_are_the_cores_under_both_caps(
    monkeypatch: pytest.MonkeyPatch, cores: int, cap: str | None, expected: int
) -> None:
    monkeypatch.setattr(kernels, "mode", lambda: "aot")
    monkeypatch.setattr(os, "sched_getaffinity", lambda _pid: set(range(cores)), raising=False)
    if cap is None:
        monkeypatch.delenv(kernels.THREADS_ENV, raising=False)
    else:
        monkeypatch.setenv(kernels.THREADS_ENV, cap)
    assert kernels.threads() == expected


def test_numba_kernels_run_on_one_thread(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(kernels, "mode", lambda: "jit")
    monkeypatch.setenv(kernels.THREADS_ENV, "4")
    assert kernels.threads() == 1
