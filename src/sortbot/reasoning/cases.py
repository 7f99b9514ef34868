"""The case base (the paper's eqs. 1-2): cases as frames <Initial_state, Solution, Final_state>.

Cases live in human-editable JSON files under ``sortbot/data/cases/`` (one per language). Learned cases
go to a separate file, written atomically (temporary file + fsync + rename), so a crash never
leaves a half-written case base and the shipped basic cases are never modified.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sortbot import data_dir
from sortbot.datafile import read_json_object
from sortbot.reasoning.errors import CaseBaseError
from sortbot.reasoning.slots import SLOTS, TOPICS
from sortbot.reasoning.slots import Topic as Topic  # re-exported for older importers

ANSWER_KINDS = ("count", "list", "locate")
TARGETS = ("object", "destination", "home")
OPS = ("move", "open", "close", "home", "answer")


@dataclass(frozen=True)
class Step:
    """One action template of a solution: ``op`` at a target, ``dz`` metres above it."""

    op: str
    at: str = "object"
    dz: float = 0.0
    kind: str | None = None  # for op == "answer": count, list or locate

    def to_json(self) -> dict[str, Any]:
        if self.op == "answer":
            return {"op": "answer", "kind": self.kind}
        return {"op": self.op, "at": self.at, "dz": self.dz}


#: The paper's Section IV-A-1 sequence for one object: above it by 100 mm, open, down, close,
#: up, above the destination, open, home.
PICK_AND_PLACE = (
    Step("move", "object", 0.1),
    Step("open", "object", 0.1),
    Step("move", "object", 0.0),
    Step("close", "object", 0.0),
    Step("move", "object", 0.1),
    Step("move", "destination", 0.1),
    Step("open", "destination", 0.1),
    Step("home", "home", 0.0),
)


@dataclass(frozen=True)
class Case:
    """Eq. 2: ``Case_i = <Initial_state_i, Solution_i, Final_state_i>``."""

    id: str
    topic: Topic
    problem: str
    initial_state: Mapping[str, str]
    solution: tuple[Step, ...]
    final_state: Mapping[str, Any] = field(default_factory=dict)
    learned: bool = False
    #: When a learned case was stored (ISO 8601, UTC); None for basic cases.
    learned_at: str | None = None

    @property
    def num_isa(self) -> int:
        """Number of initial-state attributes (Section IV-A-3's num_ISA)."""
        return len(self.initial_state)

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "topic": self.topic,
            "problem": self.problem,
            "initial_state": dict(self.initial_state),
            "solution": [s.to_json() for s in self.solution],
            "final_state": dict(self.final_state),
        } | ({"learned_at": self.learned_at} if self.learned_at else {})


@dataclass(frozen=True)
class CaseFile:
    """The parsed content of one case-base file."""

    language: str
    home: tuple[float, float, float]
    cases: tuple[Case, ...]


def _step(raw: Any, where: str) -> Step:
    if not isinstance(raw, Mapping):
        raise CaseBaseError(f"{where}: a solution step must be an object")
    op = raw.get("op")
    if op not in OPS:
        raise CaseBaseError(f"{where}: 'op' must be one of {', '.join(OPS)}, got {op!r}")
    if op == "answer":
        kind = raw.get("kind")
        if kind not in ANSWER_KINDS:
            raise CaseBaseError(f"{where}: answer 'kind' must be one of {ANSWER_KINDS}")
        return Step(op=op, at="object", kind=kind)
    at = raw.get("at", "home" if op == "home" else "object")
    if at not in TARGETS:
        raise CaseBaseError(f"{where}: 'at' must be one of {', '.join(TARGETS)}, got {at!r}")
    dz = raw.get("dz", 0.0)
    if not isinstance(dz, int | float) or isinstance(dz, bool) or not -1.0 <= dz <= 1.0:
        raise CaseBaseError(f"{where}: 'dz' must be a number of metres in [-1, 1]")
    return Step(op=op, at=at, dz=float(dz))


