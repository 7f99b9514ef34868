"""The paper's solution parsing node: a confirmed intention becomes control sequences.

For each object of the intention (the solution cut after each "home"), it plans against the
world as it is now (collision checks included), sends the control sequence to the manipulator
control node, waits for its report and for the world after it, and checks that the object is
in the container; then the next object. The outcome (in the ids of the map the intention was
made on) goes to ``outcome``. A failure stops the intention; the arm lets go and goes home
when a safe path exists; the rest is left alone.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from dataclasses import replace

from sortbot.control.outcome import NOT_ATTEMPTED, out_of_place, split_intention
from sortbot.nodes import topics as T
from sortbot.nodes.convert import msg_to_intention, msg_to_map, plan_to_msg
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Node
from sortbot.planning.errors import PlanningError
from sortbot.planning.segment import GripperEvent, Plan
from sortbot.planning.world_state import ObjectPose, WorldState
from sortbot.reasoning.intention import Intention
from sortbot.robot.look import match_to_world

log = logging.getLogger("sortbot.nodes")

REPORT_TIMEOUT = 120.0  # s for the control node to report on one control sequence
FINAL = {"done", "failed", "refused", "interrupted"}
RECOVER = 1000  # part numbers from here on are the recovery sequences


def world_state(objects: rm.SemanticMap, joints: std.JointState) -> WorldState:
    """What the planner knows: every object's class, size and pose, and the arm's joints."""
    poses = tuple(
        ObjectPose(
            o.id,
            o.name,
            o.size,
            (o.position.x, o.position.y, o.position.z),
            (o.orientation.x, o.orientation.y, o.orientation.z, o.orientation.w),
        )
        for o in objects.objects
    )
    return WorldState(poses, tuple(joints.position))


class SolutionParsingNode(Node):
    name = "solution_parsing"

    def start(self) -> None:
        from sortbot.planning.planner import Planner

        self.planner = Planner()
        self.planner.setup()
        self.maps: dict[int, rm.SemanticMap] = {}
        self.world: rm.SemanticMap | None = None
        self.joints: std.JointState | None = None
        self.changed = threading.Condition()
        self.reports: queue.Queue[rm.ArmStatus] = queue.Queue()
        self.todo: queue.Queue[rm.Intention | None] = queue.Queue()
        self.seen: set[str] = set()
        self.pub_sequence = self.publisher(T.CONTROL_SEQUENCE)
        self.pub_outcome = self.publisher(T.OUTCOME)
        self.subscribe(T.SEMANTIC_MAP, self._map)
        self.watch(T.WORLD_OBJECTS, self._world)
        self.watch(T.JOINT_STATES, self._joints)
        self.watch(T.CONTROL_STATUS, self.reports.put)
        self.subscribe(T.INTENTION, self._intention)
        self.worker = threading.Thread(target=self._work, name="solution-parsing", daemon=True)
        self.worker.start()

    def _map(self, msg: rm.SemanticMap) -> None:
        self.maps[msg.look] = msg
        for old in sorted(self.maps)[:-20]:
            del self.maps[old]

    def _world(self, msg: rm.SemanticMap) -> None:
        with self.changed:
            self.world = msg
            self.changed.notify_all()

    def _joints(self, msg: std.JointState) -> None:
        with self.changed:
            self.joints = msg
            self.changed.notify_all()

    def _intention(self, msg: rm.Intention) -> None:
        if msg.id in self.seen:
            return  # the latched intention again (a restart of ours or of the writer)
        self.seen.add(msg.id)
        self.todo.put(msg)

    def stop(self) -> None:
        self.todo.put(None)
        self.worker.join(timeout=5.0)
        self.planner.shutdown()

    # -- the work ----------------------------------------------------------------------------
    def _work(self) -> None:
        while (msg := self.todo.get()) is not None:
            try:
                outcome = self.carry_out(msg)
            except Exception as err:  # said in the outcome, never silently dropped
                log.exception("solution parsing: intention %s failed", msg.id)
                outcome = rm.Outcome(std.Header.now("robot"), msg.id, "failed", text=str(err))
            self.pub_outcome.publish(outcome)

    def _current(
        self, since: std.Time | None = None, timeout: float = 30.0
    ) -> tuple[rm.SemanticMap, std.JointState]:
        """The world and joints, published no earlier than ``since``."""
        deadline = time.monotonic() + timeout
        with self.changed:
            while True:
                w, j = self.world, self.joints
                fresh = since is None or (w is not None and w.header.stamp.seconds >= since.seconds)
                if w is not None and j is not None and fresh:
                    return w, j
                left = deadline - time.monotonic()
                if left <= 0:
                    raise TimeoutError("the world did not report its state")
                self.changed.wait(left)

    def _report(self, intention_id: str, part: int, timeout: float) -> rm.ArmStatus:
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return rm.ArmStatus(
                    std.Header.now("robot"),
                    intention_id,
                    part,
                    0,
                    "interrupted",
                    "timeout",
                    "the control node did not report",
                )
            try:
                report = self.reports.get(timeout=left)
            except queue.Empty:
                continue
            if (
                report.intention_id == intention_id
                and report.part == part
                and report.state in FINAL
            ):
                return report

    def _run(self, plan: Plan, intention_id: str, part: int) -> rm.ArmStatus:
        self.pub_sequence.publish(plan_to_msg(plan, intention_id, part, std.Header.now("robot")))
        return self._report(intention_id, part, REPORT_TIMEOUT + plan.duration)

    def carry_out(self, msg: rm.Intention) -> rm.Outcome:
        perceived = self.maps.get(msg.look)
        world, _ = self._current()
        header = std.Header.now("robot")
        if perceived is None:
            return rm.Outcome(header, msg.id, "failed", text=f"no map of look {msg.look}")
        intention = msg_to_intention(msg)
        to_real = match_to_world(msg_to_map(perceived), msg_to_map(world))
        missing = [i for i in (*intention.objects, intention.to) if i not in to_real]
        if missing:
            objs = tuple(
                rm.ObjectOutcome(i, False, 0, "unmatched", f"object {i} has no real twin")
                for i in intention.objects
            )
            return rm.Outcome(
                header, msg.id, "failed", objs, (), "unmatched: " + ", ".join(map(str, missing))
            )
        real = replace(
            intention,
            objects=tuple(to_real[i] for i in intention.objects),
            to=to_real[intention.to],
        )
        back = {r: p for p, r in to_real.items()}
        before = {o.id: o for o in world.objects}
        results: list[rm.ObjectOutcome] = []
        status = "done"
        for k, part in enumerate(split_intention(real)):
            if status != "done":
                results += [
                    rm.ObjectOutcome(o, False, 0, NOT_ATTEMPTED, "not attempted")
                    for o in part.objects
                ]
                continue
            status, outcomes = self._part(msg.id, k, part)
            results += outcomes
        world, _ = self._current()
        after = {o.id: o for o in world.objects}
        disturbed = tuple(
            back.get(i, i)
            for i, o in after.items()
            if i not in real.objects
            and i != real.to
            and i in before
            and out_of_place(
                _xyz(before[i]), before[i].container or None, _xyz(o), o.container or None
            )
        )
        if status == "done" and (disturbed or not all(o.placed for o in results)):
            status = "failed"
        mapped = tuple(replace(o, object_id=back.get(o.object_id, o.object_id)) for o in results)
        return rm.Outcome(std.Header.now("robot"), msg.id, status, mapped, disturbed, "")

    def _part(
        self, intention_id: str, k: int, part: Intention
    ) -> tuple[str, list[rm.ObjectOutcome]]:
        world, joints = self._current()
        try:
            plan = self.planner.plan(part, world_state(world, joints))
        except PlanningError as err:
            return "failed", [
                rm.ObjectOutcome(o, False, 0, err.kind, str(err)) for o in part.objects
            ]
        report = self._run(plan, intention_id, k)
        if report.state == "refused":
            return "duplicate", [
                rm.ObjectOutcome(o, False, 0, "duplicate", report.message) for o in part.objects
            ]
        if report.state == "interrupted":
            return "interrupted", [
                rm.ObjectOutcome(o, False, 0, report.kind or "interrupted", report.message)
                for o in part.objects
            ]
        world, _ = self._current(since=report.header.stamp)
        where = {o.id: o.container for o in world.objects}
        if report.state == "failed":
            self._recover(intention_id, k, world)
            return "failed", [
                rm.ObjectOutcome(o, False, where.get(o, 0), report.kind, report.message)
                for o in part.objects
            ]
        out = [
            rm.ObjectOutcome(o, True, part.to)
            if where.get(o) == part.to
            else rm.ObjectOutcome(
                o, False, where.get(o, 0), "misplaced", f"object {o} is not in {part.to}"
            )
            for o in part.objects
        ]
        return ("done" if all(o.placed for o in out) else "failed"), out

    def _recover(self, intention_id: str, k: int, world: rm.SemanticMap) -> None:
        """Let go of anything held and go home, when a collision-free path exists."""
        _, joints = self._current()
        try:
            home = self.planner.plan_home(world_state(world, joints))
        except PlanningError:
            return  # no safe way home: the arm stays where it is
        steps = (GripperEvent("open", "open after a failure"), *home.steps)
        self._run(replace(home, steps=steps), intention_id, RECOVER + k)


def _xyz(o: rm.SemanticObject) -> tuple[float, float, float]:
    return (o.position.x, o.position.y, o.position.z)
