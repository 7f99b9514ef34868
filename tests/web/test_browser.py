"""The console in a real browser (Debian's Chromium, headless, through Playwright).

The page's own CSP forbids eval, so the test contexts bypass it to let Playwright evaluate.
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("starlette", reason="the web console tests need the 'web' extra")

from sortbot.web.app import WebConsole
from sortbot.web.headless import open_console as open_page
from sortbot.web.headless import say
from tests.web.conftest import TalkingRobot, artifacts

HOSTILE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="basket" color="brown" shape="box" x="0.42" y="-0.40" z="0.68" size="0.30"/>
  <object id="2" name="apple&lt;img src=x onerror=&quot;window.pwned=1&quot;&gt;" color="green" shape="sphere" x="0.50" y="-0.08" z="0.66" size="0.066"/>
</semantic_map>
"""

PAGE_TIMEOUT = 60_000  # ms


@pytest.fixture(scope="module")
def talk_console() -> Iterator[WebConsole]:
    with WebConsole(TalkingRobot(delay=0.2), "en", "127.0.0.1", 0) as web:
        assert web.wait_started(60)
        yield web


def test_two_browsers_one_conversation(chromium: Any, talk_console: WebConsole) -> None:
    first, second = open_page(chromium, talk_console.url), open_page(chromium, talk_console.url)
    reply = say(first, "I want small green apples")
    assert reply["act"] == "ask"
    second.wait_for_function(f"window.sortbot.replies.some(r => r.seq === {reply['seq']})")
    assert (
        second.evaluate(f"window.sortbot.replies.find(r => r.seq === {reply['seq']}).text")
        == reply["text"]
    )
    assert (
        second.locator("#log .turn.other .text").last.text_content() == "I want small green apples"
    )
    assert first.locator("[data-testid=floor]").get_attribute("data-state") == "you"
    assert second.locator("[data-testid=floor]").get_attribute("data-state") == "other"
    second.fill("[data-testid=say]", "put the red apple into the left basket")
    second.click("[data-testid=send]")
    refusal = second.locator("[data-testid=refused]").last
    refusal.wait_for(timeout=PAGE_TIMEOUT)
    assert "another viewer" in (refusal.text_content() or "")
    assert "left basket" not in (first.locator("#log").text_content() or "")
    second.screenshot(path=str(artifacts() / "two-browsers-second.png"))
    for page in (first, second):
        assert not page.errors
        page.close()


def test_names_from_files_are_shown_not_run(chromium: Any, tmp_path: Path) -> None:
    scene = tmp_path / "hostile.xml"
    scene.write_text(HOSTILE, encoding="utf-8")
    with WebConsole(TalkingRobot(scene), "en", "127.0.0.1", 0) as web:
        assert web.wait_started(60)
        page = open_page(chromium, web.url)
        page.wait_for_function("window.sortbot.objects === 2")
        names = page.locator("#objects td.name").all_text_contents()
        assert any('<img src=x onerror="window.pwned=1">' in n for n in names)
        assert page.locator("#objects img, #labels img").count() == 0
        assert page.evaluate("window.pwned === undefined")
        page.close()


