"""The whole robot in one object (the paper's Fig. 2 in one process): a world, a camera, a
session and an arm.

camera frame -> perception -> semantic map -> dialogue -> intention -> planning -> the arm,
then the camera again, so the next turn sees the world as it now is.

The dialogue works on the *perceived* map, with perception's ids. The simulator knows the
world's ids; an intention is translated to them by position before it runs, so the arm moves
to where perception saw the objects (a perception error shows as a failed grasp).
"""

from __future__ import annotations

import contextlib
import functools
import time
from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import replace
from pathlib import Path
from typing import Any, TypeVar

from sortbot.control.outcome import WorldArm, execute_intention
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.session import Session
from sortbot.language.base import Language
from sortbot.language.lexicon import Lexicon
from sortbot.lifecycle import Lifecycle
from sortbot.perception.fusion import fuse
from sortbot.perception.models import ObjectModel
from sortbot.perception.pipeline import perceive
from sortbot.perception.warmup import Warming, announced
from sortbot.planning.planner import Planner
from sortbot.reasoning.cases import PICK_AND_PLACE
from sortbot.reasoning.intention import Intention, return_solution
from sortbot.reasoning.learning import CaseBase
from sortbot.robot.arms import ArmKind, CanBus, open_arm
from sortbot.robot.errors import RobotError
from sortbot.robot.events import (
    Acted,
    Event,
    FrameSeen,
    JointsMoved,
    MapMade,
    ReplyGiven,
    Subscriber,
    Waiting,
)
from sortbot.robot.look import Look, match_to_world
from sortbot.robot.record import record_look, write_report
from sortbot.robot.result import ActResult, Moved, TurnResult
from sortbot.robot.scene_check import SceneCheck, check_scene
from sortbot.robot.self_filter import remove_arm
from sortbot.robot.telling import tell
from sortbot.scene.model import SemanticMap
from sortbot.sim.camera import KinectCamera
from sortbot.sim.world import World

#: Sets up an arm in a (set-up) world and shuts it down on leaving: ``open_arm``'s "sim" or
#: "can", or any other :class:`~sortbot.control.outcome.WorldArm` (a test's faulting modules).
ArmFactory = Callable[[World], AbstractContextManager[WorldArm]]

JOINT_RATE = 30.0  # JointsMoved events per simulated second while the arm moves
#: Camera frames a look fuses (issue 15: objects that one frame's noise drops or breaks up;
#: bench/perception_bench.py --frames 3 measures what it buys).
LOOK_FRAMES = 3


