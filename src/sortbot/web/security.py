"""Who may use the console: the bind address, the token, the Host and Origin of a request, and
how much a connection may send. Pure functions and small values; the server only asks them.

On a loopback bind only this machine can connect, so no token is needed, but the Host header
must still name loopback (a web page elsewhere could otherwise reach it by DNS rebinding). On
any other address a token is required: random and printed once, or from ``SORTBOT_WEB_TOKEN``.
"""

from __future__ import annotations

import hmac
import ipaddress
import secrets
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from urllib.parse import urlsplit

from sortbot.web.errors import WebError

TOKEN_ENV = "SORTBOT_WEB_TOKEN"
MIN_TOKEN_LENGTH = 16
#: Bytes of one websocket message the transport accepts (larger ones close that connection):
#: a spoken turn of 12 s at 16 kHz PCM16 and a little more.
MAX_MESSAGE_BYTES = 400 * 1024
#: Bytes of one text (JSON) message.
MAX_TEXT_BYTES = 16 * 1024
#: Characters of one user turn (a sentence, not a document).
MAX_TURN_CHARS = 500
LOOPBACK_NAMES = ("localhost",)


def is_loopback(host: str) -> bool:
    """Whether ``host`` (an address or ``localhost``) is this machine only.

    >>> is_loopback("127.0.0.1"), is_loopback("::1"), is_loopback("0.0.0.0")
    (True, True, False)
    """
    if host.lower() in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class Access:
    """The access policy of one running console."""

    host: str
    port: int
    token: str | None  # None: loopback bind, no token asked

    @property
    def loopback(self) -> bool:
        return is_loopback(self.host)

    def url(self, with_token: bool = True) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        base = f"http://{host}:{self.port}/"
        return f"{base}?token={self.token}" if with_token and self.token else base

    def token_ok(self, given: str | None) -> bool:
        """The token check (constant time); always true when no token is asked."""
        if self.token is None:
            return True
        return given is not None and hmac.compare_digest(given.encode(), self.token.encode())

    def host_ok(self, host_header: str | None) -> bool:
        """A loopback console answers only requests addressed to loopback (DNS rebinding)."""
        if host_header is None:
            return False
        if not self.loopback:
            return True
        name = urlsplit(f"//{host_header}").hostname or ""
        return is_loopback(name)

    def origin_ok(self, origin: str | None, host_header: str | None) -> bool:
        """A websocket must come from this console's own page: same scheme-less host and port.

        >>> a = Access("127.0.0.1", 8000, None)
        >>> a.origin_ok("http://127.0.0.1:8000", "127.0.0.1:8000")
        True
        >>> a.origin_ok("http://evil.example", "127.0.0.1:8000")
        False
        """
        if origin is None or host_header is None or not self.host_ok(host_header):
            return False
        parts = urlsplit(origin)
        return parts.scheme in ("http", "https") and parts.netloc.lower() == host_header.lower()


def make_access(host: str, port: int, env: Mapping[str, str]) -> Access:
    """The policy for a bind: no token on loopback, else ``SORTBOT_WEB_TOKEN`` or a random one."""
    if not (0 <= port <= 65535):
        raise WebError(f"port {port} is not between 0 and 65535", "address")
    if is_loopback(host):
        return Access(host, port, None)
    token = env.get(TOKEN_ENV)
    if token is not None and len(token) < MIN_TOKEN_LENGTH:
        raise WebError(f"{TOKEN_ENV} must be at least {MIN_TOKEN_LENGTH} characters long", "token")
    return Access(host, port, token or secrets.token_urlsafe(24))


@dataclass
class RateLimiter:
    """A token bucket: ``rate`` messages a second, bursts of ``burst``.

    >>> t = [0.0]
    >>> r = RateLimiter(rate=1.0, burst=2, clock=lambda: t[0])
    >>> [r.allow() for _ in range(3)]
    [True, True, False]
    >>> t[0] = 1.0; r.allow()
    True
    """

    rate: float = 4.0
    burst: int = 8
    clock: Callable[[], float] = time.monotonic
    _tokens: float = field(init=False)
    _last: float = field(init=False)

    def __post_init__(self) -> None:
        self._tokens = float(self.burst)
        self._last = self.clock()

    def allow(self) -> bool:
        now = self.clock()
        self._tokens = min(float(self.burst), self._tokens + (now - self._last) * self.rate)
        self._last = now
        if self._tokens >= 1.0:
            self._tokens -= 1.0
            return True
        return False
