"""Benchmark: the end-to-end time of one scripted run of the paper's example dialogue
(Section IV-F) through the whole loop — camera, perception, dialogue, planning, the simulated
arm, the camera again — next to the same dialogue on the ground-truth map alone (the
reference in this same run), printed as a ratio, with the time of each stage.

``--first-run`` instead times a fresh ``sortbot run`` process from its start to the greeting
(issue 9 §3: <= 10 s after the README's setup, whose warm-up filled the kernel cache), next to
the same interpreter only importing the robot (the reference in this run).

    python bench/loop_bench.py [--lang en|zh] [--rounds 3] [--first-run]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tqdm import tqdm

from sortbot import data_dir
from sortbot.dialogue.session import Session
from sortbot.language.lexicon import Lexicon
from sortbot.language.registry import load_language
from sortbot.perception.models import load_models
from sortbot.reasoning.learning import CaseBase
from sortbot.robot import Robot
from sortbot.scene import read_map

#: The user's side of the paper's dialogue (Section IV-F), one copy for the tests and benchmarks.
PAPER: dict[str, list[str]] = json.loads(
    (Path(__file__).parent.parent / "data" / "eval" / "paper_dialogue.json").read_text("utf-8")
)


#: What a run imports before it can start (the robot, its simulator, perception's kernels).
IMPORTS = "from sortbot.robot import Robot; import sortbot.cli.run, sortbot.robot.robot"


def _to_greeting(lang: str) -> float:
    """Seconds from starting ``python -m sortbot run`` to its greeting on standard output."""
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "quit.txt"
        script.write_text("quit\n")
        cmd = [sys.executable, "-m", "sortbot", "run", "--lang", lang, "--no-learn"]
        t = time.perf_counter()
        p = subprocess.Popen(
            [*cmd, "--script", str(script)],
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            text=True,
        )
        assert p.stdout is not None
        greeted = None
        for line in p.stdout:
            if greeted is None and line.startswith("Robot:"):
                greeted = time.perf_counter() - t
        p.wait()
    if greeted is None:
        raise SystemExit("sortbot run never greeted")
    return greeted


def first_run(lang: str, rounds: int) -> int:
    imports = []
    greetings = []
    for _ in tqdm(range(rounds), desc="fresh processes", file=sys.stderr):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", IMPORTS], check=True)
        imports.append(time.perf_counter() - t)
        greetings.append(_to_greeting(lang))
    g, i = statistics.median(greetings), statistics.median(imports)
    print(f"first sortbot run ({lang}) to its greeting, median of {rounds} fresh processes:")
    print(
        f"  {g:.1f} s (target <= 10 s); Python importing what it needs alone {i:.1f} s: x{g / i:.1f}"
    )
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lang", default="en", choices=sorted(PAPER))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--first-run", action="store_true", help="time a fresh run to its greeting")
    args = ap.parse_args()
    if args.first_run:
        return first_run(args.lang, args.rounds)
    lexicon = Lexicon.load()
    language = load_language(args.lang, lexicon)
    cases = CaseBase.load(language)
    models = load_models()
    truth = read_map(data_dir() / "scenes" / "platform.xml")
    stages: dict[str, list[float]] = {
        k: [] for k in ("world", "perception", "dialogue", "execution", "total")
    }
    reference: list[float] = []
    placed = 0
    for _ in tqdm(range(args.rounds), desc="scripted runs", file=sys.stderr):
        t0 = time.perf_counter()
        session = Session(truth, language, cases, lexicon=lexicon, learn=False)
        for line in PAPER[args.lang]:
            session.step(line)
        reference.append(time.perf_counter() - t0)

        start = time.perf_counter()
        robot = Robot(truth, language, cases, models, lexicon, learn=False)
        with robot:  # builds the world and the arm, then takes the first look
            first = robot.last_look.perception_s
            stages["world"].append(time.perf_counter() - start - first)
            perception, dialogue, execution = first, 0.0, 0.0
            for line in PAPER[args.lang]:
                t = time.perf_counter()
                reply = robot.talk(line)
                dialogue += time.perf_counter() - t
                if reply.act == "execute" and reply.intention is not None:
                    t = time.perf_counter()
                    acted = robot.act(reply.intention)
                    execution += time.perf_counter() - t
                    placed += len(acted.outcome.placed) if acted.outcome is not None else 0
                    t = time.perf_counter()
                    robot.look()
                    perception += time.perf_counter() - t
            stages["perception"].append(perception)
            stages["dialogue"].append(dialogue)
            stages["execution"].append(execution)
        stages["total"].append(time.perf_counter() - start)

    med = {k: statistics.median(v) for k, v in stages.items()}
    ref = statistics.median(reference)
    print(f"\nThe paper's dialogue ({args.lang}), {args.rounds} runs, medians in seconds")
    for k in ("world", "perception", "dialogue", "execution", "total"):
        print(f"  {k:<11} {med[k]:8.3f}")
    print(f"  reference (same dialogue on the ground-truth map, no simulator): {ref:.4f}")
    print(f"  ratio whole loop / dialogue alone: x{med['total'] / ref:.0f}")
    print(f"  apples placed in the right basket: {placed}/{2 * args.rounds}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
