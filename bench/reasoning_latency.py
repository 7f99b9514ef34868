"""Benchmark: per-turn latency of the dialogue with 15 basic cases vs a case base grown to
10,000 cases, the time from ``sortbot chat`` start to its greeting, and a session's peak memory.

Both case-base sizes run in this same process on the same turns, so the printed ratio is
robust to a noisy machine. Targets (issue 2): p99 < 10 ms at 15 cases, < 50 ms at 10,000;
greeting <= 2 s; peak resident memory <= 400 MB.

Each turn is timed twice: wall time (what a user waits) and the thread's CPU time (the work
the turn does). On a loaded machine the two part in the tail: a turn the kernel preempts
waits for the other processes' time slices (~10 ms each at a load of 7 on two cores), which no
change to the code shortens; the number of turns preempted (involuntary context switches) is
printed. After every turn a fixed reference computation (no sortbot code, the same work in
every commit) is timed the same way: its own wall p99 shows the machine's tail for 0.4 ms of
work, and the turns' CPU time is printed as a ratio of its CPU p50 (a wall-time ratio is not:
whether either p99 falls on a preempted run flips it). The 15-case base runs ``--repeat`` times per round so
its p99 is read from over a thousand turns.

    python bench/reasoning_latency.py [--lang en|zh] [--cases 10000] [--rounds 20] [--repeat 5]
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import random
import resource
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

from tqdm import tqdm

from sortbot import data_dir
from sortbot.dialogue.session import Session
from sortbot.language.registry import load_language
from sortbot.reasoning.cases import PICK_AND_PLACE, Case
from sortbot.reasoning.learning import CaseBase
from sortbot.scene import read_map

#: The user's side of the paper's dialogue (Section IV-F), one copy for the tests and benchmarks.
PAPER: dict[str, list[str]] = json.loads(
    (Path(__file__).parent.parent / "data" / "eval" / "paper_dialogue.json").read_text("utf-8")
)
DIALOGUES = {
    "en": [
        PAPER["en"],
        [
            "put one small red apple into the left basket",
            "the one on the right",
            "no, the right basket",
            "yes",
        ],
        ["where is the big red apple?", "put it in the bin", "the left one", "yes"],
        ["could you please move all the red apples over to the left basket", "yes"],
    ],
    "zh": [
        PAPER["zh"],
        ["拿一个小红苹果放到左边的篮子里", "右边的那个", "不对，右边的篮子", "是的"],
        ["大红苹果在哪里？", "把所有红苹果都放进左边的篮子里", "是的"],
    ],
}
FRUIT = {
    "en": ["apple", "lemon", "pear", "orange", "peach", "plum", "banana", "mango"],
    "zh": ["苹果", "柠檬", "梨", "橙子", "桃子", "李子", "香蕉", "芒果"],
}
COLOR = {
    "en": ["red", "green", "yellow", "orange", "purple"],
    "zh": ["红", "绿", "黄", "橙色", "紫色"],
}
SIZE = {"en": ["big", "small", ""], "zh": ["大", "小", ""]}
VERB = {
    "en": ["put", "move", "place", "drop", "take", "grab", "bring", "set"],
    "zh": ["把", "将", "帮我把", "请把"],
}
PLACE = {"en": ["left", "right"], "zh": ["左边", "右边"]}
DEST = {"en": ["basket", "box", "bin", "tray", "bowl"], "zh": ["篮子", "盒子", "桶", "托盘", "碗"]}
NUM = {"en": ["one", "two", "three", "all the"], "zh": ["一个", "两个", "三个", "所有的"]}
CANON_FRUIT = ["apple", "lemon", "pear", "orange", "peach", "plum", "banana", "mango"]
CANON_COLOR = ["red", "green", "yellow", "orange", "purple"]
CANON_DEST = ["basket", "box", "bin", "tray", "bowl"]


def grown_cases(lang: str, n: int, seed: int = 7) -> list[Case]:
    """``n`` distinct synthetic sorting cases, as many learned cases would look."""
    rng = random.Random(seed)
    template = PICK_AND_PLACE
    out: list[Case] = []
    seen: set[str] = set()
    while len(out) < n:
        f, c, s, v, p, d, q = (
            rng.randrange(len(x))
            for x in (
                FRUIT[lang],
                COLOR[lang],
                SIZE[lang],
                VERB[lang],
                PLACE[lang],
                DEST[lang],
                NUM[lang],
            )
        )
        extra = rng.randrange(1000)
        if lang == "en":
            text = (
                f"{VERB[lang][v]} {NUM[lang][q]} {SIZE[lang][s]} {COLOR[lang][c]} "
                f"{FRUIT[lang][f]}s into the {PLACE[lang][p]} {DEST[lang][d]} number {extra}"
            )
        else:
            text = (
                f"{VERB[lang][v]}{NUM[lang][q]}{SIZE[lang][s]}{COLOR[lang][c]}{FRUIT[lang][f]}"
                f"放到{PLACE[lang][p]}的{DEST[lang][d]}里{extra}号"
            )
        text = " ".join(text.split())
        if text in seen:
            continue
        seen.add(text)
        state = {
            "Obj_name": CANON_FRUIT[f],
            "Obj_color": CANON_COLOR[c],
            "Des_name": CANON_DEST[d],
            "Des_location": ["left", "right"][p],
            "Obj_qty": ["1", "2", "3", "all"][q],
        }
        if s < 2:
            state["Obj_size"] = ["big", "small"][s]
        out.append(Case(f"grown-{len(out)}", "sort", text, state, template, {}, learned=True))
    return out


@dataclass
class Timings:
    """Per-run wall and CPU seconds, and how many runs the kernel preempted."""

    wall: list[float] = field(default_factory=list)
    cpu: list[float] = field(default_factory=list)
    preempted: int = 0

    def __iadd__(self, other: Timings) -> Timings:
        self.wall += other.wall
        self.cpu += other.cpu
        self.preempted += other.preempted
        return self


def _switches() -> int:
    """Involuntary context switches of this thread so far (the kernel ran another process)."""
    who = getattr(resource, "RUSAGE_THREAD", resource.RUSAGE_SELF)
    return resource.getrusage(who).ru_nivcsw


def timed(run: Callable[[], object], into: Timings) -> None:
    s0 = _switches()
    c0, w0 = time.thread_time(), time.perf_counter()
    run()
    wall, cpu = time.perf_counter() - w0, time.thread_time() - c0
    into.wall.append(wall)
    into.cpu.append(cpu)
    into.preempted += _switches() > s0


#: The reference computation's input: fixed, so every commit does the same work.
_REFERENCE_DATA = [random.Random(0).random() for _ in range(3000)]


def reference_work() -> float:
    """Fixed pure-Python work of about a quick turn (sorting, a dict, strings); no sortbot code."""
    ordered = sorted(_REFERENCE_DATA)
    index = {f"{x:.6f}": i for i, x in enumerate(ordered[::3])}
    return sum(ordered[i] for i in index.values()) + len(" ".join(index))


def turn_latencies(
    lang: str, cases: CaseBase, rounds: int, bar: tqdm, reference: Timings | None = None
) -> Timings:
    """Every turn of the dialogues, ``rounds`` times; ``reference`` gets one timed reference
    computation after each turn."""
    scene = read_map(data_dir() / "scenes" / "platform.xml")
    out = Timings()
    for _ in range(rounds):
        for dialogue in DIALOGUES[lang]:
            session = Session(scene, cases.language, cases, learn=False)
            session.greet()
            for line in dialogue:
                timed(partial(session.step, line), out)
                if reference is not None:
                    timed(reference_work, reference)
        bar.update(1)
    return out


def pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def greeting_time(lang: str) -> float:
    """Seconds from starting ``sortbot chat`` to its first line, lexicons included."""
    scene = data_dir() / "scenes" / "platform.xml"
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "sortbot.cli.main",
            "chat",
            "--scene",
            str(scene),
            "--lang",
            lang,
            "--no-learn",
        ],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout is not None
    proc.stdout.readline()
    elapsed = time.perf_counter() - t0
    proc.communicate("", timeout=60)
    return elapsed


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lang", default="en", choices=["en", "zh"])
    ap.add_argument("--cases", type=int, default=10_000)
    ap.add_argument("--rounds", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=5, help="15-case rounds per round (default 5)")
    args = ap.parse_args()
    os.environ.setdefault("SORTBOT_LEARNED_DIR", "/tmp/sortbot-bench")

    language = load_language(args.lang)
    small = CaseBase.load(language)
    big = CaseBase.load(language)
    with tqdm(total=args.cases, desc=f"growing case base to {args.cases}", file=sys.stderr) as bar:
        for case in grown_cases(args.lang, args.cases - len(big.index)):
            big.index.add(case)
            bar.update(1)
    gc.freeze()  # as ``sortbot chat`` does once it has loaded
    total = args.rounds * (args.repeat + 1) + 2
    with tqdm(total=total, desc="dialogue rounds", file=sys.stderr) as bar:
        # One untimed round per size fills the word-similarity caches (reported separately).
        cold = turn_latencies(args.lang, small, 1, bar)
        turn_latencies(args.lang, big, 1, bar)
        # Interleave the two sizes so drift on a noisy machine hits both alike.
        t_small, t_big, ref = Timings(), Timings(), Timings()
        for _ in range(args.rounds):
            t_small += turn_latencies(args.lang, small, args.repeat, bar, ref)
            t_big += turn_latencies(args.lang, big, 1, bar)
    greet = statistics.median(greeting_time(args.lang) for _ in range(3))
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

    ms = 1000.0
    print(
        f"\nPer-turn latency ({args.lang}; {len(t_small.wall)} turns at {len(small.index)} cases, "
        f"{len(t_big.wall)} at {len(big.index)})"
    )
    head = ("case base", "p50 ms", "p99 ms", "CPU p50", "CPU p99", "preempted", "target p99")
    print(
        f"{head[0]:>12} {head[1]:>8} {head[2]:>8} {head[3]:>8} {head[4]:>8} {head[5]:>10} {head[6]:>11}"
    )
    for name, t, target in (
        (str(len(small.index)), t_small, "10 ms"),
        (str(len(big.index)), t_big, "50 ms"),
        ("reference", ref, ""),
    ):
        share = f"{100 * t.preempted / len(t.wall):.0f} %"
        print(
            f"{name:>12} {pct(t.wall, 0.5) * ms:8.2f} {pct(t.wall, 0.99) * ms:8.2f} "
            f"{pct(t.cpu, 0.5) * ms:8.2f} {pct(t.cpu, 0.99) * ms:8.2f} {share:>10} {target:>11}"
        )
    print(
        f"ratio {len(big.index)}/{len(small.index)} cases: "
        f"p50 x{pct(t_big.wall, 0.5) / pct(t_small.wall, 0.5):.2f}, "
        f"p99 x{pct(t_big.wall, 0.99) / pct(t_small.wall, 0.99):.2f}"
    )
    unit = pct(ref.cpu, 0.5)
    print(
        f"ratio {len(small.index)} cases / reference work (its CPU p50 {unit * ms:.2f} ms): "
        f"CPU p50 x{pct(t_small.cpu, 0.5) / unit:.2f}, CPU p99 x{pct(t_small.cpu, 0.99) / unit:.2f}"
    )
    print(
        f"cold caches (first round, 15 cases): p50 {pct(cold.wall, 0.5) * ms:.2f} ms, "
        f"max {max(cold.wall) * ms:.2f} ms"
    )
    print(f"sortbot chat start -> greeting: {greet:.2f} s (target <= 2 s)")
    print(
        f"peak resident memory of this process (both case bases): {peak_mb:.0f} MB (target <= 400 MB)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
