"""The console over real sockets (loopback only): access rules, message limits, many pages."""

from __future__ import annotations

import json
import socket
import urllib.error
import urllib.request
from collections.abc import Iterator
from typing import Any

import pytest

pytest.importorskip("starlette", reason="the web console tests need the 'web' extra")
pytest.importorskip("uvicorn", reason="the web console tests need the 'web' extra")
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import ClientConnection, connect
from websockets.typing import Origin

from sortbot.web.app import WebConsole
from sortbot.web.errors import WebError
from sortbot.web.security import MAX_MESSAGE_BYTES, TOKEN_ENV
from tests.web.conftest import TalkingRobot

TOKEN = "test-token-0123456789abcdef"


@pytest.fixture(scope="module")
def local() -> Iterator[WebConsole]:
    with WebConsole(TalkingRobot(), "en", "127.0.0.1", 0) as web:
        assert web.wait_started(60)
        yield web


@pytest.fixture(scope="module")
def exposed() -> Iterator[WebConsole]:
    # Listens on every address (the policy under test); the test only connects over loopback.
    with WebConsole(TalkingRobot(), "en", "0.0.0.0", 0, env={TOKEN_ENV: TOKEN}) as web:
        assert web.wait_started(60)
        yield web


def port_of(web: WebConsole) -> int:
    return web.access.port


def get(url: str, host: str | None = None) -> tuple[int, str]:
    request = urllib.request.Request(url, headers={"Host": host} if host else {})
    try:
        with urllib.request.urlopen(request, timeout=10) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as err:
        return err.code, err.read().decode()


def open_ws(port: int, token: str | None = None, origin: str | None = None) -> ClientConnection:
    query = f"?token={token}" if token else ""
    ws: ClientConnection = connect(
        f"ws://127.0.0.1:{port}/ws{query}",
        origin=Origin(origin or f"http://127.0.0.1:{port}"),
        max_size=None,
        open_timeout=10,
    )
    return ws


def until(ws: ClientConnection, kind: str, **match: Any) -> dict[str, Any]:
    while True:
        m = json.loads(ws.recv(timeout=30))
        if m["type"] == kind and all(m.get(k) == v for k, v in match.items()):
            return dict(m)


def test_loopback_page_and_rebinding(local: WebConsole) -> None:
    port = port_of(local)
    status, body = get(f"http://127.0.0.1:{port}/")
    assert status == 200 and 'data-testid="say"' in body
    status, body = get(f"http://127.0.0.1:{port}/", host=f"attacker.example:{port}")
    assert status == 403 and "token" in body
    assert get(f"http://127.0.0.1:{port}/static/vendor/three.module.min.js")[0] == 200


def test_non_loopback_needs_the_token(exposed: WebConsole) -> None:
    port = port_of(exposed)
    assert exposed.url.endswith(f"?token={TOKEN}")
    assert get(f"http://127.0.0.1:{port}/")[0] == 403
    assert get(f"http://127.0.0.1:{port}/?token=wrong-token-0123456789")[0] == 403
    assert get(f"http://127.0.0.1:{port}/?token={TOKEN}")[0] == 200
    for token in (None, "wrong-token-0123456789"):
        with pytest.raises(InvalidStatus) as err:
            open_ws(port, token)
        assert err.value.response.status_code == 403
    with pytest.raises(InvalidStatus):
        open_ws(port, TOKEN, origin="http://evil.example")
    with open_ws(port, TOKEN) as ws:
        assert until(ws, "hello")["lang"] == "en"


def test_oversized_and_malformed_messages_hurt_no_one_else(local: WebConsole) -> None:
    port = port_of(local)
    with open_ws(port) as good, open_ws(port) as bad:
        until(good, "status")
        bad.send(json.dumps({"type": "say", "text": "x" * (MAX_MESSAGE_BYTES * 2)}))
        with pytest.raises(ConnectionClosed) as err:
            while True:
                bad.recv(timeout=10)
        assert err.value.rcvd is not None and err.value.rcvd.code == 1009  # message too big
        with open_ws(port) as sloppy:
            sloppy.send("{this is not json")
            assert until(sloppy, "refused")["kind"] == "malformed"
            sloppy.send(json.dumps({"type": "say", "text": "what is on the platform?"}))
            reply = until(sloppy, "reply")
            assert until(good, "reply", seq=reply["seq"]) == reply  # the other page too


def test_a_taken_port_is_one_line() -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        taken = s.getsockname()[1]
        with pytest.raises(WebError, match=f"cannot listen on 127.0.0.1:{taken}"):
            WebConsole(TalkingRobot(), "en", "127.0.0.1", taken).setup()
