"""Benchmark: randomized pick-and-place tasks in the simulator, end to end from an intention.

Each task is the paper's action sequence (contracts §2) for one random loose object of a
``random_scene(seed)`` into one of its two containers, planned against the true world state and
executed with physics. Success: the object ends inside the named container and nothing else
moved out of place (into or out of a container, or on the table by 3 cm; what lies in a
container is in place while it stays in it). Two tasks share each scene (the second sees the
first in its container). Planning time is raced against a reference planner in the same run: one PyBullet
``calculateInverseKinematics`` call per waypoint, without iteration, trajectories or collision
checks (what a naive solution-parsing node would do); its position residuals are printed too.

Targets (issue 5): success >= 99%, planning < 50 ms per object.

    python bench/pick_place_bench.py [--tasks 200] [--seed 0] [--json OUT.json]
"""

from __future__ import annotations

import argparse
import collections
import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from sortbot.control.outcome import execute_intention
from sortbot.control.sim import SimRobot
from sortbot.planning.arm import ArmModel
from sortbot.planning.collision import CollisionScene
from sortbot.planning.kinematics import top_down
from sortbot.planning.planner import Planner
from sortbot.planning.solution import parse_solution, pick_place
from sortbot.planning.world_state import WorldState, state_of_world
from sortbot.reasoning.cases import PICK_AND_PLACE
from sortbot.reasoning.intention import Intention, reuse_solution
from sortbot.scene import SemanticMap
from sortbot.sim import World, random_scene

STEPS = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
TASKS_PER_SCENE = 2


def _quat(pose: np.ndarray[Any, Any]) -> list[float]:
    from sortbot.planning.collision import _quaternion

    return _quaternion(pose[:3, :3])


class ReferencePlanner:
    """One PyBullet IK call per waypoint on the same kinematic copy: no iteration, no checks."""

    def __init__(self, scene: CollisionScene) -> None:
        self.scene = scene
        self.model: ArmModel = scene.model

    def plan(self, intention: Intention, state: WorldState) -> tuple[float, list[float]]:
        """Seconds taken and the position residual (m) of each waypoint's single IK call."""
        started = time.perf_counter()
        p, cid, arm = self.scene._p, self.scene._cid, self.scene._arm
        residuals = []
        for run in parse_solution(intention):
            pp = pick_place(self.model, run, intention.to, state)
            for xyz in (pp.pregrasp, pp.grasp, pp.lift, pp.above_release, pp.release):
                target = top_down(*xyz, pp.yaw)
                flange = target[:3, 3] - target[:3, 2] * self.model.tcp_offset
                self.scene.set_joints(self.model.home)
                q = p.calculateInverseKinematics(
                    arm,
                    self.scene._joint_index[-1],
                    flange.tolist(),
                    _quat(target),
                    physicsClientId=cid,
                )
                self.scene.set_joints(np.asarray(q[:6]))
                link = p.getLinkState(
                    arm,
                    self.scene._joint_index[-1],
                    computeForwardKinematics=1,
                    physicsClientId=cid,
                )
                residuals.append(float(np.linalg.norm(np.asarray(link[4]) - flange)))
        return time.perf_counter() - started, residuals


def _task(scene: SemanticMap, rng: np.random.Generator, done: set[int]) -> Intention:
    loose = [o for o in scene if o.name not in ("basket", "box") and o.id not in done]
    containers = [o for o in scene if o.name in ("basket", "box")]
    obj = loose[int(rng.integers(len(loose)))]
    dest = containers[int(rng.integers(len(containers)))]
    return reuse_solution(STEPS, ((obj.id, obj.xyz),), (dest.id, dest.xyz), (0.0, 0.0, 0.789))


