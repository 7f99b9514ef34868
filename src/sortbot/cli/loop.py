"""The whole robot in simulation (the paper's Fig. 2 nodes wired in one process):

camera frame -> perception -> semantic map -> dialogue -> intention -> planning -> the arm,
then the camera again, so the next turn sees the world as it now is.

The dialogue works on the *perceived* map, with perception's ids. The simulator knows the
ground-truth ids; an intention is translated to them by position before it runs, so the arm
moves to where perception saw the objects (a perception error shows as a failed grasp).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from sortbot.control.outcome import Outcome, WorldArm, execute_intention
from sortbot.dialogue.session import Session
from sortbot.language.lexicon import Lexicon
from sortbot.perception.models import ObjectModel
from sortbot.perception.pipeline import perceive
from sortbot.planning.planner import Planner
from sortbot.reasoning.belief import Belief, Thing
from sortbot.reasoning.intention import Intention
from sortbot.scene.frames import kinect_to_robot
from sortbot.scene.model import SemanticMap
from sortbot.scene.xml_io import write_map, write_text_atomic
from sortbot.sensor.frame import RGBDFrame, save_npz
from sortbot.sim.camera import KinectCamera
from sortbot.sim.world import World

#: A perceived object further than this from every simulated one has no ground-truth twin.
MATCH_RADIUS = 0.06


@dataclass
class Look:
    """One view of the world: what perception made of it."""

    index: int
    perceived: SemanticMap
    to_truth: dict[int, int]  # perceived id -> ground-truth id


@dataclass
class Loop:
    world: World
    robot: WorldArm
    planner: Planner
    models: tuple[ObjectModel, ...]
    lexicon: Lexicon
    camera: KinectCamera = field(default_factory=KinectCamera)
    record: Path | None = None
    seed: int = 0
    #: Robot-frame box (x, y ranges) the table and the containers occupy: a pass-through filter
    #: that keeps the arm itself (standing behind the table's near edge) out of the map.
    workspace: tuple[tuple[float, float], tuple[float, float]] = ((0.12, 1.2), (-0.8, 0.8))
    looks: list[Look] = field(default_factory=list)
    executed: list[dict[str, Any]] = field(default_factory=list)

    def look(self) -> Look:
        """Render the camera, perceive the frame, and match it to the simulator's objects."""
        render = self.camera.render(self.world, seed=self.seed + len(self.looks))
        frame = workspace_crop(render.frame, self.workspace)
        result = perceive(frame, self.models)
        look = Look(len(self.looks), result.map, self._match(result.map))
        if self.record is not None:
            self.record.mkdir(parents=True, exist_ok=True)
            save_npz(render.frame, self.record / f"frame-{look.index:03d}.npz")
            write_map(result.map, self.record / f"map-{look.index:03d}.xml")
            _save_png(render.frame.rgb, self.record / f"frame-{look.index:03d}.png")
        self.looks.append(look)
        return look

    def _match(self, perceived: SemanticMap) -> dict[int, int]:
        truth = self.world.truth()
        pairs = sorted((math.dist(p.xyz, t.xyz), p.id, t.id) for p in perceived for t in truth)
        out: dict[int, int] = {}
        used: set[int] = set()
        for d, pid, tid in pairs:
            if d > MATCH_RADIUS or pid in out or tid in used:
                continue
            out[pid] = tid
            used.add(tid)
        return out

    def carry_out(self, intention: Intention) -> Outcome | str:
        """Execute a confirmed intention in the simulator; a string says why it could not start."""
        look = self.looks[-1]
        missing = [i for i in (*intention.objects, intention.to) if i not in look.to_truth]
        if missing:
            return "I cannot tell which real object matches what I saw: " + ", ".join(
                map(str, missing)
            )
        in_truth = replace(
            intention,
            objects=tuple(look.to_truth[i] for i in intention.objects),
            to=look.to_truth[intention.to],
        )
        outcome = execute_intention(self.robot, in_truth, self.planner)
        self.executed.append(
            {
                **in_truth.to_json(),
                "ok": outcome.ok,
                "placed": list(outcome.placed),
                "disturbed": list(outcome.disturbed),
            }
        )
        return outcome

    def final_state(self) -> list[dict[str, Any]]:
        """Contracts §4: every object of the world, where it is and the container it is in."""
        out = []
        for o in self.world.truth():
            out.append(
                {
                    "id": o.id,
                    "name": o.name,
                    "xyz": [round(v, 4) for v in o.xyz],
                    "in": self.world.container_of(o.id),
                }
            )
        return out

    def write_json(self, path: Path) -> None:
        doc = {"intentions": self.executed, "objects": self.final_state()}
        write_text_atomic(path, json.dumps(doc, ensure_ascii=False, indent=1) + "\n")


