"""The console's server: a small ASGI app (starlette) under uvicorn, in its own thread.

``GET /`` the page, ``/static/`` its script, style and the vendored three.js, ``/ws`` the
websocket every page talks through. The access policy (:mod:`sortbot.web.security`) is asked
before anything is served or accepted.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import os
import socket
import threading
import time
from collections.abc import Mapping
from importlib import resources
from typing import Any

from sortbot.lifecycle import Lifecycle
from sortbot.web.console import Console, Robot, Viewer
from sortbot.web.errors import WebError
from sortbot.web.page import load_phrases, render_index
from sortbot.web.security import MAX_MESSAGE_BYTES, Access, make_access

#: Seconds the server may take to listen.
START_TIMEOUT = 30.0
POLICY_VIOLATION = 1008


def build_app(console: Console, access: Access) -> Any:
    """The ASGI app of one console."""
    from starlette.applications import Starlette
    from starlette.requests import Request
    from starlette.responses import HTMLResponse, PlainTextResponse, Response
    from starlette.routing import Mount, Route, WebSocketRoute
    from starlette.staticfiles import StaticFiles
    from starlette.websockets import WebSocket, WebSocketDisconnect

    index = render_index(console.phrases, console.lang)
    forbidden = console.phrases.say("forbidden")
    # No inline script runs (the phrases ride in a JSON data block), so a name from a file that
    # slipped past escaping could still not execute.
    headers = {
        "Content-Security-Policy": "default-src 'self'; img-src 'self' data:; script-src 'self'; "
        "connect-src 'self'; style-src 'self'; frame-ancestors 'none'",
        "X-Content-Type-Options": "nosniff",
        "Referrer-Policy": "no-referrer",
        "Cache-Control": "no-store",
    }

    async def page(request: Request) -> Response:
        if not access.host_ok(request.headers.get("host")) or not access.token_ok(
            request.query_params.get("token")
        ):
            return PlainTextResponse(forbidden, status_code=403)
        return HTMLResponse(index, headers=headers)

    async def ws(websocket: WebSocket) -> None:
        h = websocket.headers
        if not (
            access.origin_ok(h.get("origin"), h.get("host"))
            and access.token_ok(websocket.query_params.get("token"))
        ):
            await websocket.close(code=POLICY_VIOLATION)  # before accept: an HTTP 403
            return
        await websocket.accept()
        viewer = console.join()
        writer = asyncio.create_task(_write(websocket, viewer))
        try:
            while True:
                message = await websocket.receive()
                if message["type"] == "websocket.disconnect":
                    break
                raw = message.get("text")
                await console.receive(viewer, raw if raw is not None else message.get("bytes", b""))
        except WebSocketDisconnect:
            pass
        finally:
            console.leave(viewer)
            writer.cancel()
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await writer

    static = StaticFiles(directory=str(resources.files("sortbot.web").joinpath("static")))
    return Starlette(
        routes=[
            Route("/", page),
            Route("/favicon.ico", lambda _request: Response(status_code=204)),
            WebSocketRoute("/ws", ws),
            Mount("/static", app=static, name="static"),
        ]
    )


async def _write(websocket: Any, viewer: Viewer) -> None:
    while True:
        message = await viewer.queue.get()
        if message is None or viewer.dropped:
            await websocket.close()
            return
        await websocket.send_text(json.dumps(message, ensure_ascii=False))
        viewer.queue.task_done()


def listen(host: str, port: int) -> socket.socket:
    """Bind the console's socket here, so a taken port is our one-line error."""
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE)
        family, _, _, _, addr = infos[0]
        sock = socket.socket(family, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind(addr)
        sock.listen(64)
    except OSError as err:
        raise WebError(
            f"cannot listen on {host}:{port}: {err.strerror or err}", "address"
        ) from None
    sock.setblocking(False)
    return sock


class WebConsole(Lifecycle):
    """The running console: robot started, server listening, in a background thread.

    >>> # with WebConsole(SimulatedRobot(config), "en") as web: print(web.url); web.wait()
    """

    def __init__(
        self,
        robot: Robot,
        lang: str,
        host: str = "127.0.0.1",
        port: int = 8765,
        env: Mapping[str, str] | None = None,
        sock: socket.socket | None = None,
    ) -> None:
        """``sock``: a socket :func:`listen` already bound (a command checks its port before
        the robot's seconds of start-up); otherwise ``setup`` binds ``host:port``."""
        self.robot = robot
        self._sock = sock
        self.lang = lang
        self.access = make_access(host, port, os.environ if env is None else env)
        self.phrases = load_phrases(lang)
        self.console: Console | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._failure: BaseException | None = None
        self._server: Any = None

    @property
    def url(self) -> str:
        return self.access.url()

    def setup(self) -> None:
        if self._thread is not None:
            return
        from sortbot.web.deps import require_web

        require_web()
        sock, self._sock = self._sock or listen(self.access.host, self.access.port), None
        self.access = Access(self.access.host, sock.getsockname()[1], self.access.token)
        self._thread = threading.Thread(target=self._run, args=(sock,), name="sortbot-web")
        self._thread.start()
        if not self._ready.wait(START_TIMEOUT) or self._failure is not None:
            failure = self._failure
            self.shutdown()
            if failure is not None:
                raise failure
            raise WebError("the robot did not start in time", "address")

    def wait(self) -> None:
        """Block until the server stops (Ctrl-C in the main thread stops it); a robot that
        failed to start is raised here."""
        while self._thread is not None and self._thread.is_alive():
            self._thread.join(0.5)
        if self._failure is not None:
            raise self._failure

    def wait_started(self, timeout: float) -> bool:
        """Block until the robot has started (its first look and greeting are out); False if
        it has not after ``timeout`` s; a robot that failed to start is raised."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.console is not None and self.console.started.wait(0.1):
                return True
            if self._thread is None or not self._thread.is_alive():
                self.wait()  # raises the failure
                return False
        return False

    def shutdown(self) -> None:
        if self._server is not None:
            self._server.should_exit = True
        if self._thread is not None:
            self._thread.join()
        self._thread = None

    def _run(self, sock: socket.socket) -> None:
        try:
            asyncio.run(self._main(sock))
        except BaseException as err:  # handed to setup(): the thread must not die silently
            self._failure = err
        finally:
            self._ready.set()
            sock.close()

    async def _main(self, sock: socket.socket) -> None:
        import uvicorn

        console = Console(self.robot, self.phrases, self.lang)
        self.console = console
        config = uvicorn.Config(
            build_app(console, self.access),
            ws="websockets-sansio",
            ws_max_size=MAX_MESSAGE_BYTES,
            log_level="warning",
            lifespan="off",
        )
        self._server = uvicorn.Server(config)
        serving = asyncio.create_task(self._server.serve(sockets=[sock]))
        try:
            while not self._server.started and not serving.done():
                await asyncio.sleep(0.02)
            self._ready.set()  # the page answers at once; it shows the robot starting
            await console.start()
            await serving
        finally:
            self._server.should_exit = True
            await serving
            await console.stop()
