"""The hub without a network: many viewers, one floor, refusals with reasons."""

from __future__ import annotations

import asyncio
import json
from collections.abc import Awaitable, Callable

from sortbot.web.console import Console, Viewer
from sortbot.web.page import load_phrases
from sortbot.web.protocol import Message
from tests.web.conftest import TalkingRobot


def drain(viewer: Viewer) -> list[Message]:
    out = []
    while not viewer.queue.empty():
        m = viewer.queue.get_nowait()
        viewer.queue.task_done()
        assert m is not None
        out.append(m)
    return out


def say(text: str) -> str:
    return json.dumps({"type": "say", "text": text})


def run(body: Callable[[Console], Awaitable[None]], robot: TalkingRobot) -> None:
    async def main() -> None:
        console = Console(robot, load_phrases(robot.lang), robot.lang)
        await console.start()
        try:
            await body(console)
        finally:
            await console.stop()

    asyncio.run(main())


def of(messages: list[Message], kind: str) -> list[Message]:
    return [m for m in messages if m["type"] == kind]


def test_every_viewer_sees_the_same_conversation(talking: TalkingRobot) -> None:
    async def body(console: Console) -> None:
        a, b = console.join(), console.join()
        greet_a, greet_b = of(drain(a), "reply"), of(drain(b), "reply")
        assert greet_a == greet_b and greet_a[0]["reply"]["act"] == "greet"
        await console.receive(a, say("put the two small green apples into the right basket"))
        await console.idle()
        ma, mb = drain(a), drain(b)
        assert [m["text"] for m in of(ma, "turn")] == [m["text"] for m in of(mb, "turn")]
        assert of(ma, "turn")[0]["from"] == a.id
        assert of(ma, "reply") == of(mb, "reply")
        assert of(ma, "reply")[0]["reply"]["act"] == "confirm"
        late = console.join()  # a page opened later gets the whole conversation so far
        assert len(of(drain(late), "reply")) == 2

    run(body, talking)


def test_a_second_viewer_is_refused_during_a_discussion(talking: TalkingRobot) -> None:
    async def body(console: Console) -> None:
        a, b = console.join(), console.join()
        await console.receive(a, say("I want small green apples"))
        await console.idle()
        assert of(drain(a), "reply")[-1]["reply"]["act"] == "ask"
        drain(b)
        await console.receive(b, say("put the red apple into the left basket"))
        refused = of(drain(b), "refused")
        assert refused[0]["kind"] == "floor" and "another viewer" in refused[0]["reason"]
        assert talking.heard == ["I want small green apples"]  # never reached the dialogue
        assert not of(drain(a), "turn")  # the first person's dialogue shows nothing of it
        for line in ("two", "the right basket", "yes"):
            await console.receive(a, say(line))
            await console.idle()
        assert of(drain(a), "reply")[-1]["reply"]["act"] == "execute"
        assert console.floor is None  # the discussion ended: anyone may speak
        await console.receive(b, say("what is on the platform?"))
        await console.idle()
        assert of(drain(b), "reply")[-1]["reply"]["act"] == "inform"

    run(body, talking)


def test_turns_while_the_robot_works_are_refused_not_queued() -> None:
    robot = TalkingRobot(delay=0.3)

    async def body(console: Console) -> None:
        a, b = console.join(), console.join()
        await console.receive(a, say("what is on the platform?"))
        await console.receive(a, say("and again"))
        await console.receive(b, say("hello"))
        assert of(drain(a), "refused")[0]["kind"] == "busy"
        assert of(drain(b), "refused")[0]["kind"] == "busy"
        await console.idle()
        assert robot.heard == ["what is on the platform?"]

    run(body, robot)


def test_leaving_gives_the_floor_back(talking: TalkingRobot) -> None:
    async def body(console: Console) -> None:
        a, b = console.join(), console.join()
        await console.receive(a, say("I want small green apples"))
        await console.idle()
        assert console.floor == a.id
        console.leave(a)
        drain(b)
        await console.receive(b, say("what is on the platform?"))
        await console.idle()
        assert not of(drain(b), "refused")

    run(body, talking)


def test_an_idle_discussion_times_out(talking: TalkingRobot) -> None:
    now = [0.0]

    async def main() -> None:
        console = Console(talking, load_phrases("en"), "en", floor_timeout=60, clock=lambda: now[0])
        await console.start()
        a, b = console.join(), console.join()
        await console.receive(a, say("I want small green apples"))
        await console.idle()
        now[0] = 30.0
        await console.receive(b, say("what is on the platform?"))
        assert of(drain(b), "refused")[-1]["kind"] == "floor"
        now[0] = 100.0
        await console.receive(b, say("what is on the platform?"))
        await console.idle()
        assert of(drain(b), "reply")[-1]["reply"]["act"] == "inform"
        await console.stop()

    asyncio.run(main())


def test_bad_and_flooding_messages_hurt_only_their_sender(talking: TalkingRobot) -> None:
    async def body(console: Console) -> None:
        a, b = console.join(), console.join()
        drain(a), drain(b)
        await console.receive(a, "{not json")
        await console.receive(a, b"\x00binary")
        kinds = [m["kind"] for m in of(drain(a), "refused")]
        assert kinds == ["malformed", "malformed"]
        for _ in range(20):
            await console.receive(a, "{}")
        assert "rate" in [m["kind"] for m in of(drain(a), "refused")]
        assert not drain(b)  # the other page saw none of it
        await console.receive(b, say("what is on the platform?"))
        await console.idle()
        assert of(drain(b), "reply")

    run(body, talking)


def test_a_page_that_falls_behind_is_let_go(talking: TalkingRobot) -> None:
    async def body(console: Console) -> None:
        slow, fine = console.join(), console.join()
        for i in range(600):
            console.publish({"type": "error", "text": str(i)})
            drain(fine)
        assert slow.dropped and slow.id not in console.viewers
        assert fine.id in console.viewers

    run(body, talking)


def test_a_chinese_console() -> None:
    robot = TalkingRobot(lang="zh")

    async def body(console: Console) -> None:
        a = console.join()
        assert of(drain(a), "hello")[0]["lang"] == "zh"
        await console.receive(a, "oops")
        assert of(drain(a), "refused")[0]["reason"] == "控制台看不懂这条消息，已忽略。"
        await console.receive(a, say("把两个小青苹果放到右边的篮子里"))
        await console.idle()
        reply = of(drain(a), "reply")[-1]["reply"]
        assert reply["act"] == "confirm" and "苹果" in reply["text"]

    run(body, robot)