def workspace_crop(
    frame: RGBDFrame, box: tuple[tuple[float, float], tuple[float, float]]
) -> RGBDFrame:
    """Invalidate the depth of pixels outside the workspace box (robot frame, eq. 12)."""
    if frame.mount is None:
        return frame
    pts = frame.points().reshape(-1, 3)
    robot = kinect_to_robot(np.nan_to_num(pts), *_mount(frame))
    (x0, x1), (y0, y1) = box
    keep = (robot[:, 0] >= x0) & (robot[:, 0] <= x1) & (robot[:, 1] >= y0) & (robot[:, 1] <= y1)
    depth = np.where(keep.reshape(frame.depth.shape), frame.depth, 0.0).astype(np.float32)
    return replace(frame, depth=depth)


def _mount(frame: RGBDFrame) -> tuple[float, float, float, float]:
    assert frame.mount is not None
    m = frame.mount
    return (m.theta, m.d, m.l, m.h)


def tell(outcome: Outcome | str, belief: Belief, session: Session, look: Look) -> str:
    """What the robot says after acting, checked against the world."""
    if isinstance(outcome, str):
        return outcome
    back = {tid: pid for pid, tid in look.to_truth.items()}
    render = session.render
    lang = session.language.code
    placed = [belief.get(back[t]) for t in outcome.placed if t in back]
    dest = belief.get(back[outcome.intention.to]) if outcome.intention.to in back else None
    parts: list[str] = []
    if placed and dest is not None:
        what = render.things(placed)
        where = render.container(dest, belief)
        be = render.be(len(placed))
        parts.append(
            f"{what}{'在' if lang == 'zh' else f' {be} in '}{where}{'里' if lang == 'zh' else ''}"
        )
    for o in outcome.objects:
        if not o.placed and o.kind != "not_attempted":
            thing: Thing | None = belief.get(back[o.object_id]) if o.object_id in back else None
            label = render.things([thing]) if thing else str(o.object_id)
            parts.append(f"{label}: {_reason(o.message, o.kind, lang)}")
    if outcome.disturbed:
        parts.append(
            ("碰动了" if lang == "zh" else "moved out of place: ") + str(len(outcome.disturbed))
        )
    head = (
        ("完成：" if outcome.ok else "失败：")
        if lang == "zh"
        else ("done: " if outcome.ok else "failed: ")
    )
    return head + ("；" if lang == "zh" else "; ").join(parts)


def _reason(message: str, kind: object, lang: str) -> str:
    words = {
        "unreachable": ("it is out of my reach", "够不着"),
        "no_ik": ("I found no arm pose to reach it", "找不到能够到它的姿态"),
        "collision": ("every path I found would hit something", "路径会碰到别的东西"),
        "slipped": ("it slipped out of the gripper", "它从夹爪里滑落了"),
        "misplaced": ("it did not end up in the container", "它没有落进容器"),
    }
    if isinstance(kind, str) and kind in words:
        return words[kind][1 if lang == "zh" else 0]
    return message


def script_lines(path: Path | None) -> Iterator[str]:
    import sys

    if path is None:
        if hasattr(sys.stdin, "reconfigure"):
            sys.stdin.reconfigure(errors="replace")
        for line in sys.stdin:
            yield line.rstrip("\n")
        return
    yield from path.read_text(encoding="utf-8", errors="replace").splitlines()


def _save_png(rgb: Any, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.imsave(path, rgb)
