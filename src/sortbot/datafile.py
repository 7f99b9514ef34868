"""Reading and writing the project's files (JSON, maps, learned cases), one way everywhere.

Every reader caps the bytes it reads rather than trusting the size the file system reports:
``/dev/zero``, a FIFO or a file in ``/proc`` report a size of 0 and never end. Every writer is
atomic: a temporary ``.NAME.*.tmp`` next to the target, fsynced, renamed over it; a symlink is
written through (its target is replaced, the link stays) and an existing file keeps its mode.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import json
import os
import stat
import tempfile
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any, TypeVar

#: Default cap for a human-editable data file (case bases, lexicons, learned cases).
MAX_DATA_BYTES = 64 * 1024 * 1024


def read_bytes_capped(path: Path, cap: int, what: str, error: Callable[[str], Exception]) -> bytes:
    """At most ``cap`` bytes of ``path``; a larger file, or any OS problem, is ``error``.

    >>> read_bytes_capped(Path("/dev/zero"), 16, "map", ValueError)
    Traceback (most recent call last):
    ValueError: /dev/zero: map is larger than 16 bytes
    """
    try:
        # Non-blocking open: a FIFO nobody writes to reads as empty instead of hanging; reads
        # then block as usual (a pipe being written, ``<(command)``, is read to its end).
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
        os.set_blocking(fd, True)
        with os.fdopen(fd, "rb") as handle:
            if stat.S_ISDIR(os.fstat(fd).st_mode):
                raise IsADirectoryError(21, "Is a directory", str(path))
            data = handle.read(cap + 1)
    except FileNotFoundError:
        raise error(f"{path}: {what} not found (no such file)") from None
    except IsADirectoryError:
        raise error(f"{path}: is a directory, not a {what}") from None
    except OSError as err:
        raise error(f"{path}: cannot read {what} ({err.strerror or err})") from None
    if len(data) > cap:
        raise error(f"{path}: {what} is larger than {cap} bytes")
    return data


def read_json_object(
    path: Path, what: str, error: Callable[[str], Exception], cap: int = MAX_DATA_BYTES
) -> Mapping[str, Any]:
    """The JSON object in ``path``; any problem is ``error`` naming the file and ``what`` it is.

    >>> read_json_object(Path("/nonexistent.json"), "case file", ValueError)
    Traceback (most recent call last):
    ValueError: /nonexistent.json: case file not found (no such file)
    """
    return parse_json_object(read_bytes_capped(path, cap, what, error), str(path), what, error)


def parse_json_object(
    data: bytes, source: str, what: str, error: Callable[[str], Exception]
) -> Mapping[str, Any]:
    """The JSON object in ``data`` (UTF-8); a problem is ``error`` naming ``source``."""
    try:
        raw = json.loads(data.decode("utf-8"))
    except UnicodeDecodeError as err:
        raise error(f"{source}: {what} is not UTF-8 text (byte {err.start})") from None
    except json.JSONDecodeError as err:
        raise error(f"{source}: malformed JSON at line {err.lineno}: {err.msg}") from None
    except RecursionError:
        raise error(f"{source}: {what} is nested too deeply") from None
    if not isinstance(raw, Mapping):
        raise error(f"{source}: a {what} must be a JSON object")
    return raw


def nearest_folder(path: Path) -> Path:
    """``path`` itself or its nearest ancestor that exists (where a new file's folders start)."""
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


def cannot_write_in(folder: Path) -> str | None:
    """Why no file can be created in ``folder`` (None if one can), found by trying.

    ``os.access`` says yes to root on a read-only mount or ``/proc``; only creating a file tells.

    >>> cannot_write_in(Path("/proc")) is not None
    True
    """
    try:
        fd, tmp = tempfile.mkstemp(prefix=".sortbot-probe.", suffix=".tmp", dir=folder)
    except OSError as err:
        return f"{folder}: {err.strerror or err}"
    os.close(fd)
    os.unlink(tmp)
    return None


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """A temporary path next to ``path`` to write; renamed over ``path`` when the block ends
    without error (a new file gets 0666 less the umask, an existing one keeps its mode),
    removed otherwise. For writers that take a file name (a plot, an npz)."""
    target = Path(os.path.realpath(path))
    target.parent.mkdir(parents=True, exist_ok=True)
    try:
        mode = stat.S_IMODE(target.stat().st_mode)
    except FileNotFoundError:
        mode = 0o666 & ~umask()
    fd, name = tempfile.mkstemp(
        prefix=f".{target.name}.", suffix=f".tmp{target.suffix}", dir=target.parent
    )
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)
    _fsync_dir(target.parent)  # the rename itself survives a power cut


