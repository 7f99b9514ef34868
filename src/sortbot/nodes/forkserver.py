"""A fork server for ``sortbot launch`` on one host: one interpreter imports what the nodes need
(numpy, numba, cyclonedds, the node modules) once, then forks every node process from it.

Each node is still its own process (``sortbot node NAME``'s code path, its own DDS
participant): it can crash and be restarted like a spawned one. The server starts no thread and
no DDS participant before it forks (numpy's OpenBLAS pool is the only other thread, and
OpenBLAS stops it around ``fork`` itself); it reaps its children and tells the supervisor their
exit codes. It ignores SIGINT (Ctrl-C reaches the nodes, which stop themselves) and ends when
the supervisor's end of its socket closes.

Protocol, one JSON object a line on a socket pair: the supervisor sends ``{"argv": [...],
"env": {...}, "stdin": bool}``; the server answers ``{"pid": n}`` and, whenever a child ends,
``{"exit": pid, "code": c}`` (``c`` as :attr:`subprocess.Popen.returncode`: -N for signal N).
"""

from __future__ import annotations

import importlib
import json
import os
import select
import signal
import socket
import subprocess
import sys
import time
from collections import deque
from collections.abc import Sequence
from typing import Any

from sortbot.nodes.errors import NodesError

#: Modules every node process imports, whatever the node (its module comes on top).
PRELOAD = (
    "numpy",
    "cyclonedds.domain",
    "cyclonedds.pub",
    "cyclonedds.sub",
    "cyclonedds.topic",
    "cyclonedds.idl",
    "sortbot.cli.main",
    "sortbot.cli.node",
    "sortbot.nodes.dds",
    "sortbot.nodes.process",
)
READY_TIMEOUT = 120.0  # s the server may take to import (a loaded 2-core machine)


