"""The perception kernels: numba functions, and the same functions compiled ahead of time.

Every kernel is declared ``@kernel`` (``@kernel(parallel=True)`` for one whose loops use
``prange``) instead of ``@numba.njit``. A numba kernel costs a fresh process ~1 s before its
first frame is done, even from numba's on-disk cache: importing numba (~0.4 s), initialising
its typing and target registries on the first dispatch (~0.3 s), then loading each cached kernel
(5-55 ms each, ~25 of them). So ``python -m sortbot.perception.aot`` (``scripts/setup.sh``) runs
the pipeline in numba on a synthetic scene, records every signature each kernel was called with,
and compiles exactly those, with numba's ahead-of-time compiler, into one extension module in
the kernel cache folder (:mod:`~sortbot.perception.numba_env`), named by a digest of the kernels'
sources (and numpy's and Python's versions): a source edited since makes it stale, and it is
then not used.

How a kernel runs, decided once per process when the first kernel module is imported:

- the compiled module matches the sources (and ``SORTBOT_KERNELS`` is not ``jit``): each
  kernel is a :class:`Kernel` calling the compiled function of its arguments' exact types;
  numba is not imported at all. Its loops run on one core (the ahead-of-time compiler has no
  ``prange``). Arguments of a type never compiled (a new caller) switch every kernel to numba
  (:func:`use_jit`), once, and the call goes on there: slower to start, never wrong;
- otherwise (not built, stale, or ``SORTBOT_KERNELS=jit``): numba's ``njit`` as before, loaded
  from numba's cache, loops on all cores.

The compiled module's argument check is numba's: it tells arrays apart by item size only, so an
int64 array would pass for a float64 one. :func:`type_key` is therefore exact (dtype, rank,
layout, writability for arrays; the numba type of each scalar), and a key the module does not
have goes to numba.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import platform
import sys
import threading
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any, TypeVar, overload

import numpy as np

#: ``jit``: always numba's JIT; anything else (default ``auto``): the compiled module if current.
MODE_ENV = "SORTBOT_KERNELS"
#: The modules that declare kernels: their sources name the compiled module (a kernel declared
#: in a module not listed here is refused, so that an edit to it cannot go unnoticed).
KERNEL_MODULES = (
    "cluster",
    "front",
    "geometry",
    "grid",
    "iss",
    "linalg",
    "lrf",
    "matching",
    "neighbourhood",
    "normals",
    "plane",
    "pose",
    "preprocess",
    "shot",
    "unionfind",
    "verify",
)
_PACKAGE = "sortbot.perception"
_HERE = Path(__file__).resolve().parent

F = TypeVar("F", bound=Callable[..., Any])

#: ``prange`` for kernel loops: numba's in numba (set by :func:`_choose_mode`, on import),
#: ``range`` when the compiled module runs them (their Python bodies never run then).
prange: Any = range


class Kernel:
    """A kernel in a process that runs the compiled module: calls the compiled function of the
    arguments' types, or numba's dispatcher once :func:`use_jit` has switched (after which the
    modules' names are rebound to the dispatchers themselves)."""

    def __init__(self, func: Callable[..., Any], parallel: bool, table: dict[str, Any]) -> None:
        self.py_func = func
        self.parallel = parallel
        self.table = table
        self.dispatcher: Any = None
        self.__name__ = func.__name__
        self.__qualname__ = func.__qualname__
        self.__module__ = func.__module__
        self.__doc__ = func.__doc__
        self.__wrapped__ = func

    def __call__(self, *args: Any) -> Any:
        if self.dispatcher is None:
            compiled = self.table.get(type_key(args))
            if compiled is not None:
                return compiled(*args)
            _fallen_back.append(f"{self.__module__}.{self.__qualname__}({type_key(args)})")
            use_jit()
        return self.dispatcher(*args)


class _State:
    def __init__(self) -> None:
        self.mode: str | None = None  # "aot" or "jit", decided on the first kernel
        self.module: Any = None  # the compiled extension module
        self.table: dict[str, dict[str, str]] = {}  # kernel -> type key -> exported name
        self.kernels: list[Kernel] = []
        self.dispatchers: dict[str, Any] = {}  # "module.qualname" -> numba dispatcher
        self.lock = threading.RLock()


_state = _State()
_fallen_back: list[str] = []


def fallbacks() -> list[str]:
    """The calls whose argument types the compiled module lacked (each switched to numba)."""
    return list(_fallen_back)


def mode() -> str:
    """``aot`` (the compiled module runs the kernels) or ``jit`` (numba)."""
    return _state.mode or "jit"


#: At most this many threads recognise a frame's clusters side by side (``threads``).
MAX_THREADS = 8
#: Caps those threads (``1``: one cluster after another), e.g. on a machine whose cores are
#: busy with other work, where a second thread only adds its hand-overs.
THREADS_ENV = "SORTBOT_THREADS"


def threads() -> int:
    """How many threads may run kernels side by side: the cores this process may use (at most
    ``MAX_THREADS``, and at most ``SORTBOT_THREADS`` when that is a positive number) when the
    compiled module runs them (its loops run on one core each and release the GIL, ``aot``); 1
    in numba, whose kernels spread their own loops over the cores (``prange``) and whose
    parallel launches are not all safe from several threads at once."""
    if mode() != "aot":
        return 1
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    raw = os.environ.get(THREADS_ENV, "")
    cap = int(raw) if raw.isdigit() and int(raw) > 0 else MAX_THREADS
    return max(1, min(cores, MAX_THREADS, cap))


@overload
def kernel(func: F) -> F: ...
@overload
def kernel(*, parallel: bool = False) -> Callable[[F], F]: ...
def kernel(func: Any = None, *, parallel: bool = False) -> Any:
    """Declare a kernel: ``numba.njit(cache=True, nogil=True, parallel=parallel)`` or its
    compiled counterpart (module docstring)."""

    def declare(f: Any) -> Any:
        short = f.__module__.rpartition(".")[2]
        if f.__module__ != f"{_PACKAGE}.{short}" or short not in KERNEL_MODULES:
            raise RuntimeError(f"kernel {f.__qualname__} declared outside KERNEL_MODULES")
        with _state.lock:
            if _state.mode == "jit":
                dispatcher = _njit(f, parallel)
                _state.dispatchers[f"{f.__module__}.{f.__qualname__}"] = dispatcher
                return dispatcher
            name = f"{f.__module__}.{f.__qualname__}"
            table = {
                key: getattr(_state.module, export)
                for key, export in _state.table.get(name, {}).items()
            }
            k = Kernel(f, parallel, table)
            _state.kernels.append(k)
            return k

    return declare if func is None else declare(func)


def _njit(f: Any, parallel: bool) -> Any:
    import numba

    return numba.njit(cache=True, nogil=True, parallel=parallel)(f)


def use_jit() -> None:
    """Run every kernel in numba from now on (loaded from numba's cache, loops on all cores):
    each :class:`Kernel` gets its dispatcher and every name the perception modules bound to a
    kernel (and ``prange``) is rebound, so that numba compiling one kernel finds the others."""
    global prange
    with _state.lock:
        if _state.mode == "jit":
            return
        import numba

        for k in _state.kernels:
            k.dispatcher = _njit(k.py_func, k.parallel)
            _state.dispatchers[f"{k.__module__}.{k.__qualname__}"] = k.dispatcher
        prange = numba.prange
        by_id = {id(k): k for k in _state.kernels}
        for name, module in list(sys.modules.items()):
            if module is None or not name.startswith(_PACKAGE):
                continue
            space = vars(module)
            for attr, value in list(space.items()):
                if id(value) in by_id and isinstance(value, Kernel):
                    space[attr] = value.dispatcher
                elif attr == "prange" and value is range:
                    space[attr] = numba.prange
        _state.mode = "jit"


# --- which module, where -------------------------------------------------------------------


def _sources_digest() -> str:
    """What the compiled module must have been built from: the kernel modules' sources, this
    file, numpy's and Python's versions and the machine."""
    h = hashlib.sha256()
    for name in (*KERNEL_MODULES, "kernels", "aot"):  # aot: how it is compiled (GIL-free)
        h.update(name.encode())
        h.update((_HERE / f"{name}.py").read_bytes())
    h.update(f"{np.__version__} {sys.version} {platform.machine()} {_cpu()}".encode())
    return h.hexdigest()[:16]


def _cpu() -> str:
    """The processor's instruction set extensions (the module is compiled for this one)."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.startswith(("flags", "Features")):
                    return hashlib.sha256(line.encode()).hexdigest()[:12]
    except OSError:
        pass
    return platform.processor()


def module_name() -> str:
    """The compiled module's name for the sources as they are now."""
    return f"_sortbot_kernels_{_sources_digest()}"


def kernel_folder() -> Path:
    """Where the compiled module lives: numba's cache folder (``numba_env.configure``), else
    the package's ``__pycache__``."""
    from sortbot.perception import numba_env

    chosen = numba_env.configure()
    env = os.environ.get(numba_env.ENV)
    return Path(env) if env else (chosen or _HERE / "__pycache__")


def _suffix() -> str:
    import importlib.machinery

    return importlib.machinery.EXTENSION_SUFFIXES[0]


def _choose_mode() -> None:
    global prange
    _load_compiled()
    if _state.mode == "jit":
        import numba

        prange = numba.prange


def _load_compiled() -> None:
    _state.mode = "jit"
    if os.environ.get(MODE_ENV, "auto") == "jit":
        return
    name = module_name()
    folder = kernel_folder()
    path, table_path = folder / f"{name}{_suffix()}", folder / f"{name}.json"
    if not (path.exists() and table_path.exists()):
        return
    try:
        spec = importlib.util.spec_from_file_location(name, path)
        if spec is None or spec.loader is None:
            return
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        recorded = json.loads(table_path.read_text(encoding="utf-8"))
    except (ImportError, OSError, ValueError):
        return  # unreadable or built for something else: numba's cache serves
    _state.module = module
    _state.table = {k: dict(v["exports"]) for k, v in recorded.items()}
    _state.mode = "aot"


# --- argument types --------------------------------------------------------------------------

_SCALARS = {float: "float64", int: "int64", bool: "bool"}
_DTYPES: dict[np.dtype[Any], str] = {}  # dtype -> numba's name ('?': not one numba takes)


def _dtype_name(dt: np.dtype[Any]) -> str:
    name = _DTYPES.get(dt)
    if name is None:
        ok = dt.isnative and dt.kind in "biuf"
        name = _DTYPES[dt] = dt.name if ok else "?"
    return name


def type_key(args: Iterable[Any]) -> str:
    """The exact numba type of each argument, as a string (arrays: dtype, rank, layout C/F/A,
    ``r`` when read-only); ``?`` for a type the compiled module never takes."""
    parts = []
    for a in args:
        t = type(a)
        if t is np.ndarray:
            part = _array_key(a)
            if part == "?":
                return "?"
            parts.append(part)
        elif t in _SCALARS:
            parts.append(_SCALARS[t])
        elif a is None:
            parts.append("none")
        elif isinstance(a, np.generic):
            dt = _dtype_name(a.dtype)
            if dt == "?":
                return "?"
            parts.append(dt)
        elif t is tuple:
            parts.append(f"({type_key(a)})")
        else:
            return "?"
    return ",".join(parts)


#: An array's part of :func:`type_key` by (dtype, rank, C, F, writeable, aligned): a kernel
#: call spelled its arrays' keys out each time (~3 us an array, ~250 calls a frame).
_ARRAY_KEYS: dict[tuple[Any, ...], str] = {}


def _array_key(a: np.ndarray[Any, Any]) -> str:
    f = a.flags
    k = (a.dtype, a.ndim, f.c_contiguous, f.f_contiguous, f.writeable, f.aligned)
    part = _ARRAY_KEYS.get(k)
    if part is None:
        dt = _dtype_name(a.dtype)
        if not f.aligned or dt == "?":
            part = "?"
        else:
            layout = "C" if f.c_contiguous else "F" if f.f_contiguous else "A"
            part = f"{dt}{a.ndim}{layout}{'' if f.writeable else 'r'}"
        _ARRAY_KEYS[k] = part
    return part


def numba_type_key(types_: Sequence[Any]) -> str | None:
    """:func:`type_key` of numba argument types (None: a type not taken from Python)."""
    from numba.core import types

    parts = []
    for ty in types_:
        if isinstance(ty, types.Array):
            if not ty.aligned or ty.layout not in "CFA":
                return None
            parts.append(f"{ty.dtype}{ty.ndim}{ty.layout}{'r' if not ty.mutable else ''}")
        elif isinstance(ty, types.Boolean):
            parts.append("bool")
        elif isinstance(ty, types.NoneType):
            parts.append("none")
        elif isinstance(ty, types.Integer | types.Float):
            parts.append(str(ty))
        elif isinstance(ty, types.BaseTuple):
            inner = numba_type_key(list(getattr(ty, "types", ())))
            if inner is None:
                return None
            parts.append(f"({inner})")
        else:
            return None
    return ",".join(parts)


def dispatchers() -> dict[str, Any]:
    """Each kernel's numba dispatcher in a numba process (``module.qualname`` -> dispatcher)."""
    return dict(_state.dispatchers)


_choose_mode()  # on import: before a kernel module takes ``prange``
