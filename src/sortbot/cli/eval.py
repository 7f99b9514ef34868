"""``sortbot eval FILE.jsonl``: the paper's Table II on evaluation episodes (contracts §3-4)."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from sortbot.cli.errors import CommandFailed, ExitCode, warn
from sortbot.cli.outputs import atomic_path, check_output_file, check_outputs_differ
from sortbot.dialogue.errors import DialogueError
from sortbot.eval.episodes import Episode, read_episodes
from sortbot.eval.errors import EvalError
from sortbot.eval.runner import (
    MECHANISMS,
    Resources,
    rates,
    repeats,
    run_episodes,
    turns_per_correct,
)
from sortbot.eval.similarity import similarity_test
from sortbot.eval.table import format_table, plot_table
from sortbot.language.errors import LanguageError
from sortbot.reasoning.errors import CaseBaseError
from sortbot.scene.errors import SceneError
from sortbot.scene.xml_io import write_text_atomic


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("eval", help="reproduce the paper's Table II on episodes")
    p.add_argument("file", type=Path, help="episodes, one JSON object per line (contracts §3)")
    p.add_argument(
        "--mechanism", default="all", choices=[*MECHANISMS, "all"], help="which mechanism(s)"
    )
    p.add_argument("--json", type=Path, help="write rates and every transcript here")
    p.add_argument("--plot", type=Path, help="write a grouped bar chart (PNG) here")
    p.add_argument(
        "--similarity", action="store_true", help="run the Section V retrieval test instead"
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")


NAME = "sortbot eval"


#: What the plot may be written as (matplotlib picks the format from the suffix).
PLOT_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg")


def run(args: argparse.Namespace) -> int:
    if args.plot is not None and args.plot.suffix.lower() not in PLOT_SUFFIXES:
        raise CommandFailed(f"{args.plot}: the plot is written as {', '.join(PLOT_SUFFIXES)}")
    for out, what in ((args.json, "JSON results"), (args.plot, "plot")):
        if out is not None:
            check_output_file(out, what)
    check_outputs_differ(args.json, args.plot)
    try:
        episodes, bad = read_episodes(args.file)
    except EvalError as err:
        raise CommandFailed(str(err)) from None
    skipped = [Skipped(b.line, None, b.message) for b in bad]
    res = Resources()
    usable, skipped_here = usable_episodes(episodes, res)
    skipped = sorted([*skipped, *skipped_here], key=lambda s: s.line)
    if not usable:  # one line: nothing was run, the first reason says what is wrong
        first = f"; line {skipped[0].line}: {skipped[0].reason}" if skipped else ""
        raise CommandFailed(f"{args.file}: no usable episode ({len(skipped)} skipped{first})")
    for s in skipped:
        warn(NAME, f"{args.file}:{s.line}: skipped: {s.reason}")
    try:
        if args.similarity:
            code = _similarity(args, usable, res, skipped)
        else:
            code = _table(args, usable, res, skipped)
    except (CaseBaseError, DialogueError, LanguageError) as err:
        raise CommandFailed(str(err), ExitCode.FAILED) from None
    if skipped and code == 0:
        # The others' results are printed and written; the input still had bad lines (§4).
        warn(NAME, f"{args.file}: {len(skipped)} episode lines skipped, {len(usable)} scored")
        return ExitCode.BAD_INPUT
    return code


@dataclass(frozen=True)
class Skipped:
    """An episode line not scored, and why (counted apart from the failures)."""

    line: int
    id: str | None
    reason: str

    def to_json(self) -> dict[str, object]:
        return {"line": self.line, "id": self.id, "reason": self.reason}


def usable_episodes(episodes: list[Episode], res: Resources) -> tuple[list[Episode], list[Skipped]]:
    """The episodes that can be scored: their scene and language load, their id is the first
    of its kind, and the ids their expectation names are objects of their scene."""
    usable: list[Episode] = []
    skipped: list[Skipped] = []
    first: dict[str, int] = {}
    for ep in episodes:
        try:
            scene = res.scene(ep.scene)
            res.language(ep.lang)
        except (SceneError, LanguageError) as err:
            skipped.append(Skipped(ep.line, ep.id, str(err)))
            continue
        if ep.id in first:
            reason = f"duplicate episode id {ep.id!r} (first on line {first[ep.id]})"
            skipped.append(Skipped(ep.line, ep.id, reason))
            continue
        first[ep.id] = ep.line
        named = set(ep.expect.from_ids) | set(ep.expect.objects or ())
        if ep.expect.to is not None:
            named.add(ep.expect.to)
        absent = sorted(named - {o.id for o in scene})
        if absent:
            reason = f"expected ids {absent} are not objects of {ep.scene.name}"
            skipped.append(Skipped(ep.line, ep.id, reason))
            continue
        usable.append(ep)
    return usable, skipped


def _similarity(
    args: argparse.Namespace, episodes: list[Episode], res: Resources, skipped: list[Skipped]
) -> int:
    with tqdm(
        total=sum(1 for e in episodes if e.case),
        disable=args.quiet,
        desc="similarity",
        file=sys.stderr,
    ) as bar:
        results = similarity_test(episodes, res, bar.update)
    if not results:
        raise CommandFailed("no episode names its basic case ('case' field)")
    print("Similarity test (Section V): retrieval returns the paraphrased basic case")
    for lang in sorted({r.episode.lang for r in results}):
        group = [r for r in results if r.episode.lang == lang]
        ok = sum(r.correct for r in group)
        print(f"  {lang}: {ok}/{len(group)} = {ok / len(group) * 100:.2f}%   (paper: 86.81%)")
    for r in results:
        if not r.correct:
            print(f"  miss {r.episode.id}: {r.episode.say!r} -> {r.got} (wanted {r.expected})")
    if args.json:
        doc = {
            "similarity": {
                lang: sum(r.correct for r in results if r.episode.lang == lang)
                / len([r for r in results if r.episode.lang == lang])
                for lang in sorted({r.episode.lang for r in results})
            },
            "episodes": [
                {
                    "id": r.episode.id,
                    "expected": r.expected,
                    "got": r.got,
                    "similarity": round(r.similarity, 4),
                }
                for r in results
            ],
            "skipped": [s.to_json() for s in skipped],
        }
        write_text_atomic(args.json, json.dumps(doc, ensure_ascii=False, indent=1) + "\n")
    return 0


def _table(
    args: argparse.Namespace, episodes: list[Episode], res: Resources, skipped: list[Skipped]
) -> int:
    mechanisms = list(MECHANISMS) if args.mechanism == "all" else [args.mechanism]
    with tqdm(
        total=len(episodes) * len(mechanisms), disable=args.quiet, desc="episodes", file=sys.stderr
    ) as bar:
        results = run_episodes(episodes, mechanisms, res, bar.update)
    print(format_table(results))
    if args.json:
        doc = {
            "rates": {m: rates(rs) for m, rs in results.items()},
            "turns_per_correct": {m: turns_per_correct(rs) for m, rs in results.items()},
            "repeats": {m: repeats(rs) for m, rs in results.items()},
            "episodes": [r.to_json(m) for m, rs in results.items() for r in rs],
            "skipped": [s.to_json() for s in skipped],
        }
        write_text_atomic(args.json, json.dumps(doc, ensure_ascii=False, indent=1) + "\n")
    if skipped:
        print(f"skipped (not scored): {len(skipped)} episode lines")
    if args.plot:
        with atomic_path(args.plot) as tmp:
            plot_table(results, tmp, title=f"Table II on {args.file.name}")
    return 0
