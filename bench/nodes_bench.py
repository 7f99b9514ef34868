"""Benchmark of the node layer, each figure next to its reference in the same run:

1. per-hop latency of a std_msgs/String through our bus (codec, carrier, receive thread,
   inbox) vs a raw cyclonedds ping-pong (its own IDL String, a waitset) between two
   processes (target: ours <= 2x raw);
2. 640x480 RGB-D frames (rgb8 + 32FC1 Images) from one process to another, as fast as the
   receiver keeps up (target >= 30 Hz), next to cyclonedds' own sequence[uint8] serializer
   for the same bytes (the slow path);
3. the paper's dialogue end to end as separate processes (``sortbot launch``) vs the same
   nodes in one process (``sortbot run --record x.mcap``), whole run and dialogue only
   cut into start-up (to the greeting), dialogue (greeting to outcome) and shut-down, with
   the CPU seconds of all processes; the two run alternately so the machine's load falls on
   both (target: whole run within 20%). ``launch`` forks its nodes from one pre-imported
   interpreter (``--start spawn``: a fresh interpreter each) and runs on a DDS domain of its
   own, so another graph on the machine (a test of another checkout) does not answer it.

    python bench/nodes_bench.py [--pings 300] [--seconds 5] [--skip-dialogue] [--rounds 2]
        [--dialogue-only] [--start fork|spawn]
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tqdm import tqdm

from loop_bench import PAPER as SCRIPTS  # the paper's dialogue (Section IV-F), one copy

PAPER = SCRIPTS["en"]

# The far end of each measurement, run as its own process.
ECHO_OURS = """
import sys
from sortbot.nodes.dds import DdsBus
from sortbot.nodes.bus import Inbox
from sortbot.nodes.topics import Topic
from sortbot.nodes.msgs import std
bus = DdsBus()
ping, pong = Topic("bench/ping", std.String, "events"), Topic("bench/pong", std.String, "events")
inbox = Inbox(); out = bus.publisher(pong)
bus.subscribe(ping, inbox, out.publish)
print("ready", flush=True)
while True:
    item = inbox.get(1.0)
    if item is not None:
        item[0](item[1])
"""
ECHO_RAW = """
from dataclasses import dataclass
from cyclonedds.domain import DomainParticipant
from cyclonedds.core import Qos, Policy, WaitSet, ReadCondition, SampleState, ViewState, InstanceState
from cyclonedds.topic import Topic
from cyclonedds.sub import DataReader
from cyclonedds.pub import DataWriter
from cyclonedds.idl import IdlStruct
from cyclonedds.idl.annotations import final
from cyclonedds.util import duration
from sortbot.nodes.dds import Discovery, discovery_config
import os
os.environ["CYCLONEDDS_URI"] = discovery_config(Discovery())
@final
@dataclass
class String_(IdlStruct, typename="std_msgs::msg::dds_::String_"):
    data: str
qos = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.History.KeepLast(32))
dp = DomainParticipant(0)
r = DataReader(dp, Topic(dp, "rt/raw/ping", String_, qos=qos), qos=qos)
w = DataWriter(dp, Topic(dp, "rt/raw/pong", String_, qos=qos), qos=qos)
ws = WaitSet(dp); ws.attach(ReadCondition(r, SampleState.Any | ViewState.Any | InstanceState.Any))
print("ready", flush=True)
while True:
    ws.wait(duration(seconds=1))
    for s in r.take(N=32):
        w.write(s)
"""
FRAMES_OURS = """
import sys, time
import numpy as np
from sortbot.nodes.dds import DdsBus
from sortbot.nodes import topics as T
from sortbot.nodes.msgs import std
bus = DdsBus()
c, d = bus.publisher(T.COLOR), bus.publisher(T.DEPTH)
rgb = np.random.default_rng(1).integers(0, 255, (480, 640, 3), dtype=np.uint8).tobytes()
dep = np.random.default_rng(2).random((480, 640), dtype=np.float32).tobytes()
time.sleep(1.5)
end = time.monotonic() + float(sys.argv[1])
n = 0
while time.monotonic() < end:
    h = std.Header.now("kinect")
    c.publish(std.Image(h, 480, 640, "rgb8", 0, 1920, rgb))
    d.publish(std.Image(h, 480, 640, "32FC1", 0, 2560, dep))
    n += 1
    time.sleep(0.001)
