"""The robot behind the console: the whole loop in simulation (the same as ``sortbot run``),
turned into the console's messages. The only module of the console that knows the robot's API.

It runs in one worker thread (the simulator is not shared between threads); ``emit`` is called
from that thread and must be thread-safe (the console hands it to its event loop).
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sortbot.dialogue.reply import Reply
from sortbot.scene.model import SemanticMap
from sortbot.web.protocol import Message, objects_message, reply_message
from sortbot.web.scene3d import arm_message, camera_message, cloud_message, table_message

Emit = Callable[[Message], None]
#: Wall-clock seconds between two arm poses sent while it moves (30 a second).
ARM_PERIOD = 1.0 / 30.0


@dataclass(frozen=True)
class RobotConfig:
    """What ``sortbot serve`` builds: a world from ``scene``, talked to in ``lang``."""

    scene: SemanticMap
    lang: str = "en"
    learned: Path | None = None  # learned cases; None keeps them in memory
    models: Path | None = None
    seed: int = 0


class SimulatedRobot:
    """World, camera, perception, dialogue and the simulated arm; one turn at a time."""

    def __init__(self, config: RobotConfig) -> None:
        self.config = config
        self._stack = contextlib.ExitStack()
        self._emit: Emit = lambda _m: None
        self._seq = 0
        self._last_arm = 0.0
        self._table_top: float | None = None
        self.loop: Any = None
        self.session: Any = None

    def start(self, emit: Emit) -> None:
        """Build the world, look, greet: every message a new page needs is emitted."""
        from sortbot.cli.loop import Loop
        from sortbot.dialogue.session import Session
        from sortbot.language.lexicon import Lexicon
        from sortbot.language.registry import load_language
        from sortbot.perception.models import load_models
        from sortbot.planning.planner import Planner
        from sortbot.reasoning.learning import CaseBase
        from sortbot.sim import World
        from sortbot.sim.world import TABLE_SIZE, TABLE_TOP

        self._emit = emit
        c = self.config
        lexicon = Lexicon.load()
        language = load_language(c.lang, lexicon)
        models = load_models(c.models)
        cases = CaseBase.load(language, learned_path=c.learned)
        world = self._stack.enter_context(World(c.scene))
        arm = self._stack.enter_context(_watched_arm(world, self._arm_moved))
        planner = self._stack.enter_context(Planner(arm.model))
        world.settle()
        camera = _kept_camera()
        self.loop = Loop(world, arm, planner, models, lexicon, camera=camera, seed=c.seed)
        self._table_top = TABLE_TOP
        emit(table_message(world.config.table_x, TABLE_SIZE, TABLE_TOP, arm.model.mount))
        self._arm_moved(force=True)
        look = self.loop.look()
        self.session = Session(
            look.perceived, language, cases, lexicon=lexicon, retain_after_execution=True
        )
        self._emit_look()
        self._reply(self.session.greet())

    def say(self, text: str) -> Reply:
        """One user turn: the reply, and when it executes, the action, its outcome, a new look."""
        from sortbot.cli.loop import tell
        from sortbot.control.outcome import Outcome

        reply: Reply = self.session.step(text)
        self._reply(reply)
        if reply.act != "execute" or reply.intention is None:
            return reply
        belief, look = self.session.belief, self.loop.looks[-1]
        outcome = self.loop.carry_out(reply.intention)
        self._arm_moved(force=True)
        ok = isinstance(outcome, Outcome) and outcome.ok
        self._emit(
            {
                "type": "outcome",
                "ok": ok,
                "text": tell(outcome, belief, self.session, look),
                "placed": list(outcome.placed) if isinstance(outcome, Outcome) else [],
                "disturbed": list(outcome.disturbed) if isinstance(outcome, Outcome) else [],
            }
        )
        self.session.report_outcome(ok)
        self.session.update_scene(self.loop.look().perceived)
        self._emit_look()
        return reply

    def stop(self) -> None:
        self._stack.close()

    # -- messages ---------------------------------------------------------------------------
    def _reply(self, reply: Reply) -> None:
        self._seq += 1
        self._emit(reply_message(self._seq, reply, time.time()))

    def _emit_look(self) -> None:
        render = self.loop.camera.last
        self._emit(camera_message(render.frame.rgb))
        self._emit(
            cloud_message(render.frame, workspace=self.loop.workspace, table_top=self._table_top)
        )
        self._emit({"type": "objects", "objects": objects_message(self.session.belief)})

    def _arm_moved(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self._last_arm < ARM_PERIOD:
            return
        self._last_arm = now
        arm = self.loop.robot if self.loop is not None else None
        if arm is None:
            return
        self._emit(arm_message(arm.model, np.asarray(arm.read_joints().positions)))


def _kept_camera_class() -> Any:
    from sortbot.sim.camera import KinectCamera, Render

    class KeptCamera(KinectCamera):
        """The Kinect that keeps its last render (the page shows the frame the robot saw)."""

        last: Render

        def render(self, world: Any, seed: int = 0) -> Render:
            out = super().render(world, seed)
            object.__setattr__(self, "last", out)
            return out

    return KeptCamera


def _kept_camera() -> Any:
    return _kept_camera_class()()


def _watched_arm(world: Any, moved: Callable[[], None]) -> Any:
    from sortbot.control.sim import SimRobot

    class WatchedArm(SimRobot):
        """The simulated arm, telling the console its joints while it moves."""

        def _step(self) -> None:
            super()._step()
            moved()

    return WatchedArm(world)
