"""``sortbot eval FILE.jsonl``: the paper's Table II on evaluation episodes (contracts §3-4)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tqdm import tqdm

from sortbot.dialogue.errors import DialogueError
from sortbot.eval.episodes import read_episodes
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


def run(args: argparse.Namespace) -> int:
    try:
        episodes, bad = read_episodes(args.file)
    except EvalError as err:
        print(f"sortbot eval: {err}", file=sys.stderr)
        return 2
    for b in bad:
        print(f"sortbot eval: {args.file}:{b.line}: skipped: {b.message}", file=sys.stderr)
    res = Resources()
    usable = []
    for ep in episodes:
        try:
            res.scene(ep.scene)
            res.language(ep.lang)
            usable.append(ep)
        except (SceneError, LanguageError) as err:
            print(f"sortbot eval: {args.file}:{ep.line}: skipped: {err}", file=sys.stderr)
    if not usable:
        print(f"sortbot eval: {args.file}: no usable episode", file=sys.stderr)
        return 2
    try:
        if args.similarity:
            return _similarity(args, usable, res)
        return _table(args, usable, res)
    except (CaseBaseError, DialogueError, LanguageError) as err:
        print(f"sortbot eval: {err}", file=sys.stderr)
        return 2


def _similarity(args: argparse.Namespace, episodes: list, res: Resources) -> int:  # type: ignore[type-arg]
    with tqdm(
        total=sum(1 for e in episodes if e.case),
        disable=args.quiet,
        desc="similarity",
        file=sys.stderr,
    ) as bar:
        results = similarity_test(episodes, res, bar.update)
    if not results:
        print("sortbot eval: no episode names its basic case ('case' field)", file=sys.stderr)
        return 2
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
        }
        write_text_atomic(args.json, json.dumps(doc, ensure_ascii=False, indent=1) + "\n")
    return 0


def _table(args: argparse.Namespace, episodes: list, res: Resources) -> int:  # type: ignore[type-arg]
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
        }
        write_text_atomic(args.json, json.dumps(doc, ensure_ascii=False, indent=1) + "\n")
    if args.plot:
        plot_table(results, args.plot, title=f"Table II on {args.file.name}")
    return 0