class Robot(Lifecycle):
    """A sorting robot in a simulated world that people talk to.

    Build it with :meth:`simulated`, use it as a context manager (``setup`` builds the world,
    the arm and the planner and takes the first look; ``shutdown`` releases them), then
    ``talk``, ``act``, ``look`` or all three at once with ``turn``::

        with Robot.simulated(read_map("data/scenes/platform.xml"), "en") as robot:
            print(robot.greet().text)
            result = robot.turn("put the big red apple into the left basket")
            result = robot.turn("yes")
            print(result.acts[0].told)  # done: a big red apple is in the left basket

    ``subscribe`` delivers typed events (:mod:`sortbot.robot.events`) as they happen. ``arm``
    is ``"sim"``, ``"can"`` (on the bus ``can`` names) or an :data:`ArmFactory`.
    """

    def __init__(
        self,
        truth: SemanticMap,
        language: Language,
        cases: CaseBase,
        models: tuple[ObjectModel, ...],
        lexicon: Lexicon,
        *,
        arm: ArmKind | ArmFactory = "sim",
        can: CanBus | None = None,
        camera: KinectCamera | None = None,
        record: Path | None = None,
        seed: int = 0,
        learn: bool = True,
        frames: int = LOOK_FRAMES,
    ) -> None:
        if frames < 1:
            raise ValueError(f"a look takes at least one frame, got {frames}")
        self.world = World(truth)  # a map the simulator cannot build fails here
        self.language = language
        self.cases = cases
        self.models = models
        self.lexicon = lexicon
        self.arm_factory: ArmFactory = (
            arm if callable(arm) else functools.partial(open_arm, arm, bus=can)
        )
        self.camera = camera or KinectCamera()
        #: What the scene asks that this workcell cannot do (objects out of view or reach).
        self.scene_check: SceneCheck = check_scene(truth, self.camera)
        self.record = record
        self.seed = seed
        self.frames = frames
        self.learn = learn
        self.looks: list[Look] = []
        self.executed: list[dict[str, Any]] = []  # contracts §4's intentions, in world ids
        #: What each successful sort placed and where from (world ids), oldest first: a return
        #: ("put it back") takes the last of them back to where they came from.
        self.moves: list[tuple[Moved, ...]] = []
        self._subscribers: list[Subscriber] = []
        self._stack: contextlib.ExitStack | None = None
        self._arm: WorldArm | None = None
        self._planner: Planner | None = None
        self._session: Session | None = None
        self._moving = False

    @classmethod
    def simulated(
        cls,
        scene: SemanticMap | Path | int,
        lang: str = "en",
        *,
        arm: ArmKind = "sim",
        can: CanBus | None = None,
        learned: Path | None = None,
        learn: bool = True,
        models: Path | None = None,
        record: Path | None = None,
        seed: int = 0,
        on_problem: Callable[[str], None] | None = None,
        frames: int = LOOK_FRAMES,
    ) -> Robot:
        """A robot in a simulated world built from ``scene``: a ground-truth map, a map file,
        or the seed of a random scene. ``arm``: ``"sim"`` (the simulated arm) or ``"can"``
        (the CAN joint modules on ``can``, the world follows their encoders). Cases learned
        once the world confirms go to ``learned`` (None: kept in memory); ``learn=False``
        learns nothing. ``models``: the perception model database (default: the shipped one).
        ``record``: keep every frame and map in this folder. ``seed``: camera noise.
        ``frames``: camera frames fused per look (their per-pixel median).
        ``on_problem`` is told when learned cases cannot be stored (they stay in memory).

        Raises the error of whatever cannot be loaded (``SceneError``, ``SimError``,
        ``LanguageError``, ``CaseBaseError``, ``PerceptionError``) before anything starts."""
        from sortbot.language.registry import load_language
        from sortbot.perception.models import load_models
        from sortbot.scene import read_map
        from sortbot.sim import random_scene

        if isinstance(scene, int):
            truth = random_scene(scene)
        elif isinstance(scene, Path):
            truth = read_map(scene)
        else:
            truth = scene
        lexicon = Lexicon.load()
        language = load_language(lang, lexicon)
        database = load_models(models)
        cases = CaseBase.load(language, learned_path=learned, on_problem=on_problem)
        return cls(
            truth,
            language,
            cases,
            database,
            lexicon,
            arm=arm,
            can=can,
            record=record,
            seed=seed,
            learn=learn,
            frames=frames,
        )

    # -- lifecycle -------------------------------------------------------------------------
    def setup(self) -> None:
        """Build the world, set up the arm and the planner, look, and start the session."""
        if self._stack is not None:
            return
        stack = contextlib.ExitStack()
        try:
            # perception's kernels load (or compile) while the world is built: the first look
            # does not pay for them; stopped on shutdown, never left inside a kernel at exit
            warming = Warming(self.models)
            stack.callback(warming.stop)
            self._wait("wait_world")
            stack.enter_context(self.world)
            self._arm = stack.enter_context(self.arm_factory(self.world))
            self._planner = stack.enter_context(Planner(self._arm.model))
            stack.callback(self.world.on_step(self._on_step))
            self.world.settle()
            self._stack = stack
            # On a fresh install the kernels compile here (~30 s); a wait over 2 s says so.
            with announced(lambda m: self._emit(Waiting(m)), self.say("wait_kernels")):
                first = self.look()
                warming.wait()  # done before the arm moves: no CPU taken from its bus timing
            self._session = Session(
                first.perceived,
                self.language,
                self.cases,
                lexicon=self.lexicon,
                learn=self.learn,
                retain_after_execution=True,
            )
        except BaseException:
            self._stack = None
            stack.close()
            raise

    def shutdown(self) -> None:
        """Release the planner, the arm and the world (safe to call twice)."""
        stack, self._stack = self._stack, None
        self._arm = self._planner = self._session = None
        if stack is not None:
            stack.close()

    # -- parts -----------------------------------------------------------------------------
    @property
    def arm(self) -> WorldArm:
        return _set_up(self._arm)

    @property
    def planner(self) -> Planner:
        return _set_up(self._planner)

    @property
    def session(self) -> Session:
        return _set_up(self._session)

    @property
    def last_look(self) -> Look:
        if not self.looks:
            raise RobotError("the robot has not looked yet: use it in a 'with' block")
        return self.looks[-1]

    # -- events ----------------------------------------------------------------------------
    def subscribe(self, callback: Subscriber) -> Any:
        """Call ``callback(event)`` for every event from now on; returns a function that
        unsubscribes it."""
        self._subscribers.append(callback)

        def unsubscribe() -> None:
            if callback in self._subscribers:
                self._subscribers.remove(callback)

        return unsubscribe

    def _emit(self, event: Event) -> None:
        for callback in tuple(self._subscribers):
            callback(event)

    def _wait(self, key: str) -> None:
        if self._subscribers:
            self._emit(Waiting(self.say(key)))

    def _on_step(self, steps: int) -> None:
        if not (self._moving and self._subscribers and self._arm is not None):
            return
        dt = self.world.config.time_step
        if steps % max(1, round(1.0 / (JOINT_RATE * dt))) == 0:
            q = self._arm.read_joints().positions
            self._emit(JointsMoved(self._arm.model.joint_names, tuple(q), steps * dt))

    # -- words -----------------------------------------------------------------------------
    def say(self, key: str, **fields: object) -> str:
        """A sentence of the session language's phrasebook."""
        if self._session is not None:
            return self._session.book.say(key, **fields)
        from sortbot.dialogue.phrases import Phrasebook

        return Phrasebook.load(self.language.code).say(key, **fields)

    def sees(self) -> str:
        """``(I see 7 objects.)``: what the last look found."""
        return self.say("i_see", count=len(self.last_look.perceived))

    # -- look, talk, act -------------------------------------------------------------------
    def look(self) -> Look:
        """Render the camera, perceive the frame, match it to the world's objects; the session
        reasons on this map from now on."""
        index = len(self.looks)
        # A still scene seen a few times: what one frame's noise breaks up or makes up does
        # not count (fused: their per-pixel median; the first is the one shown and recorded).
        seeds = [self.seed + index + 1000 * f for f in range(self.frames)]
        renders = [self.camera.render(self.world, seed=s) for s in seeds]
        render = renders[0]
        self._emit(FrameSeen(index, render.frame))
        self._wait("wait_look")
        # The arm out of the frame at its current joints; the table's extent is the plane's.
        joints = self.arm.read_joints().positions
        frames = [remove_arm(r.frame, self.arm.model, joints) for r in renders]
        start = time.perf_counter()
        result = perceive(frames[0] if len(frames) == 1 else fuse(frames), self.models)
        spent = time.perf_counter() - start
        look = Look(
            index, render.frame, result.map, match_to_world(result.map, self.world.truth()), spent
        )
        if self.record is not None:
            record_look(look, self.record)
        self.looks.append(look)
        if self._session is not None:
            self._session.update_scene(look.perceived)
        self._emit(MapMade(look))
        return look

    def greet(self) -> Reply:
        reply = self.session.greet()
        self._emit(ReplyGiven(None, reply))
        return reply

    def talk(self, text: str) -> Reply:
        """One user utterance to the session (contracts §2's reply); nothing moves."""
        reply = self.session.step(text)
        self._emit(ReplyGiven(text, reply))
        return reply

    def act(self, intention: Intention) -> ActResult:
        """Carry out a confirmed intention (perceived ids of the last look) on the arm and check
        it in the world. A ``return`` takes what the last sort placed back to where each object
        was picked from (as the robot recorded it). Ctrl-C while the arm moves is an emergency
        stop: the arm stops and the result says so."""
        look = self.last_look
        render, belief = self.session.render, self.session.belief
        if intention.act == "return":
            in_world = self._return_in_world(intention)
            if in_world is None:
                told = self.say("undo_nothing")
                return self._acted(ActResult(intention, None, told, "nothing_to_return"))
        else:
            missing = [i for i in (*intention.objects, intention.to) if i not in look.to_world]
            if missing:
                told = self.say("unmatched", ids=", ".join(map(str, missing)))
                return self._acted(ActResult(intention, None, told, "unmatched"))
            in_world = replace(
                intention,
                objects=tuple(look.to_world[i] for i in intention.objects),
                to=look.to_world[intention.to],
            )
        came_from = {o: self.world.pose(o)[0] for o in in_world.objects}
        self._wait("wait_act")
        self._moving = True
        try:
            outcome = execute_intention(self.arm, in_world, self.planner)
        except KeyboardInterrupt:
            self.arm.stop()
            return self._acted(
                ActResult(intention, None, self.say("emergency_stop"), "emergency_stop")
            )
        finally:
            self._moving = False
        self.executed.append(
            {
                **in_world.to_json(),
                "ok": outcome.ok,
                "placed": list(outcome.placed),
                "disturbed": list(outcome.disturbed),
            }
        )
        if in_world.act == "sort" and outcome.placed:
            self.moves.append(tuple(Moved(o, came_from[o], in_world.to) for o in outcome.placed))
        elif in_world.act == "return" and outcome.ok:
            self.moves.pop()
        told = tell(outcome, belief, render, look.from_world)
        return self._acted(ActResult(intention, outcome, told))

    def _return_in_world(self, intention: Intention) -> Intention | None:
        """The last sort's objects still in its container, back to where each was picked from
        (world ids and positions; the dialogue's ids may name another look's objects)."""
        if not self.moves:
            return None
        there = [m for m in self.moves[-1] if self.world.container_of(m.object_id) == m.into]
        if not there:
            return None
        steps = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
        now = tuple((m.object_id, self.world.pose(m.object_id)[0]) for m in there)
        return return_solution(
            steps, now, tuple(m.came_from for m in there), there[0].into, self.cases.home
        )

    def _acted(self, result: ActResult) -> ActResult:
        self._emit(Acted(result))
        return result

    def turn(self, text: str) -> TurnResult:
        """``talk``; when the reply executes, ``act`` on each of its intentions in order (a
        failure leaves the rest), tell the session what the world says (a case is learned only
        when it confirms everything) and look again."""
        reply = self.talk(text)
        if reply.act != "execute" or not reply.intentions:
            return TurnResult(reply)
        acts: list[ActResult] = []
        for intention in reply.intentions:
            acts.append(self.act(intention))
            if not acts[-1].ok:
                break
        done = TurnResult(reply, tuple(acts))
        learned = self.session.report_outcome(done.ok)
        return replace(done, learned=learned, look=self.look())

    def stop(self) -> None:
        """Emergency stop: the arm halts now (callable from any thread)."""
        self.arm.stop()

    def write_report(self, path: Path) -> None:
        """Contracts §4's JSON: the executed intentions and the final world."""
        write_report(path, self.executed, self.world)


_Part = TypeVar("_Part")


def _set_up(part: _Part | None) -> _Part:
    """A part the robot has only while it is set up (its arm, planner, session)."""
    if part is None:
        raise RobotError("the robot is not set up: use it in a 'with' block")
    return part
