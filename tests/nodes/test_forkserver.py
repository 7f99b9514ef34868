"""``sortbot launch``'s fork server: every node still its own process, forked from one
pre-imported interpreter; one that dies is restarted with back-off, and stopping ends every
node cleanly (SIGINT, exit 0) and the server with them."""

from __future__ import annotations

import dataclasses
import os
import signal
import time
from collections.abc import Callable

from sortbot.nodes.config import LaunchConfig, default_config
from tests.nodes.conftest import needs_dds

WAIT = 120.0  # s: a loaded machine may take long to import, never this long


def _until(cond: Callable[[], bool], what: str, timeout: float = WAIT) -> None:
    end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > end:
            raise AssertionError(f"not within {timeout:.0f} s: {what}")
        time.sleep(0.05)


def _gone(pid: int) -> bool:
    from sortbot.nodes.forkserver import running

    return not running(pid)  # a zombie no one has reaped yet has ended


def _config() -> LaunchConfig:
    config = default_config()
    nodes = tuple(n for n in config.nodes if n.name in ("speech_synthesis", "solution_parsing"))
    # a domain of its own: another graph on the machine is not this test's business
    discovery = dataclasses.replace(config.discovery, domain_id=150 + os.getpid() % 50)
    return LaunchConfig(nodes, discovery)


def _parent(pid: int) -> int:
    with open(f"/proc/{pid}/stat") as f:
        return int(f.read().rsplit(")", 1)[1].split()[1])


@needs_dds
def test_forked_nodes_are_processes_restarted_and_stopped_cleanly() -> None:
    from sortbot.nodes import topics as T
    from sortbot.nodes.dds import DdsBus
    from sortbot.nodes.launch import Supervisor
    from sortbot.nodes.node import Direct

    said: list[str] = []
    config = _config()
    beats: list[tuple[float, str]] = []
    watcher = DdsBus(config.discovery)
    watcher.subscribe(T.ALIVE, Direct(), lambda h: beats.append((time.monotonic(), h.frame_id)))
    sup = Supervisor(config, say=said.append, start_method="fork")
    sup.start()
    try:
        server = sup.fork_server
        assert server is not None
        pids = {name: sup.pid(name) for name in sup.running}
        assert len(set(pids.values())) == 2 and os.getpid() not in pids.values()
        for pid in pids.values():  # forked by the server, not spawned by the supervisor
            assert _parent(pid) == server.process.pid
        first = pids["solution_parsing"]
        os.kill(first, signal.SIGKILL)  # a crash
        _until(lambda: sup.poll() is None and any("restarted" in s for s in said), "a restart")
        assert any("solution_parsing died (signal 9)" in s for s in said), said
        again = sup.pid("solution_parsing")
        assert again != first and _parent(again) == server.process.pid
        assert sup.running["solution_parsing"].restarts == 1
        since = time.monotonic()  # stopped once it is up again (its heartbeat), not mid-setup
        _until(lambda: any(t > since and n == "solution_parsing" for t, n in beats), "a beat")
    finally:
        sup.stop()
        watcher.close()
    for r in sup.running.values():  # SIGINT: each node shut down by itself, not killed
        assert r.process.poll() == 0, (r.spec.name, r.process.poll())
    assert server.process.poll() == 0
    assert all(_gone(r.process.pid) for r in sup.running.values())


@needs_dds
def test_a_dead_fork_server_leaves_restarts_to_spawning() -> None:
    from sortbot.nodes.launch import Supervisor

    said: list[str] = []
    sup = Supervisor(_config(), say=said.append, start_method="fork")
    sup.start()
    try:
        server = sup.fork_server
        assert server is not None
        server.process.kill()
        server.process.wait(10)
        victim = sup.pid("speech_synthesis")
        os.kill(victim, signal.SIGKILL)
        _until(lambda: sup.poll() is None and any("restarted" in s for s in said), "a restart")
        assert any("spawned from now on" in s for s in said), said
        assert _parent(sup.pid("speech_synthesis")) == os.getpid()  # spawned by us
    finally:
        sup.stop()
    assert all(_gone(r.process.pid) for r in sup.running.values())


def test_lines_that_arrive_together_are_all_read() -> None:
    """A fork's answer and a node's exit in one packet: both are read, none waits unseen (the
    supervisor read through a buffered file, and select did not see the buffered exit, so a
    stopped node looked alive until stop() killed a process that was gone)."""
    import socket

    from sortbot.nodes.forkserver import Lines

    a, b = socket.socketpair()
    with a, b:
        a.sendall(b'{"pid": 7}\n{"exit": 7, "code": 0}\n{"pa')
        lines = Lines(b)
        assert lines.read(1.0) == {"pid": 7}
        assert lines.read(0.0) == {"exit": 7, "code": 0}
        assert lines.read(0.0) is None  # half a line stays until the rest comes
        a.sendall(b'rt": 1}\n')
        assert lines.read(1.0) == {"part": 1}
        a.close()
        try:
            lines.read(1.0)
        except EOFError:
            pass
        else:
            raise AssertionError("a closed socket must end the reading")