print(n, flush=True)
"""


def _spawn(code: str) -> subprocess.Popen[str]:
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout is not None
    if p.stdout.readline().strip() != "ready":
        raise SystemExit("the echo process did not start")
    return p


def ping_ours(n: int) -> list[float]:
    from sortbot.nodes.bus import Inbox
    from sortbot.nodes.dds import DdsBus
    from sortbot.nodes.msgs import std
    from sortbot.nodes.topics import Topic

    echo = _spawn(ECHO_OURS)
    try:
        bus = DdsBus()
        ping = Topic("bench/ping", std.String, "events")
        pong = Topic("bench/pong", std.String, "events")
        inbox = Inbox()
        bus.subscribe(pong, inbox, lambda m: None)
        out = bus.publisher(ping)
        time.sleep(1.0)
        times = []
        for i in tqdm(range(n + 20), desc="ours", leave=False):
            t = time.perf_counter()
            out.publish(std.String(f"ping {i}"))
            got = inbox.get(2.0)
            if got is None:
                continue
            if i >= 20:  # the first ones warm up discovery and caches
                times.append(time.perf_counter() - t)
        bus.close()
        return times
    finally:
        echo.kill()


def ping_raw(n: int) -> list[float]:
    from cyclonedds.core import (
        InstanceState,
        Policy,
        Qos,
        ReadCondition,
        SampleState,
        ViewState,
        WaitSet,
    )
    from cyclonedds.domain import DomainParticipant
    from cyclonedds.idl import make_idl_struct
    from cyclonedds.idl.annotations import final
    from cyclonedds.pub import DataWriter
    from cyclonedds.sub import DataReader
    from cyclonedds.topic import Topic
    from cyclonedds.util import duration

    from sortbot.nodes.dds import Discovery, discovery_config

    os.environ["CYCLONEDDS_URI"] = discovery_config(Discovery())  # loopback, as the echo's
    String_ = final(make_idl_struct("String_", "std_msgs::msg::dds_::String_", {"data": str}))

    echo = _spawn(ECHO_RAW)
    try:
        qos = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.History.KeepLast(32))
        dp = DomainParticipant(0)
        w = DataWriter(dp, Topic(dp, "rt/raw/ping", String_, qos=qos), qos=qos)
        r = DataReader(dp, Topic(dp, "rt/raw/pong", String_, qos=qos), qos=qos)
        ws = WaitSet(dp)
        ws.attach(ReadCondition(r, SampleState.Any | ViewState.Any | InstanceState.Any))
        time.sleep(1.0)
        times = []
        for i in tqdm(range(n + 20), desc="raw", leave=False):
            t = time.perf_counter()
            w.write(String_(data=f"ping {i}"))  # type: ignore[call-arg]
            got: list[Any] = []
            deadline = time.monotonic() + 2.0
            while not got and time.monotonic() < deadline:
                ws.wait(duration(seconds=0.5))
                got = r.take(N=1)
            if got and i >= 20:
                times.append(time.perf_counter() - t)
        return times
    finally:
        echo.kill()


def frames(seconds: float) -> tuple[float, int]:
    """Frames per second received whole (colour and depth of one stamp), and frames sent."""
    from sortbot.nodes import topics as T
    from sortbot.nodes.bus import Inbox
    from sortbot.nodes.dds import DdsBus

    bus = DdsBus()
    inbox = Inbox()
    stamps: dict[str, set[object]] = {"c": set(), "d": set()}
    bus.subscribe(T.COLOR, inbox, lambda m: stamps["c"].add(m.header.stamp))
    bus.subscribe(T.DEPTH, inbox, lambda m: stamps["d"].add(m.header.stamp))
    sender = subprocess.Popen(
        [sys.executable, "-c", FRAMES_OURS, str(seconds)], stdout=subprocess.PIPE, text=True
    )
    first = last = None
    end = time.monotonic() + seconds + 20
    while sender.poll() is None and time.monotonic() < end:
        item = inbox.get(0.1)
        if item is not None:
            item[0](item[1])
            now = time.monotonic()
            first = first or now
            last = now
    sent = int((sender.stdout.read() if sender.stdout else "0").strip() or 0)
    whole = len(stamps["c"] & stamps["d"])
    bus.close()
    span = (last - first) if first and last and last > first else seconds
    return whole / span, sent


def slow_path_ms() -> tuple[float, float]:
    """cyclonedds' own serializer for one 640x480 rgb8 Image (sequence[uint8] as ints)."""
    import numpy as np

    from sortbot.nodes.dds import carrier
    from sortbot.nodes.msgs import encode, std

    rgb = np.zeros((480, 640, 3), np.uint8).tobytes()
    msg = std.Image(std.Header(), 480, 640, "rgb8", 0, 1920, rgb)
    idl = carrier(std.Image)
    head = carrier(std.Header)(stamp=carrier(std.Time)(sec=0, nanosec=0), frame_id="")
    plain = idl(
        header=head,
        height=480,
        width=640,
        encoding="rgb8",
        is_bigendian=0,
        step=1920,
        data=list(rgb),
    )
    t = time.perf_counter()
    for _ in range(3):
        raw = idl.__idl__.serialize(plain, use_version_2=False)
        idl.__idl__.deserialize(raw)
    theirs = (time.perf_counter() - t) / 3
    t = time.perf_counter()
    for _ in range(3):
        from sortbot.nodes.msgs import decode

        decode(std.Image, encode(msg))
    ours = (time.perf_counter() - t) / 3
    return theirs * 1e3, ours * 1e3


