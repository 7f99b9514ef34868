from __future__ import annotations

import pytest

from sortbot.web.errors import WebError
from sortbot.web.security import TOKEN_ENV, Access, RateLimiter, is_loopback, make_access


@pytest.mark.parametrize(
    ("host", "loop"),
    [("127.0.0.1", True), ("127.3.2.1", True), ("::1", True), ("[::1]", True),
     ("localhost", True), ("0.0.0.0", False), ("192.168.1.5", False), ("::", False),
     ("example.org", False)],
)  # fmt: skip
def test_loopback(host: str, loop: bool) -> None:
    assert is_loopback(host) is loop


def test_loopback_needs_no_token_other_addresses_do() -> None:
    assert make_access("127.0.0.1", 8000, {}).token is None
    a = make_access("0.0.0.0", 8000, {})
    b = make_access("0.0.0.0", 8000, {})
    assert a.token and b.token and a.token != b.token and len(a.token) >= 24
    assert a.url().endswith(f"?token={a.token}")
    assert make_access("0.0.0.0", 1, {TOKEN_ENV: "x" * 20}).token == "x" * 20


def test_short_or_bad_settings_are_refused() -> None:
    with pytest.raises(WebError, match="at least 16"):
        make_access("0.0.0.0", 1, {TOKEN_ENV: "short"})
    with pytest.raises(WebError, match="port"):
        make_access("127.0.0.1", 70000, {})


def test_token_check() -> None:
    a = Access("0.0.0.0", 8000, "s3cret-token-0123456789")
    assert a.token_ok("s3cret-token-0123456789")
    assert not a.token_ok(None)
    assert not a.token_ok("")
    assert not a.token_ok("s3cret-token-012345678")
    assert Access("127.0.0.1", 8000, None).token_ok(None)


def test_host_header_on_loopback_blocks_rebinding() -> None:
    a = Access("127.0.0.1", 8000, None)
    assert a.host_ok("127.0.0.1:8000") and a.host_ok("localhost:8000") and a.host_ok("[::1]:8000")
    assert not a.host_ok("attacker.example:8000")
    assert not a.host_ok(None)
    assert Access("0.0.0.0", 8000, "t" * 20).host_ok("robot.lab:8000")


def test_origin_must_be_the_page_itself() -> None:
    a = Access("0.0.0.0", 8000, "t" * 20)
    assert a.origin_ok("http://robot.lab:8000", "robot.lab:8000")
    assert not a.origin_ok("http://robot.lab:8001", "robot.lab:8000")
    assert not a.origin_ok("http://evil.example", "robot.lab:8000")
    assert not a.origin_ok("null", "robot.lab:8000")
    assert not a.origin_ok(None, "robot.lab:8000")
    assert not a.origin_ok("file://robot.lab:8000", "robot.lab:8000")


def test_rate_limiter_refills() -> None:
    now = [0.0]
    r = RateLimiter(rate=2.0, burst=3, clock=lambda: now[0])
    assert [r.allow() for _ in range(4)] == [True, True, True, False]
    now[0] = 0.5
    assert r.allow() and not r.allow()
    now[0] = 100.0
    assert sum(r.allow() for _ in range(10)) == 3
