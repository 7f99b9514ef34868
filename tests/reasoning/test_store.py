"""The learned-case store: shared by concurrent sessions, nothing lost under kill -9."""

from __future__ import annotations

import itertools
import json
import os
import random
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from sortbot.language.base import Language
from sortbot.language.registry import load_language
from sortbot.reasoning.cases import PICK_AND_PLACE, Case
from sortbot.reasoning.errors import CaseBaseError
from sortbot.reasoning.learning import CaseBase
from sortbot.reasoning.store import LearnedStore

SRC = str(Path(__file__).resolve().parents[2] / "src")


def draft(problem: str) -> Case:
    return Case("", "sort", problem, {"Obj_name": "lemon"}, PICK_AND_PLACE)


def stray(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


@pytest.fixture(scope="module")
def english() -> Language:
    return load_language("en")


def test_an_existing_learned_file_stays_valid(tmp_path: Path) -> None:
    # A file of the format written before the store (no learned_at) is read and extended.
    old = tmp_path / "learned-en.json"
    case: dict[str, object] = {
        "id": "learned-1",
        "topic": "sort",
        "problem": "chuck a lemon",
        "initial_state": {},
    }
    case["solution"] = [s.to_json() for s in PICK_AND_PLACE]
    old.write_text(json.dumps({"language": "en", "cases": [case]}), encoding="utf-8")
    store = LearnedStore(old, "en")
    assert store.check() is None
    added = store.add(draft("toss two lemons"))
    assert added.id == "learned-2" and added.learned_at and added.learned_at.endswith("Z")
    assert [c.id for c in store.read()] == ["learned-1", "learned-2"]
    assert store.read()[0].learned_at is None


def test_refusals_and_memory_fallback(tmp_path: Path, english: Language) -> None:
    zh = tmp_path / "zh.json"
    zh.write_text('{"language": "zh", "cases": []}', encoding="utf-8")
    with pytest.raises(CaseBaseError, match="in 'zh', not 'en'"):
        CaseBase.load(english, learned_path=zh)
    assert zh.read_text(encoding="utf-8") == '{"language": "zh", "cases": []}'

    ro = tmp_path / "ro.json"
    ro.write_text('{"language": "en", "cases": []}', encoding="utf-8")
    ro.chmod(0o444)
    with pytest.raises(CaseBaseError, match="read-only"):
        CaseBase.load(english, learned_path=ro)
    with pytest.raises(CaseBaseError, match="read-only"):
        LearnedStore(ro, "en").add(draft("toss a lemon"))
    assert ro.stat().st_mode & 0o777 == 0o444

    for bad in (Path("/dev/zero"), tmp_path):
        with pytest.raises(CaseBaseError, match=r"not a regular file|is a directory"):
            CaseBase.load(english, learned_path=bad)

    # A folder that cannot be written: said once at start, then learning stays in memory.
    told: list[str] = []
    nowhere = Path("/proc/sortbot/learned-en.json")
    cases = CaseBase.load(english, learned_path=nowhere, on_problem=told.append)
    assert len(told) == 1 and "stays in memory" in told[0]
    case = cases.retain("sort", "toss a lemon", {"Obj_name": "lemon"}, PICK_AND_PLACE, {})
    assert case.id == "learned-1" and case in cases.index.cases and len(told) == 1


def test_symlink_written_through_and_mode_kept(tmp_path: Path) -> None:
    real = tmp_path / "real.json"
    real.write_text('{"language": "en", "cases": []}', encoding="utf-8")
    real.chmod(0o640)
    link = tmp_path / "link.json"
    link.symlink_to(real)
    LearnedStore(link, "en").add(draft("toss a lemon"))
    assert link.is_symlink() and [c.problem for c in LearnedStore(real, "en").read()] == [
        "toss a lemon"
    ]
    assert real.stat().st_mode & 0o777 == 0o640


def test_another_sessions_cases_are_seen_without_restart(tmp_path: Path, english: Language) -> None:
    path = tmp_path / "learned-en.json"
    a = CaseBase.load(english, learned_path=path)
    b = CaseBase.load(english, learned_path=path)
    learned = b.retain("sort", "toss the lemon", {"Obj_name": "lemon"}, PICK_AND_PLACE, {})
    assert learned in a.index.cases  # a's next turn sees it
    mine = a.retain("sort", "hurl a lemon", {"Obj_name": "lemon"}, PICK_AND_PLACE, {})
    assert mine.id == "learned-2" and {c.id for c in b.index.cases if c.learned} == {
        "learned-1",
        "learned-2",
    }
    assert LearnedStore(path, "en").remove("learned-1")
    assert learned not in a.index.cases and mine in a.index.cases  # a removal is seen too
    # A store someone broke is never overwritten: said once, the session goes on in memory.
    told: list[str] = []
    c = CaseBase.load(english, learned_path=path, on_problem=told.append)
    path.write_text("{broken", encoding="utf-8")
    c.retain("sort", "fling a lemon", {"Obj_name": "lemon"}, PICK_AND_PLACE, {})
    assert path.read_text(encoding="utf-8") == "{broken" and len(told) == 1


def test_a_killed_writers_temporary_file_is_swept(tmp_path: Path) -> None:
    path = tmp_path / "learned-en.json"
    (tmp_path / ".learned-en.json.abc123.tmp").write_text('{"langu', encoding="utf-8")
    assert LearnedStore(path, "en").check() is None
    assert stray(tmp_path) == []


_LEARNER = textwrap.dedent(
    """
    import sys
    from pathlib import Path
    from sortbot.language.registry import load_language
    from sortbot.reasoning.cases import PICK_AND_PLACE
    from sortbot.reasoning.learning import CaseBase
    path, who, n = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
    cases = CaseBase.load(load_language("en"), learned_path=path)
    print("ready", flush=True)
    sys.stdin.readline()  # both sessions start learning together
    for i in range(n):
        c = cases.retain("sort", f"{who} tosses lemon {i}", {"Obj_name": "lemon"},
                         PICK_AND_PLACE, {})
        print(c.id, flush=True)
    """
)


@pytest.mark.slow
def test_two_concurrent_sessions_learning_50_each_keep_all_100(tmp_path: Path) -> None:
    path = tmp_path / "learned-en.json"
    env = {**os.environ, "PYTHONPATH": SRC}
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", _LEARNER, str(path), who, "50"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            env=env,
        )
        for who in ("a", "b")
    ]
    for p in procs:
        assert p.stdout is not None and p.stdout.readline() == "ready\n"
    for p in procs:
        assert p.stdin is not None
        p.stdin.write("go\n")
        p.stdin.flush()
    outs = [p.communicate(timeout=120)[0].split() for p in procs]
    assert all(p.returncode == 0 for p in procs)
    stored = LearnedStore(path, "en").read()
    assert len(stored) == 100 and len({c.id for c in stored}) == 100
    assert {c.problem for c in stored} == {f"{w} tosses lemon {i}" for w in "ab" for i in range(50)}
    assert sorted(outs[0] + outs[1]) == sorted(c.id for c in stored)  # each told its own id
    assert stray(tmp_path) == []


