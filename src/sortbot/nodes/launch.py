"""The supervisor of ``sortbot launch``: one process per node (in its host's network namespace
when it has one), a node that dies restarted with back-off (and said so), everything stopped
cleanly on Ctrl-C or when the conversation is over.

``start="fork"``: the nodes of hosts without a namespace are forked from one pre-imported
interpreter (:mod:`sortbot.nodes.forkserver`) instead of each importing numpy, numba and
cyclonedds again; ``"spawn"`` (the default) starts a fresh ``python -m sortbot node``."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import IO, Literal, Protocol

from sortbot.nodes.config import LaunchConfig, NodeSpec
from sortbot.nodes.forkserver import ForkServer

Start = Literal["spawn", "fork"]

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


class Process(Protocol):
    """What the supervisor needs of a node's process (a Popen, or one forked by the server)."""

    @property
    def pid(self) -> int: ...
    def poll(self) -> int | None: ...
    def send_signal(self, sig: int) -> None: ...
    def wait(self, timeout: float | None = None) -> int: ...
    def kill(self) -> None: ...


@dataclass
class Running:
    spec: NodeSpec
    process: Process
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
    start_method: Start = "spawn"
    _forks: ForkServer | None = None

    def _spawn(self, spec: NodeSpec, restarts: int = 0) -> Process:
        env = {**self.env, "SORTBOT_RESTARTS": str(restarts)}
        cmd = node_command(spec, self.config)
        forks = self._forks
        if forks is not None and spec.host.netns is None:
            if forks.alive():
                return forks.fork(cmd[3:], env, stdin=spec.name == FINISHER)  # after -m sortbot
            self._forks = None
            self.say("the fork server has ended; nodes are spawned from now on")
        stdin = self.stdin if spec.name == FINISHER else subprocess.DEVNULL
        return subprocess.Popen(cmd, stdin=stdin, env=env)

    def start(self) -> None:
        local = [s.name for s in self.config.nodes if s.host.netns is None]
        if self.start_method == "fork" and local:
            self._forks = ForkServer(local, self.env, self.stdin)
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

    @property
    def fork_server(self) -> ForkServer | None:
        """The server forking this graph's nodes (None when they are spawned)."""
        return self._forks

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
        if self._forks is not None:
            self._forks.close()
            self._forks = None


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