def write_bytes_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically, fsynced (the module's rules)."""
    with atomic_path(path) as tmp, tmp.open("wb") as handle:
        handle.write(data)
        handle.flush()
        os.fsync(handle.fileno())


def write_text_atomic(path: Path, text: str) -> None:
    """Write UTF-8 ``text`` to ``path`` atomically (the module's rules)."""
    write_bytes_atomic(path, text.encode("utf-8"))


T = TypeVar("T")


#: Cache files kept per cache (one per key: checkouts and releases side by side).
KEPT_CACHES = 4


def cached(
    path: Path,
    key: str,
    load: Callable[[bytes, str], T | None],
    build: Callable[[], T],
    dump: Callable[[T, str], bytes],
) -> T:
    """What ``build`` makes, kept in a cache file named after ``path`` under ``key``: read back
    when ``load`` finds it current (None: stale or damaged, it is then built again), else built
    and written for next time, atomically and at best (without a cache folder it still works,
    just slower next time).

    The key also names the source of the module that defines ``build``: a changed builder (a new
    release, or two checkouts sharing one cache folder) builds its own file instead of reading
    one an older builder made from the same data. Each key has a file of its own
    (``STEM-DIGEST.SUFFIX``), so two checkouts sharing the folder each keep theirs instead of
    rebuilding in turn; the oldest beyond :data:`KEPT_CACHES` are removed.
    """
    key = f"{key}-{_source_hash(build.__code__.co_filename)}"
    own = keyed_path(path, key)
    with contextlib.suppress(OSError):
        found = load(own.read_bytes(), key)
        if found is not None:
            return found
    made = build()
    with contextlib.suppress(OSError):
        write_bytes_atomic(own, dump(made, key))
        _prune(path, own)
    return made


def keyed_path(path: Path, key: str) -> Path:
    """The cache file of ``key`` among those named after ``path``."""
    digest = hashlib.sha1(key.encode("utf-8")).hexdigest()[:12]
    return path.with_name(f"{path.stem}-{digest}{path.suffix}")


def cache_files(path: Path) -> list[Path]:
    """The keyed cache files named after ``path`` (:func:`cached`)."""
    return sorted(path.parent.glob(f"{path.stem}-*{path.suffix}"))


def _prune(path: Path, own: Path) -> None:
    """Remove the oldest of ``path``'s keyed cache files beyond the kept number (and ``path``
    itself, the one file an older release used)."""
    siblings = [p for p in cache_files(path) if p != own]
    siblings.sort(key=lambda p: p.stat().st_mtime, reverse=True)
    for old in [path, *siblings[KEPT_CACHES - 1 :]]:
        with contextlib.suppress(OSError):
            old.unlink()


@functools.cache
def _source_hash(filename: str) -> str:
    try:
        return hashlib.sha1(Path(filename).read_bytes()).hexdigest()[:12]
    except OSError:
        return "unknown"


def umask() -> int:
    """The process's umask."""
    # Read, not set-and-restore: os.umask would change it for every thread for a moment.
    try:
        for line in Path("/proc/self/status").read_text(encoding="ascii").splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    return 0o022


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