def _write_until_killed(path: Path, tag: str, out: int) -> None:
    """A child's life: store cases one after another; each id is written once it is stored."""
    try:
        store = LearnedStore(path, "en")
        store.check()
        os.write(out, b"ready\n")
        for i in itertools.count(1):
            case = store.add(draft(f"{tag} toss {i}"))
            os.write(out, case.id.encode() + b"\n")  # confirmed: add returned, it is on disk
    finally:
        os._exit(1)


@pytest.mark.slow
def test_kill_9_in_a_loop_of_100_runs_loses_no_confirmed_case(tmp_path: Path) -> None:
    path = tmp_path / "learned-en.json"
    rng = random.Random(9)
    confirmed: set[str] = set()
    swept = 0
    for run in range(100):
        read, write = os.pipe()
        pid = os.fork()  # a fresh interpreter per run would cost ~0.5 s of start-up each
        if pid == 0:
            os.close(read)
            _write_until_killed(path, f"run{run}", write)
        os.close(write)
        with os.fdopen(read, "rb") as child:
            assert child.readline() == b"ready\n"
            time.sleep(rng.uniform(0.0, 0.08))  # somewhere among the writes, often inside one
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            confirmed |= {line.decode() for line in child.read().split()}
        swept += bool(stray(tmp_path))
        stored = {c.id for c in LearnedStore(path, "en").read()}  # valid after every kill
        assert confirmed <= stored, confirmed - stored
    assert LearnedStore(path, "en").check() is None
    assert stray(tmp_path) == []  # what a killed writer left is gone at the next start
    assert confirmed, "no write finished before a kill: the loop tested nothing"
    print(f"kill -9 x100: {len(confirmed)} confirmed cases kept, {swept} killed mid-write")