def _pct(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else float("nan")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tasks", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0, help="first scene seed")
    parser.add_argument("--json", type=Path, help="write the figures and every task here")
    args = parser.parse_args(argv)

    rng = np.random.default_rng(args.seed)
    records: list[dict[str, Any]] = []
    failures: collections.Counter[str] = collections.Counter()
    plan_s: list[float] = []
    ref_s: list[float] = []
    ref_residual: list[float] = []
    sim_s: list[float] = []
    wall_s: list[float] = []
    bar = tqdm(total=args.tasks, desc="pick-and-place", unit="task")
    with Planner() as planner:
        reference = ReferencePlanner(planner._scene)
        seed = args.seed
        while len(records) < args.tasks:
            scene = random_scene(seed)
            with World(scene) as world, SimRobot(world, planner.model) as robot:
                done: set[int] = set()
                for _ in range(min(TASKS_PER_SCENE, args.tasks - len(records))):
                    truth = world.truth()
                    intention = _task(truth, rng, done)
                    state = state_of_world(world, robot.read_joints().positions)
                    r_time, residuals = reference.plan(intention, state)
                    outcome = execute_intention(robot, intention, planner)
                    obj = outcome.objects[0]
                    kind = (
                        obj.kind if not obj.placed else ("disturbed" if outcome.disturbed else None)
                    )
                    if kind is not None:
                        failures[str(kind)] += 1
                    if obj.planning_s > 0:
                        plan_s.append(obj.planning_s)
                        ref_s.append(r_time)
                        ref_residual += residuals
                    if obj.placed:
                        sim_s.append(obj.execution_s)
                        wall_s.append(obj.wall_s)
                    done.add(obj.object_id)
                    records.append(
                        {
                            "seed": seed,
                            "object": obj.object_id,
                            "to": intention.to,
                            "ok": outcome.ok,
                            "kind": kind,
                            "message": outcome.sentence,
                            "planning_ms": round(obj.planning_s * 1000, 2),
                            "reference_ms": round(r_time * 1000, 2),
                            "sim_s": round(obj.execution_s, 3),
                            "wall_s": round(obj.wall_s, 3),
                        }
                    )
                    bar.update(1)
                    bar.set_postfix(ok=sum(r["ok"] for r in records))
            seed += 1
    bar.close()

    n = len(records)
    ok = sum(r["ok"] for r in records)
    ratio = statistics.median(plan_s) / statistics.median(ref_s) if plan_s else float("nan")
    rows = [
        ("tasks", f"{n}", ""),
        ("success", f"{ok}/{n} = {ok / n:.1%}", ">= 99%"),
        ("planning per object, median", f"{statistics.median(plan_s) * 1000:.1f} ms", "< 50 ms"),
        (
            "planning per object, mean / p95 / max",
            f"{statistics.mean(plan_s) * 1000:.1f} / {_pct(plan_s, 95) * 1000:.1f} / {max(plan_s) * 1000:.1f} ms",
            "",
        ),
        (
            "reference (1 PyBullet IK per waypoint), median",
            f"{statistics.median(ref_s) * 1000:.2f} ms",
            "",
        ),
        ("planning / reference (medians)", f"{ratio:.1f}x", ""),
        (
            "reference IK residual, median / max",
            f"{statistics.median(ref_residual) * 1000:.1f} / {max(ref_residual) * 1000:.0f} mm",
            "ours < 0.2 mm",
        ),
        ("execution per object, simulated", f"{statistics.mean(sim_s):.2f} s (mean)", ""),
        ("execution per object, wall", f"{statistics.mean(wall_s):.2f} s (mean)", ""),
    ]
    width = max(len(r[0]) for r in rows)
    print()
    print(f"{'measure':<{width}}  {'value':<36}  target")
    print(f"{'-' * width}  {'-' * 36}  ------")
    for name, value, target in rows:
        print(f"{name:<{width}}  {value:<36}  {target}")
    print()
    print("failures by kind:", dict(failures) if failures else "none")
    for r in records:
        if not r["ok"]:
            print(f"  seed {r['seed']} object {r['object']} -> {r['to']}: {r['message']}")
    if args.json:
        args.json.write_text(
            json.dumps(
                {"figures": {k: v for k, v, _ in rows}, "failures": failures, "tasks": records},
                indent=1,
            ),
            encoding="utf-8",
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
