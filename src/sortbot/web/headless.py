"""Debian's Chromium, headless, driven by Playwright: how the browser tests and the benchmark
open the console. Never ``playwright install`` (it downloads a browser); the apt package is used.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

CHROMIUM = Path("/usr/bin/chromium")
#: Software WebGL in headless mode, and no sandbox (the tests run as root).
CHROMIUM_ARGS = ("--use-gl=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox")


def launch(playwright: Any) -> Any:
    """A headless Chromium browser from ``sync_playwright()``'s handle."""
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=list(CHROMIUM_ARGS))


def open_console(browser: Any, url: str, timeout_ms: float = 60_000) -> Any:
    """A page on the console, once the robot's greeting is shown.

    The page's CSP forbids eval; the page object bypasses it so Playwright can read the probe
    (``window.sortbot``: frames per second, replies shown, arm poses).
    """
    page = browser.new_page(bypass_csp=True, viewport={"width": 1280, "height": 1000})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.errors = errors
    page.goto(url)
    page.wait_for_function(
        "window.sortbot && window.sortbot.replies.length > 0", timeout=timeout_ms
    )
    return page


class Refused(Exception):
    """The console refused the turn (its ``kind``: busy, floor, ...)."""


def say(page: Any, text: str, timeout_ms: float = 60_000) -> dict[str, Any]:
    """Type a turn, press the button, return the robot's reply as the page showed it; raises
    :class:`Refused` when the console refused the turn instead."""
    n, r = page.evaluate("[window.sortbot.replies.length, window.sortbot.refusals.length]")
    page.fill("[data-testid=say]", text)
    page.click("[data-testid=send]")
    page.wait_for_function(
        f"window.sortbot.replies.length > {n} || window.sortbot.refusals.length > {r}",
        timeout=timeout_ms,
    )
    if page.evaluate(f"window.sortbot.refusals.length > {r}"):
        raise Refused(page.evaluate(f"window.sortbot.refusals[{r}]"))
    reply: dict[str, Any] = page.evaluate(f"window.sortbot.replies[{n}]")
    return reply