def _case(raw: Any, where: str, learned: bool) -> Case:
    if not isinstance(raw, Mapping):
        raise CaseBaseError(f"{where}: a case must be an object")
    cid, topic, problem = raw.get("id"), raw.get("topic"), raw.get("problem")
    if not isinstance(cid, str) or not cid:
        raise CaseBaseError(f"{where}: 'id' must be a non-empty string")
    where = f"{where} (case {cid!r})"
    if topic not in TOPICS:
        raise CaseBaseError(f"{where}: 'topic' must be 'ask' or 'sort', got {topic!r}")
    if not isinstance(problem, str) or not problem.strip():
        raise CaseBaseError(f"{where}: 'problem' must be a non-empty sentence")
    state = raw.get("initial_state", {})
    if not isinstance(state, Mapping):
        raise CaseBaseError(f"{where}: 'initial_state' must be an object")
    for key, value in state.items():
        if key not in SLOTS:
            raise CaseBaseError(f"{where}: unknown slot {key!r} in initial_state")
        if not isinstance(value, str):
            raise CaseBaseError(f"{where}: slot {key!r} must have a string value")
    steps = raw.get("solution", [])
    if not isinstance(steps, list) or not steps:
        raise CaseBaseError(f"{where}: 'solution' must be a non-empty list of steps")
    solution = tuple(_step(s, f"{where} step {i + 1}") for i, s in enumerate(steps))
    final = raw.get("final_state", {})
    if not isinstance(final, Mapping):
        raise CaseBaseError(f"{where}: 'final_state' must be an object")
    when = raw.get("learned_at")
    if when is not None and not isinstance(when, str):
        raise CaseBaseError(f"{where}: 'learned_at' must be an ISO 8601 time string")
    return Case(cid, topic, problem.strip(), dict(state), solution, dict(final), learned, when)


def parse_case_file(raw: Any, source: str, learned: bool = False) -> CaseFile:
    """Validate the JSON content of a case file."""
    if not isinstance(raw, Mapping):
        raise CaseBaseError(f"{source}: a case file must be a JSON object")
    language = raw.get("language")
    if not isinstance(language, str) or not language:
        raise CaseBaseError(f"{source}: 'language' must name the language (en, zh)")
    home = raw.get("home", [0.0, 0.0, 0.789])
    if (
        not isinstance(home, list)
        or len(home) != 3
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in home)
    ):
        raise CaseBaseError(f"{source}: 'home' must be [x, y, z] in metres")
    cases_raw = raw.get("cases")
    if not isinstance(cases_raw, list):
        raise CaseBaseError(f"{source}: 'cases' must be a list")
    cases = tuple(_case(c, f"{source}: cases[{i}]", learned) for i, c in enumerate(cases_raw))
    ids = [c.id for c in cases]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise CaseBaseError(f"{source}: case ids are not unique: {', '.join(dupes)}")
    x, y, z = (float(v) for v in home)
    return CaseFile(language=language, home=(x, y, z), cases=cases)


def read_case_file(path: Path, learned: bool = False) -> CaseFile:
    raw = read_json_object(path, "case file", CaseBaseError)
    return parse_case_file(raw, str(path), learned)


def basic_case_path(lang: str) -> Path:
    return data_dir() / "cases" / f"{lang}.json"


def default_learned_path(lang: str) -> Path:
    """Where learned cases go unless told otherwise (``SORTBOT_LEARNED_DIR`` overrides)."""
    base = os.environ.get("SORTBOT_LEARNED_DIR") or os.path.join(
        os.environ.get("XDG_DATA_HOME") or os.path.expanduser("~/.local/share"), "sortbot"
    )
    return Path(base) / f"learned-{lang}.json"


def format_case_file(language: str, home: tuple[float, ...], cases: Iterable[Case]) -> str:
    """The JSON text of a case file (the format :func:`parse_case_file` reads)."""
    doc = {"language": language, "home": list(home), "cases": [c.to_json() for c in cases]}
    return json.dumps(doc, ensure_ascii=False, indent=2) + "\n"