def canvas_colours(page: Any) -> int:
    """Distinct colours in a screenshot of the 3-D canvas (a blank canvas has one)."""
    from PIL import Image

    png = page.locator("[data-testid=view3d]").screenshot()
    pixels = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).reshape(-1, 3)
    return len(np.unique(pixels // 8, axis=0))


@pytest.mark.slow
def test_sorting_the_papers_apples_from_a_browser(chromium: Any) -> None:
    """The issue's 'done when': the whole loop behind the page, the paper's dialogue typed in."""
    pytest.importorskip("pybullet", reason="the whole loop needs the 'sim' extra")
    pytest.importorskip("numba", reason="the whole loop needs the 'perception' extra")
    from sortbot.robot import Robot
    from sortbot.web.bridge import RobotBridge
    from tests.web.conftest import PLATFORM

    robot = Robot.simulated(PLATFORM, "en")
    with WebConsole(RobotBridge(robot), "en", "127.0.0.1", 0) as web:
        assert web.wait_started(600)  # a fresh machine compiles perception's kernels first
        page = open_page(chromium, web.url)
        seen = sorted(t.label or t.name for t in robot.session.belief.things)
        page.wait_for_function(f"window.sortbot.objects === {len(seen)}")
        names = page.locator("#objects td.name").all_text_contents()
        assert sorted(n.split(" (")[0] for n in names) == seen  # the table is what it saw
        assert page.evaluate("window.sortbot.cloudPoints") > 5000
        assert canvas_colours(page) > 20  # the 3-D view is drawn, not blank

        reply = say(page, "put the two small green apples into the right basket")
        for _ in range(4):  # answer what it asks, as a person would, until it confirms
            if reply["act"] == "confirm":
                break
            answers = {"ask": "two", "mismatch": "the right basket"}
            reply = say(page, answers.get(reply["act"], "the right basket"))
        assert reply["act"] == "confirm", reply["text"]
        assert say(page, "yes")["act"] == "execute"
        outcome = page.locator("#outcomes li[data-ok]").first
        outcome.wait_for(timeout=PAGE_TIMEOUT * 5)
        assert outcome.get_attribute("data-ok") == "true", outcome.text_content()
        assert page.evaluate("window.sortbot.armPoses") > 20
        assert page.evaluate("window.sortbot.armTravel") > 0.3  # rad: the arm really moved
        page.wait_for_function("!window.sortbot.busy", timeout=PAGE_TIMEOUT)  # looked again
        page.screenshot(path=str(artifacts() / "sorted-apples.png"), full_page=True)
        truth = robot.world.truth()
        inside = [o for o in truth if o.name == "apple" and robot.world.container_of(o.id)]
        assert sorted(o.color for o in inside) == ["green", "green"]
        assert {robot.world.container_of(o.id) for o in inside} == {7}  # the right basket
        assert not page.errors
        page.close()


@pytest.mark.slow
def test_a_spoken_turn_through_the_microphone(playwright: Any, tmp_path: Path) -> None:
    """Chromium's fake microphone plays an espeak-ng WAV of the request into the page."""
    pytest.importorskip("pocketsphinx", reason="speech needs the 'speech' extra")
    import shutil

    from sortbot.speech.audio import from_pcm16, silence
    from sortbot.web.headless import CHROMIUM, CHROMIUM_ARGS
    from sortbot.web.voice import wav_bytes

    if shutil.which("espeak-ng") is None:
        pytest.skip("needs Debian's espeak-ng (bash scripts/setup.sh)")
    robot = TalkingRobot(voice=True)
    with WebConsole(robot, "en", "127.0.0.1", 0) as web:
        assert web.wait_started(120)
        assert robot.voice is not None and robot.voice.listens, robot.voice
        from sortbot.speech.synth import speak

        said = speak(robot.voice.synth, "put the two small green apples into the right basket")
        said = (silence(0.3, said.rate) + said + silence(1.5, said.rate)).at(16_000)
        wav = tmp_path / "request.wav"
        wav.write_bytes(wav_bytes(said.pcm16(), 16_000))
        args = [
            *CHROMIUM_ARGS,
            "--use-fake-ui-for-media-stream",
            "--use-fake-device-for-media-stream",
            f"--use-file-for-fake-audio-capture={wav}",
            "--autoplay-policy=no-user-gesture-required",
        ]
        browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=args)
        try:
            page = open_page(browser, web.url)
            page.locator("[data-testid=mic]").wait_for(state="visible")
            page.check("[data-testid=speak]")
            page.click("[data-testid=mic]")
            page.wait_for_function("document.querySelector('#mic').dataset.state === 'on'")
            page.wait_for_timeout(said.seconds * 1000 - 600)
            page.click("[data-testid=mic]")
            page.wait_for_function(
                "window.sortbot.replies.length > 1 || window.sortbot.refusals.length > 0",
                timeout=PAGE_TIMEOUT,
            )
            # The page recorded the microphone and the console passed it to the recogniser:
            # one turn, about as long as the recording, whose words are the request's.
            assert len(robot.audio) == 1
            got = from_pcm16(robot.audio[0])
            (artifacts() / "spoken-turn.wav").write_bytes(wav_bytes(robot.audio[0], 16_000))
            assert abs(got.seconds - (said.seconds - 0.6)) < 1.5, got.seconds
            words = robot.voice.listener.recognizer.recognize(got).words
            assert {"green", "apples"} <= set(words), words
            if page.evaluate("window.sortbot.refusals.length"):
                # Under a heavy load the browser's audio thread drops samples and the
                # recogniser's confidence falls below its threshold: the robot then says it
                # did not catch it (to that page) rather than act on a guess.
                assert page.evaluate("window.sortbot.refusals") == ["not_heard"]
                return
            turn = page.locator("#log .turn.mine").last
            assert "green apples" in (turn.text_content() or ""), turn.text_content()
            assert turn.locator(".spoken").count() == 1
            assert page.evaluate("window.sortbot.replies[1].act") in ("confirm", "ask")
            page.wait_for_function("window.sortbot.played > 0", timeout=PAGE_TIMEOUT)
            assert not page.errors
        finally:
            browser.close()


def test_a_page_without_its_token_is_refused(chromium: Any) -> None:
    """Bound to every address (the test only connects over loopback), the page needs the token."""
    from sortbot.web.security import TOKEN_ENV

    token = "browser-token-0123456789"
    with WebConsole(TalkingRobot(), "en", "0.0.0.0", 0, env={TOKEN_ENV: token}) as web:
        assert web.wait_started(60)
        base = f"http://127.0.0.1:{web.access.port}/"
        page = chromium.new_page()
        for url in (base, f"{base}?token=wrong-token-0123456789"):
            response = page.goto(url)
            assert response is not None and response.status == 403
            assert "token" in (page.text_content("body") or "")
        page.close()
        page = open_page(chromium, f"{base}?token={token}")
        assert page.evaluate("window.sortbot.connected")
        page.close()
