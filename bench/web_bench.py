"""How responsive the web console is, in headless Chromium on the platform scene.

1. Reply latency: the paper's dialogue typed into the page; for each robot reply, the time from
   the robot producing it (the server's clock) to the page showing it and to the next painted
   frame. The budget is 100 ms. Reference in the same run: the same replies without the
   console's delivery barrier (the reply then waits while the arm's planning holds the
   interpreter).
2. Frames per second of the 3-D view over a few seconds: the full view (point cloud, boxes,
   labels, arm), then, as the reference, the same view with the point cloud hidden. Goal: 20.

    python bench/web_bench.py              # both parts, ~2 minutes
    python bench/web_bench.py --no-reference
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from typing import Any

from tqdm import tqdm

from sortbot import data_dir
from sortbot.robot import Robot
from sortbot.web import console as console_module
from sortbot.web.app import WebConsole
from sortbot.web.bridge import RobotBridge
from sortbot.web.headless import launch, open_console, say

#: The paper's request, a question, and a second request once the first is done.
DIALOGUE = (
    ("put the two small green apples into the right basket", "yes"),
    ("what is on the platform?", "put the big red apple into the left basket", "yes"),
)
BUDGET_MS = 100.0
FPS_GOAL = 20.0


def fps(page: Any, seconds: float) -> float:
    """Frames drawn per second with the page drawing every frame (as while the view turns)."""
    page.evaluate("window.sortbot.continuous = true")
    time.sleep(0.5)
    start = page.evaluate("[performance.now(), window.sortbot.frames]")
    time.sleep(seconds)
    end = page.evaluate("[performance.now(), window.sortbot.frames]")
    page.evaluate("window.sortbot.continuous = false")
    return float((end[1] - start[1]) * 1000.0 / (end[0] - start[0]))


def session(browser: Any, seconds: float) -> dict[str, Any]:
    """One console on the platform scene: the dialogue through the page, then the fps."""
    robot = Robot.simulated(data_dir() / "scenes" / "platform.xml", "en", learn=False)
    with WebConsole(RobotBridge(robot), "en", "127.0.0.1", 0) as web:
        if not web.wait_started(900):
            raise SystemExit("the robot did not start")
        page = open_console(browser, web.url)
        page.wait_for_function("window.sortbot.cloudPoints > 0")
        for n, part in enumerate(DIALOGUE, 1):
            for line in part:
                say(page, line, timeout_ms=120_000)
            page.wait_for_function(
                f"document.querySelectorAll('#outcomes li[data-ok]').length >= {n}",
                timeout=300_000,
            )
            page.wait_for_function("!window.sortbot.busy", timeout=300_000)  # the new look
        page.wait_for_function("window.sortbot.replies.every(r => r.painted !== null)")
        # Only replies produced while the page was open (the greeting came before it loaded).
        replies = page.evaluate("window.sortbot.replies.filter(r => r.t > window.sortbot.loadedAt)")
        out = {
            "shown": [r["shown"] - r["t"] for r in replies],
            "painted": [r["painted"] - r["t"] for r in replies],
            "acts": [r["act"] for r in replies],
            "fps": fps(page, seconds),
            "points": page.evaluate("window.sortbot.cloudPoints"),
        }
        page.evaluate("window.sortbot.showCloud(false)")
        out["fps_no_cloud"] = fps(page, seconds)
        out["load"] = os.getloadavg()[0]
        page.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--seconds", type=float, default=5.0, help="seconds of frames to count")
    ap.add_argument("--no-reference", action="store_true", help="skip the no-barrier run")
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright

    runs = ["console"] + ([] if args.no_reference else ["no delivery barrier"])
    results: dict[str, dict[str, Any]] = {}
    with sync_playwright() as p:
        browser = launch(p)
        for name in tqdm(runs, desc="web bench", unit="run"):
            kept = console_module.DELIVERED_TYPES
            if name != "console":
                console_module.DELIVERED_TYPES = frozenset()
            try:
                results[name] = session(browser, args.seconds)
            finally:
                console_module.DELIVERED_TYPES = kept
        browser.close()

    for name, r in results.items():
        print(f"\n== {name}: replies {r['acts']}")
        print("  shown - produced (ms): " + ", ".join(f"{v:.0f}" for v in r["shown"]))
        print("  painted - produced (ms): " + ", ".join(f"{v:.0f}" for v in r["painted"]))
        worst = max(r["painted"])
        print(
            f"  worst {worst:.0f} ms painted, median {statistics.median(r['shown']):.0f} ms shown: "
            f"{worst / BUDGET_MS:.2f} x the {BUDGET_MS:.0f} ms budget"
        )
    r = results["console"]
    print(
        f"\n3-D view, {r['points']} points: {r['fps']:.1f} fps "
        f"({r['fps'] / FPS_GOAL:.2f} x the {FPS_GOAL:.0f} fps goal); "
        f"without the cloud {r['fps_no_cloud']:.1f} fps (ratio {r['fps'] / r['fps_no_cloud']:.2f}); "
        f"load average {r['load']:.1f} on {os.cpu_count()} cores"
    )
    if "no delivery barrier" in results:
        ref = results["no delivery barrier"]
        print(
            f"worst reply delay, console / no barrier: {max(r['painted']):.0f} / "
            f"{max(ref['painted']):.0f} ms = {max(r['painted']) / max(ref['painted']):.2f}"
        )


if __name__ == "__main__":
    main()
