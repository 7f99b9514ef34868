"""The learned-case store: one case file (the JSON of ``data/cases/``) that every session of a
user shares, safely.

Several sessions may learn at once (two chats, a run, the web console). Every change is a
locked read–merge–write: under an exclusive lock (``flock`` on ``.NAME.lock`` next to the file)
the file as it is now is read, the change is applied to that, and the result is written to a
temporary file in the same folder, fsynced and renamed over the store. So no session's case is
lost, a kill -9 at any moment leaves either the old or the new complete file, and a temporary
file a killed writer left behind is removed by the next writer (it holds the lock: nobody else
is writing). Readers need no lock, the rename is atomic; one ``stat`` tells a session that
another one changed the store, so their cases are used from its next turn on.

A symlink is written through (the link stays); a read-only file is refused, not replaced.

>>> import tempfile
>>> from sortbot.reasoning.cases import Step
>>> folder = Path(tempfile.mkdtemp())
>>> store = LearnedStore(folder / "learned-en.json", "en")
>>> case = store.add(Case("", "ask", "what is there?", {}, (Step("answer", kind="list"),)))
>>> case.id, [c.problem for c in store.read()]
('learned-1', ['what is there?'])
>>> store.remove("learned-1"), store.read()
(True, ())
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import stat
from collections.abc import Iterator
from dataclasses import replace
from datetime import UTC, datetime
from pathlib import Path

from sortbot.datafile import MAX_DATA_BYTES, cannot_write_in, nearest_folder, parse_json_object
from sortbot.reasoning.cases import Case, format_case_file, parse_case_file
from sortbot.reasoning.errors import CaseBaseError
from sortbot.scene.xml_io import write_text_atomic

#: Largest learned-case file read (10,000 learned cases are about 5 MB).
MAX_STORE_BYTES = MAX_DATA_BYTES
DEFAULT_HOME = (0.0, 0.0, 0.789)
_LEARNED_ID = re.compile(r"learned-(\d+)")

Signature = tuple[int, int, int, int]  # device, inode, size, mtime (ns): "the file changed"


class LearnedStore:
    """The learned cases of one language in one file (``path``; a symlink is followed)."""

    def __init__(
        self, path: Path, lang: str, home: tuple[float, float, float] = DEFAULT_HOME
    ) -> None:
        self.path = path
        self.target = Path(os.path.realpath(path))
        self.lang = lang
        self.home = home
        self._seen: Signature | None = None

    # -- start ----------------------------------------------------------------------------------
    def check(self) -> str | None:
        """Check the store before a session starts.

        Raises :class:`CaseBaseError` for a store that must not be used (not a regular file,
        read-only, malformed, of another language); returns a sentence when the store can be
        read but not written (learning then stays in memory); None when all is well.
        """
        try:
            st: os.stat_result | None = self.target.stat()
        except FileNotFoundError:
            st = None
        except OSError as err:
            raise CaseBaseError(
                f"{self.path}: cannot use the learned-case file ({err.strerror})"
            ) from None
        if st is not None:
            if stat.S_ISDIR(st.st_mode):
                raise CaseBaseError(f"{self.path}: is a directory, not a learned-case file")
            if not stat.S_ISREG(st.st_mode):
                raise CaseBaseError(f"{self.path}: is not a regular file (a learned-case file is)")
            self._refuse_read_only(st)
            self.read()  # malformed or of another language: refused here, before any turn
        problem = self._unwritable_folder()
        if problem is None and self._stale():
            with self._locked():  # sweeps what a killed writer left
                pass
        return problem

    def _refuse_read_only(self, st: os.stat_result) -> None:
        if not st.st_mode & 0o222 or not os.access(self.target, os.W_OK):
            raise CaseBaseError(
                f"{self.path}: the learned-case file is read-only; make it writable "
                "or name another with --learned"
            )

    def _unwritable_folder(self) -> str | None:
        folder = nearest_folder(self.target.parent)
        why = f"{folder} is not a folder" if not folder.is_dir() else cannot_write_in(folder)
        if why is None:
            return None
        return (
            f"{self.path}: cannot store learned cases there ({why}); "
            "what I learn stays in memory for this session"
        )

    # -- reading --------------------------------------------------------------------------------
    def read(self) -> tuple[Case, ...]:
        """The cases in the store now (none if it does not exist yet)."""
        try:
            fd = os.open(self.target, os.O_RDONLY | os.O_CLOEXEC | os.O_NONBLOCK)
        except FileNotFoundError:
            self._seen = None
            return ()
        except OSError as err:
            raise CaseBaseError(
                f"{self.path}: cannot read learned cases ({err.strerror})"
            ) from None
        with os.fdopen(fd, "rb") as handle:
            st = os.fstat(fd)
            if not stat.S_ISREG(st.st_mode):
                raise CaseBaseError(f"{self.path}: is not a regular file (a learned-case file is)")
            data = handle.read(MAX_STORE_BYTES + 1)
        if len(data) > MAX_STORE_BYTES:
            raise CaseBaseError(f"{self.path}: learned-case file is larger than {MAX_STORE_BYTES}")
        raw = parse_json_object(data, str(self.path), "learned-case file", CaseBaseError)
        found = parse_case_file(raw, str(self.path), learned=True)
        if found.language != self.lang:
            raise CaseBaseError(
                f"{self.path}: these learned cases are in {found.language!r}, not "
                f"{self.lang!r}: name the {self.lang} file with --learned, or use --lang "
                f"{found.language}"
            )
        self._seen = _signature(st)
        return found.cases

    def changed(self) -> bool:
        """Whether the file differs from what :meth:`read` last saw (one ``stat``)."""
        try:
            now: Signature | None = _signature(self.target.stat())
        except OSError:
            now = None
        return now != self._seen

    # -- changes (locked read-merge-write) ------------------------------------------------------
    def add(self, draft: Case, taken: frozenset[str] = frozenset()) -> Case:
        """Store ``draft`` as a new case with the next free id and the time; returns it."""
        with self._locked():
            cases = self.read()
            case = replace(
                draft, id=next_learned_id(cases, taken), learned=True, learned_at=now_iso()
            )
            self._write((*cases, case))
        return case

    def remove(self, case_id: str) -> bool:
        """Remove one case; False if the store has no case ``case_id``."""
        if not any(c.id == case_id for c in self.read()):
            return False  # nothing to change: not even a lock file is made
        with self._locked():
            cases = self.read()
            kept = tuple(c for c in cases if c.id != case_id)
            if len(kept) == len(cases):
                return False
            self._write(kept)
        return True

    def _write(self, cases: tuple[Case, ...]) -> None:
        try:
            write_text_atomic(self.target, format_case_file(self.lang, self.home, cases))
            self._seen = _signature(self.target.stat())
        except OSError as err:
            raise CaseBaseError(
                f"{self.path}: cannot write learned cases ({err.strerror or err})"
            ) from None

    def _stale(self) -> list[Path]:
        """Temporary files a killed writer of this store left (``write_text_atomic``'s)."""
        folder = self.target.parent
        return (
            list(folder.glob(f".{glob_escape(self.target.name)}.*.tmp")) if folder.is_dir() else []
        )

    @contextlib.contextmanager
    def _locked(self) -> Iterator[None]:
        folder = self.target.parent
        try:
            folder.mkdir(parents=True, exist_ok=True)
            fd = os.open(
                folder / f".{self.target.name}.lock", os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666
            )
        except OSError as err:
            raise CaseBaseError(
                f"{self.path}: cannot lock the learned-case file ({err.strerror or err})"
            ) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
            with contextlib.suppress(FileNotFoundError):
                self._refuse_read_only(self.target.stat())  # replacing it would defeat that
            for stale in self._stale():
                stale.unlink(missing_ok=True)  # a killed writer's; we hold the lock
            yield
        finally:
            os.close(fd)


def next_learned_id(cases: tuple[Case, ...], taken: frozenset[str] = frozenset()) -> str:
    """``learned-N`` with N above every learned id so far (a removed id is never reused).

    >>> next_learned_id(())
    'learned-1'
    """
    numbers = [int(m.group(1)) for c in cases if (m := _LEARNED_ID.fullmatch(c.id))]
    n = max(numbers, default=0) + 1
    while f"learned-{n}" in taken:
        n += 1
    return f"learned-{n}"


def glob_escape(name: str) -> str:
    """``name`` with glob's special characters matched literally."""
    return re.sub(r"([*?\[])", r"[\1]", name)


def _signature(st: os.stat_result) -> Signature:
    return (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns)


def now_iso() -> str:
    """The time now, UTC, to the second: ``2026-12-16T18:50:00Z``."""
    return datetime.now(UTC).isoformat(timespec="seconds").replace("+00:00", "Z")