@dataclass(frozen=True)
class Phases:
    """One scripted run of the paper's dialogue, cut where the time goes (wall seconds), and
    the CPU seconds of every process it ran."""

    startup: float  # start of the command to the greeting
    dialogue: float  # greeting to the outcome told
    shutdown: float  # the outcome to the command's exit
    cpu: float  # user + system of the command and all its children

    @property
    def whole(self) -> float:
        return self.startup + self.dialogue + self.shutdown


def dialogue(cmd: list[str], recording: Path) -> Phases:
    """Run ``cmd`` (it records into ``recording``) and cut its wall time at the replies."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    subprocess.run(
        cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=900
    )
    t1 = time.time()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    first, last = _reply_stamps(recording)
    return Phases(first - t0, last - first, t1 - last, cpu)


def _reply_stamps(path: Path) -> tuple[float, float]:
    from sortbot.nodes import topics as T
    from sortbot.nodes.record import read_recording

    stamps = [r.msg.header.stamp.seconds for r in read_recording(path) if r.topic is T.REPLY]
    return float(stamps[0]), float(stamps[-1])


def _median(runs: list[Phases]) -> Phases:
    return Phases(
        *(statistics.median(getattr(r, k) for r in runs) for k in Phases.__dataclass_fields__)
    )


def compare_dialogue(rounds: int, start: str = "fork") -> tuple[Phases, Phases]:
    """``launch`` and ``run`` alternately (the machine's load falls on both alike), medians."""
    many: list[Phases] = []
    one: list[Phases] = []
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "paper.txt"
        script.write_text("\n".join(PAPER) + "\n")
        rec = Path(tmp) / "run.mcap"
        py = [sys.executable, "-m", "sortbot"]
        run = [*py, "run", "--script", str(script), "--no-learn", "--record", str(rec)]
        config = Path(tmp) / "launch.toml"  # a domain of its own: no other graph answers
        config.write_text(f"[discovery]\ndomain = {100 + os.getpid() % 100}\n")
        launch = [*py, "launch", "--config", str(config), "--start", start]
        launch += ["--script", str(script), "--record", str(rec)]
        for _ in tqdm(range(rounds), desc="dialogue rounds", leave=False):
            one.append(dialogue(run, rec))
            many.append(dialogue(launch, rec))
    return _median(many), _median(one)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pings", type=int, default=300)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--skip-dialogue", action="store_true")
    ap.add_argument("--rounds", type=int, default=2, help="dialogue runs of each kind")
    ap.add_argument("--dialogue-only", action="store_true", help="only the launch/run comparison")
    ap.add_argument("--start", choices=("fork", "spawn"), default="fork", help="launch's nodes")
    args = ap.parse_args()
    if args.dialogue_only:
        return _print_dialogue(args.rounds, args.start)

    raw = ping_raw(args.pings)
    ours = ping_ours(args.pings)
    r_med, o_med = statistics.median(raw) * 1e6, statistics.median(ours) * 1e6
    print(
        f"round trip, median of {len(ours)}: ours {o_med:.0f} us, raw cyclonedds {r_med:.0f} us: x{o_med / r_med:.2f} (target <= 2)"
    )
    hz, sent = frames(args.seconds)
    print(
        f"640x480 RGB-D between two processes: {hz:.1f} Hz received whole ({sent} sent; target >= 30)"
    )
    theirs_ms, ours_ms = slow_path_ms()
    print(
        f"one rgb8 Image through the codec: ours {ours_ms:.2f} ms, cyclonedds' sequence[uint8] {theirs_ms:.0f} ms: x{theirs_ms / ours_ms:.0f} faster"
    )
    if args.skip_dialogue:
        return 0
    return _print_dialogue(args.rounds, args.start)


def _print_dialogue(rounds: int, start: str) -> int:
    many, one = compare_dialogue(rounds, start)
    print(
        f"the paper's dialogue, medians of {rounds} alternating runs (launch --start {start} | one process):"
    )
    for what in ("startup", "dialogue", "shutdown", "whole", "cpu"):
        a, b = getattr(many, what), getattr(one, what)
        unit = "CPU s" if what == "cpu" else "s"
        print(f"  {what:<9} {a:6.1f} | {b:6.1f} {unit}: x{a / b:.2f}")
    print(f"  whole run x{many.whole / one.whole:.2f} (target <= 1.2)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
