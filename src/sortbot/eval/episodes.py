"""Evaluation episodes (contracts §3): one JSON object per line."""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from sortbot.datafile import MAX_DATA_BYTES, read_bytes_capped
from sortbot.eval.errors import EvalError


@dataclass(frozen=True)
class Expect:
    act: Literal["sort", "inform"]
    count: int | None = None
    from_ids: frozenset[int] = frozenset()
    to: int | None = None
    objects: frozenset[int] | None = None


@dataclass(frozen=True)
class Episode:
    id: str
    lang: str
    dataset: int
    scene: Path
    say: str
    answers: Mapping[str, str]
    expect: Expect
    case: str | None = None
    line: int = 0
    extra: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class BadLine:
    line: int
    message: str


def _ids(value: Any, what: str) -> frozenset[int]:
    if not isinstance(value, list) or not all(
        isinstance(i, int) and not isinstance(i, bool) for i in value
    ):
        raise EvalError(f"'{what}' must be a list of object ids")
    return frozenset(value)


def _expect(raw: Any) -> Expect:
    if not isinstance(raw, Mapping):
        raise EvalError("'expect' must be an object")
    act = raw.get("act")
    count = raw.get("count")
    if count is not None and (not isinstance(count, int) or isinstance(count, bool) or count < 0):
        raise EvalError("'expect.count' must be a non-negative integer")
    if act == "sort":
        to = raw.get("to")
        if count is None or not isinstance(to, int) or isinstance(to, bool):
            raise EvalError("a sort expectation needs 'count', 'from' and 'to'")
        return Expect("sort", count, _ids(raw.get("from"), "expect.from"), to)
    if act == "inform":
        if "objects" in raw:
            return Expect("inform", objects=_ids(raw["objects"], "expect.objects"))
        if count is None:
            raise EvalError("an inform expectation needs 'count' or 'objects'")
        return Expect("inform", count)
    raise EvalError(f"'expect.act' must be 'sort' or 'inform', got {act!r}")


def parse_episode(raw: Any, folder: Path, line: int) -> Episode:
    if not isinstance(raw, Mapping):
        raise EvalError("an episode must be a JSON object")
    for key, kind in (("id", str), ("lang", str), ("scene", str), ("say", str)):
        if not isinstance(raw.get(key), kind) or not raw[key]:
            raise EvalError(f"'{key}' must be a non-empty string")
    dataset = raw.get("dataset")
    if dataset not in (1, 2, 3, 4) or isinstance(dataset, bool):
        raise EvalError(f"'dataset' must be 1, 2, 3 or 4, got {dataset!r}")
    answers = raw.get("answers", {})
    if not isinstance(answers, Mapping) or not all(
        isinstance(k, str) and isinstance(v, str) for k, v in answers.items()
    ):
        raise EvalError("'answers' must map slot names to strings")
    case = raw.get("case")
    known = {"id", "lang", "dataset", "scene", "say", "answers", "expect", "case"}
    return Episode(
        id=raw["id"],
        lang=raw["lang"],
        dataset=int(dataset),
        scene=(folder / raw["scene"]).resolve(),
        say=raw["say"],
        answers=dict(answers),
        expect=_expect(raw.get("expect")),
        case=case if isinstance(case, str) else None,
        line=line,
        extra={k: v for k, v in raw.items() if k not in known},
    )


def read_episodes(path: Path) -> tuple[list[Episode], list[BadLine]]:
    """All good episodes of a JSONL file, and the bad lines with their line numbers."""
    data = read_bytes_capped(path, MAX_DATA_BYTES, "episode file", EvalError)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise EvalError(f"{path}: not UTF-8 text (byte {err.start})") from None
    good: list[Episode] = []
    bad: list[BadLine] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            good.append(parse_episode(json.loads(line), path.parent, number))
        except json.JSONDecodeError as err:
            bad.append(BadLine(number, f"malformed JSON ({err.msg} at column {err.colno})"))
        except RecursionError:
            bad.append(BadLine(number, "JSON nested too deeply"))
        except EvalError as err:
            bad.append(BadLine(number, str(err)))
    return good, bad
