"""``sortbot cases [--lang en|zh] [--learned STORE] [--json]``: what the robot learned;
``sortbot cases remove ID [--learned STORE]``: forget one case (contracts §4).

``--learned`` names the same store as in ``chat`` and ``run``; without it, the per-user store of
``--lang``. Given a store and no ``--lang``, the store's own language is used.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from sortbot.cli.errors import CommandFailed
from sortbot.datafile import parse_json_object, read_bytes_capped
from sortbot.language.registry import LANGUAGES
from sortbot.reasoning.cases import Case, default_learned_path
from sortbot.reasoning.errors import CaseBaseError
from sortbot.reasoning.store import MAX_STORE_BYTES, LearnedStore


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("cases", help="list or remove the cases the robot learned")
    _store_options(p, argparse.SUPPRESS)
    p.add_argument("--json", action="store_true", help='print {"cases": [...]} (contracts §4)')
    actions = p.add_subparsers(dest="cases_command", metavar="{list,remove}")
    listing = actions.add_parser("list", help="list the learned cases (the default)")
    _store_options(listing, argparse.SUPPRESS)
    listing.add_argument("--json", action="store_true", default=argparse.SUPPRESS)
    remove = actions.add_parser("remove", help="remove one learned case")
    remove.add_argument("id", help="the case's id, as the list shows it (e.g. learned-3)")
    _store_options(remove, argparse.SUPPRESS)


def _store_options(p: argparse.ArgumentParser, default: Any) -> None:
    # The sub-actions' defaults are SUPPRESS so that they never hide what was given before them.
    p.add_argument("--lang", choices=sorted(LANGUAGES), default=default, help="case language")
    p.add_argument("--learned", type=Path, default=default, help="learned-case store")


def run(args: argparse.Namespace) -> int:
    store = open_store(getattr(args, "learned", None), getattr(args, "lang", None))
    try:
        if args.cases_command == "remove":
            if not store.remove(args.id):
                ids = ", ".join(c.id for c in store.read()) or "none"
                raise CommandFailed(f"{store.path}: no learned case {args.id!r} (ids: {ids})")
            print(f"removed {args.id} from {store.path}")
            return 0
        cases = store.read()
    except CaseBaseError as err:
        raise CommandFailed(str(err)) from None
    if getattr(args, "json", False):
        doc = {"cases": [case_json(c) for c in cases]}
        print(json.dumps(doc, ensure_ascii=False, indent=1))
        return 0
    if not cases:
        print(f"no learned cases in {store.path}")
    for c in cases:
        slots = ", ".join(f"{k}={v}" for k, v in c.initial_state.items())
        print(f"{c.id}\t{c.learned_at or '-'}\t{c.topic}\t{c.problem}\t{slots}")
    return 0


def open_store(path: Path | None, lang: str | None) -> LearnedStore:
    """The store ``--learned``/``--lang`` name; its language is read from it if not given."""
    if path is None:
        return LearnedStore(default_learned_path(lang or "en"), lang or "en")
    if lang is None:
        lang = _language_of(path)
    return LearnedStore(path, lang)


def _language_of(path: Path) -> str:
    if not path.exists():
        return "en"
    try:
        raw = parse_json_object(
            read_bytes_capped(path, MAX_STORE_BYTES, "learned-case file", CaseBaseError),
            str(path),
            "learned-case file",
            CaseBaseError,
        )
    except CaseBaseError as err:
        raise CommandFailed(str(err)) from None
    lang = raw.get("language")
    if lang not in LANGUAGES:
        raise CommandFailed(f"{path}: 'language' must be one of {', '.join(sorted(LANGUAGES))}")
    return str(lang)


def case_json(case: Case) -> dict[str, Any]:
    """One case as ``sortbot cases --json`` lists it (contracts §4)."""
    return {
        "id": case.id,
        "problem": case.problem,
        "slots": dict(case.initial_state),
        "learned_at": case.learned_at,
        "topic": case.topic,
        "final_state": dict(case.final_state),
    }
