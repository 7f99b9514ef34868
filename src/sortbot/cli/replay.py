"""``sortbot replay FILE.mcap [--lang en|zh]``: the recording's frames and utterances through
perception and dialogue again; prints each difference from the recorded run (contracts §4).
Exit 0 when there is none, 1 when something differs."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from sortbot.cli.errors import fail
from sortbot.language.registry import LANGUAGES


def add_parser(sub: Any) -> None:
    p = sub.add_parser("replay", help="re-run a recording through perception and dialogue")
    p.add_argument("recording", type=Path, help="an MCAP file from --record")
    p.add_argument("--lang", default="en", choices=sorted(LANGUAGES), help="dialogue language")


def run(args: argparse.Namespace) -> int:
    from sortbot.nodes.errors import NodesError
    from sortbot.nodes.record import read_recording
    from sortbot.nodes.replay import replay

    try:
        items = list(read_recording(args.recording))
        report = replay(items, {"lang": args.lang})
    except NodesError as err:
        return fail("sortbot replay", err)
    for line in report.differences:
        print(f"differs: {line}")
    verdict = "no differences" if report.same else f"{len(report.differences)} differences"
    print(f"replayed {report.frames} frames and {report.turns} robot turns: {verdict}")
    return 0 if report.same else 1
