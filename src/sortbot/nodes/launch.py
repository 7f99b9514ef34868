"""The supervisor of ``sortbot launch``: one process per node (in its host's network namespace
when it has one), a node that dies restarted with back-off (and said so), everything stopped
cleanly on Ctrl-C or when the conversation is over."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import IO

from sortbot.nodes.config import LaunchConfig, NodeSpec

BACKOFF_START = 0.5  # s before the first restart; doubles each time, up to BACKOFF_MAX
BACKOFF_MAX = 8.0
HEALTHY = 10.0  # s a node must run before its back-off starts again from the beginning
STOP_GRACE = 8.0  # s a node has to stop after SIGINT before it is killed
FINISHER = "speech_recognition"  # when it ends (the user is done), the graph stops


def node_command(spec: NodeSpec, config: LaunchConfig, python: str = sys.executable) -> list[str]:
    """The command that runs ``spec`` (inside its network namespace, if any)."""
    d = config.discovery_for(spec.host)
    cmd = [
        python,
        "-m",
        "sortbot",
        "node",
        spec.name,
        "--interface",
        d.interface,
        "--domain",
        str(d.domain_id),
    ]
    for peer in d.peers:
        cmd += ["--peer", peer]
    if d.loss > 0:
        cmd += ["--loss", str(d.loss)]
    for key, value in spec.params.items():
        cmd += ["--param", f"{key}={json.dumps(value)}"]
    if spec.host.netns is not None:
        cmd = ["ip", "netns", "exec", spec.host.netns, *cmd]
    return cmd


@dataclass
class Running:
    spec: NodeSpec
    process: subprocess.Popen[bytes]
    started: float
    restarts: int = 0
    backoff: float = BACKOFF_START
    due: float | None = None  # when a dead node is to be started again


@dataclass
class Supervisor:
    config: LaunchConfig
    say: Callable[[str], None] = field(
        default=lambda line: print(f"launch: {line}", file=sys.stderr, flush=True)
    )
    stdin: IO[bytes] | None = None  # the user's terminal, for the speech recognition node
    env: dict[str, str] = field(default_factory=lambda: dict(os.environ))
    running: dict[str, Running] = field(default_factory=dict)

    def _spawn(self, spec: NodeSpec, restarts: int = 0) -> subprocess.Popen[bytes]:
        env = {**self.env, "SORTBOT_RESTARTS": str(restarts)}
        stdin = self.stdin if spec.name == FINISHER else subprocess.DEVNULL
        return subprocess.Popen(node_command(spec, self.config), stdin=stdin, env=env)

    def start(self) -> None:
        for spec in self.config.nodes:
            self.running[spec.name] = Running(spec, self._spawn(spec), time.monotonic())

    def poll(self) -> int | None:
        """One look at the nodes: restart the dead ones when due; the graph's exit code once
        the finishing node has ended (None while it runs)."""
        now = time.monotonic()
        for name, r in self.running.items():
            if r.due is not None:
                if now >= r.due:
                    r.process = self._spawn(r.spec, r.restarts)
                    r.started, r.due = now, None
                    self.say(f"{name} restarted (restart {r.restarts})")
                continue
            code = r.process.poll()
            if code is None:
                continue
            if name == FINISHER and code == 0:
                return 0
            if name == FINISHER and code > 0:  # the user's side gave up: said why, in its log
                self.say(f"{name} ended with exit code {code}")
                return code
            if now - r.started >= HEALTHY:
                r.backoff = BACKOFF_START
            r.restarts += 1
            r.due = now + r.backoff
            how = f"signal {-code}" if code < 0 else f"exit code {code}"
            self.say(f"{name} died ({how}); restarting in {r.backoff:.1f} s")
            r.backoff = min(BACKOFF_MAX, r.backoff * 2)
        return None

    def pid(self, name: str) -> int:
        return self.running[name].process.pid

    def stop(self) -> None:
        """SIGINT to every node (the last started first), then kill what is still there."""
        live = [
            r.process for r in reversed(list(self.running.values())) if r.process.poll() is None
        ]
        for p in live:
            try:
                p.send_signal(signal.SIGINT)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + STOP_GRACE
        for p in live:
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(5)


def supervise(sup: Supervisor, timeout: float | None = None, tick: float = 0.1) -> int:
    """Run the graph until the finishing node ends, Ctrl-C (130) or ``timeout`` s (124)."""
    sup.start()
    end = None if timeout is None else time.monotonic() + timeout
    try:
        while True:
            code = sup.poll()
            if code is not None:
                return code
            if end is not None and time.monotonic() > end:
                sup.say(f"timed out after {timeout:.0f} s")
                return 124
            time.sleep(tick)
    except KeyboardInterrupt:
        sup.say("stopping (Ctrl-C)")
        return 130
    finally:
        sup.stop()