# -- the server's side -------------------------------------------------------------------------
def serve(fd: int, nodes: Sequence[str]) -> int:
    """Import, then fork a node for each request on socket ``fd`` until it closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from sortbot.nodes.registry import NODES

    for name in PRELOAD:
        importlib.import_module(name)
    for name in nodes:
        NODES[name]  # the node's own module (the world's simulator, perception's kernels)
    sock = socket.socket(fileno=fd)
    lines = Lines(sock)
    lines.send({"ready": os.getpid()})
    children: set[int] = set()
    while True:
        try:
            request = lines.read(0.05)
        except EOFError:
            break  # the supervisor is gone: its nodes are its to stop
        if request is not None:
            pid = _fork(request, (sock.fileno(), fd))
            children.add(pid)
            lines.send({"pid": pid})
        for pid in list(children):
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                children.discard(pid)
                code = os.waitstatus_to_exitcode(status)
                lines.send({"exit": pid, "code": code})
    return 0


class Lines:
    """JSON objects, one a line, on a socket. Read from the socket itself, not through a
    buffered file: ``select`` cannot see what a file has already buffered, so a second line
    that arrived with the first (a node's exit after a fork's answer) would wait unseen."""

    def __init__(self, sock: socket.socket) -> None:
        self._sock = sock
        self._buf = b""
        self._lines: deque[dict[str, Any]] = deque()

    def send(self, msg: dict[str, Any]) -> None:
        self._sock.sendall((json.dumps(msg) + "\n").encode())

    def read(self, timeout: float) -> dict[str, Any] | None:
        """The next object, None when none came within ``timeout`` s; EOFError once closed."""
        end = time.monotonic() + timeout
        while not self._lines:
            left = max(0.0, end - time.monotonic())
            if not select.select([self._sock], [], [], left)[0]:
                return None
            chunk = self._sock.recv(65536)
            if not chunk:
                raise EOFError("the other end closed")
            *complete, self._buf = (self._buf + chunk).split(b"\n")
            self._lines.extend(json.loads(line) for line in complete if line.strip())
        return self._lines.popleft()


def _fork(request: dict[str, Any], close: Sequence[int]) -> int:
    pid = os.fork()
    if pid:
        return pid
    code = 1
    try:  # the child: never back into the server's loop, whatever happens
        for fd in set(close):
            try:
                os.close(fd)
            except OSError:
                pass
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        if not request.get("stdin"):
            devnull = os.open(os.devnull, os.O_RDONLY)
            os.dup2(devnull, 0)
            os.close(devnull)
        os.environ.clear()
        os.environ.update(request["env"])
        from sortbot.cli.main import main

        code = main(request["argv"])
    except SystemExit as stop:
        code = stop.code if isinstance(stop.code, int) else 1
    except BaseException:  # the last net of a node process: say it, exit non-zero
        import traceback

        traceback.print_exc()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code)


# -- the supervisor's side ---------------------------------------------------------------------
class ForkServer:
    """The supervisor's handle on a running fork server."""

    def __init__(self, nodes: Sequence[str], env: dict[str, str], stdin: Any = None) -> None:
        mine, theirs = socket.socketpair()
        code = "import sys; from sortbot.nodes.forkserver import serve; sys.exit(serve(int(sys.argv[1]), sys.argv[2:]))"
        self.process = subprocess.Popen(
            [sys.executable, "-c", code, str(theirs.fileno()), *nodes],
            pass_fds=(theirs.fileno(),),
            stdin=stdin,  # the user's terminal (None: this one), for speech recognition
            env=env,
        )
        theirs.close()
        self._sock = mine
        self._lines = Lines(mine)
        self.exits: dict[int, int] = {}
        if self._read(READY_TIMEOUT).get("ready") is None:
            raise NodesError("transport", "the fork server did not start")

    def _read(self, timeout: float) -> dict[str, Any]:
        """The next line from the server that is not an exit (exits are kept)."""
        end = time.monotonic() + timeout
        while True:
            try:
                msg = self._lines.read(max(0.0, end - time.monotonic()))
            except EOFError:
                raise NodesError("transport", "the fork server has ended") from None
            if msg is None:
                raise NodesError("transport", "the fork server does not answer")
            if "exit" in msg:
                self.exits[int(msg["exit"])] = int(msg["code"])
            else:
                return msg

    def alive(self) -> bool:
        return self.process.poll() is None

    def fork(self, argv: Sequence[str], env: dict[str, str], stdin: bool) -> Forked:
        self._lines.send({"argv": list(argv), "env": env, "stdin": stdin})
        return Forked(int(self._read(READY_TIMEOUT)["pid"]), self)

    def collect(self) -> None:
        """Take the exits the server has told so far (without waiting)."""
        while True:
            try:
                msg = self._lines.read(0.0)
            except EOFError:
                return
            if msg is None:
                return
            if "exit" in msg:
                self.exits[int(msg["exit"])] = int(msg["code"])

    def close(self) -> None:
        self._sock.close()
        try:
            self.process.wait(5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait(5)


class Forked:
    """A node process forked by the server, used like a :class:`subprocess.Popen`."""

    def __init__(self, pid: int, server: ForkServer) -> None:
        self.pid = pid
        self._server = server
        self.returncode: int | None = None

    def poll(self) -> int | None:
        if self.returncode is None:
            if self._server.alive():
                self._server.collect()
                self.returncode = self._server.exits.pop(self.pid, None)
            elif not running(self.pid):  # the server died: its child's code is lost
                self.returncode = 1
        return self.returncode

    def send_signal(self, sig: int) -> None:
        if self.poll() is None:
            try:
                os.kill(self.pid, sig)
            except ProcessLookupError:  # it ended (and was reaped) since the server last told
                pass

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)

    def wait(self, timeout: float | None = None) -> int:
        end = None if timeout is None else time.monotonic() + timeout
        while (code := self.poll()) is None:
            if end is not None and time.monotonic() >= end:
                raise subprocess.TimeoutExpired(f"node {self.pid}", timeout or 0.0)
            time.sleep(0.02)
        return code


def running(pid: int) -> bool:
    """Whether ``pid`` still runs (a zombie no one reaps yet has ended)."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False
    except (OSError, IndexError):  # no /proc: ask the kernel
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return False
        except PermissionError:
            return True
        return True
