"""``sortbot run``: the whole loop in simulation, scripted (contracts §4)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import pytest

from sortbot import data_dir

if TYPE_CHECKING:
    from tests.conftest import Sortbot

SCENE = str(data_dir() / "scenes" / "platform.xml")

pytestmark = pytest.mark.slow  # every test here builds the simulated world

pytest.importorskip("pybullet", reason="the simulator is the 'sim' extra: bash scripts/setup.sh")
pytest.importorskip("numba", reason="perception is the 'perception' extra: bash scripts/setup.sh")


def test_the_papers_task_end_to_end(tmp_path: Path, sortbot: Sortbot) -> None:
    script = tmp_path / "lines.txt"
    script.write_text(
        "I want small green apples\ntwo\nput them into the right basket\nyes\n"
        "what is in the right basket?\n",
        encoding="utf-8",
    )
    out, rec, learned = tmp_path / "run.json", tmp_path / "rec", tmp_path / "learned-en.json"
    r = sortbot(
        "run",
        "--scene",
        SCENE,
        "--script",
        str(script),
        "--json",
        str(out),
        "--record",
        str(rec),
        "--learned",
        str(learned),
        "--explain",
    )
    assert r.returncode == 0, r.stderr
    assert "Robot: done: two small green apples are in the right basket" in r.stdout
    assert "There are two small green apples in the right basket." in r.stdout
    doc = json.loads(out.read_text(encoding="utf-8"))
    (intention,) = doc["intentions"]
    assert sorted(intention["objects"]) == [4, 5] and intention["to"] == 7 and intention["ok"]
    where = {o["id"]: o["in"] for o in doc["objects"]}
    assert where == {1: None, 2: None, 3: None, 4: 7, 5: 7, 6: None, 7: None}
    assert sorted(p.name for p in rec.glob("map-*.xml")) == ["map-000.xml", "map-001.xml"]
    assert len(list(rec.glob("frame-*.png"))) == 2
    # The request had no close case and the world confirmed it: it is learned, in a valid file.
    assert "  note: learned as case learned-1" in r.stdout
    cases = json.loads(learned.read_text(encoding="utf-8"))["cases"]
    assert [c["problem"] for c in cases] == ["I want small green apples"]
    assert len(cases[0]["final_state"]["objects"]) == 2  # perception's ids for the two apples


def test_run_bad_input(tmp_path: Path, sortbot: Sortbot) -> None:
    r = sortbot("run", "--scene", SCENE, "--script", str(tmp_path / "none.txt"))
    assert r.returncode == 2 and "no such script file" in r.stderr
    bad = tmp_path / "bad.xml"
    bad.write_text("<semantic_map><object/></semantic_map>", encoding="utf-8")
    r = sortbot("run", "--scene", str(bad), "--script", str(bad))
    assert r.returncode == 2 and "attribute 'id' is missing" in r.stderr
    assert "Traceback" not in r.stderr
    r = sortbot("run", "--scene", SCENE, "--can-channel", "can0")
    assert r.returncode == 2 and "are for --arm can" in r.stderr


def test_run_refuses_a_can_interface_that_is_not_there(tmp_path: Path, sortbot: Sortbot) -> None:
    script = tmp_path / "lines.txt"
    script.write_text("quit\n", encoding="utf-8")
    r = sortbot(
        "run",
        "--scene",
        SCENE,
        "--script",
        str(script),
        "--no-learn",
        "--arm",
        "can",
        "--can-interface",
        "socketcan",
        "--can-channel",
        "nosuchcan7",
    )
    assert r.returncode == 2
    (line,) = [x for x in r.stderr.splitlines() if not x.startswith("pybullet build time")]
    assert line.startswith(
        "sortbot run: cannot open CAN interface 'socketcan' channel 'nosuchcan7'"
    )
    assert line.endswith("without hardware, use --can-interface virtual (the default)")
    assert "Traceback" not in r.stderr


def test_run_on_the_can_arm_moves_the_fruit(tmp_path: Path, sortbot: Sortbot) -> None:
    # The planned trajectories go over the virtual CAN bus to the simulated joint modules;
    # the world follows their encoders, so the apple really ends in the basket.
    script = tmp_path / "lines.txt"
    script.write_text("put the big red apple into the left basket\nyes\n", encoding="utf-8")
    out = tmp_path / "run.json"
    r = sortbot(
        "run",
        "--scene",
        SCENE,
        "--script",
        str(script),
        "--json",
        str(out),
        "--no-learn",
        "--arm",
        "can",
    )
    assert r.returncode == 0, r.stderr
    assert "Robot: done: a big red apple is in the left basket" in r.stdout
    where = {o["id"]: o["in"] for o in json.loads(out.read_text(encoding="utf-8"))["objects"]}
    assert where[1] == 6


def test_a_drive_fault_is_told_nothing_is_learned_and_the_dialogue_goes_on(
    tmp_path: Path,
) -> None:
    # The whole loop in-process on the CAN arm; a joint module faults as soon as the arm
    # moves. The robot stops and says so, keeps talking, and learns nothing from it.
    pytest.importorskip("can", reason="the CAN backend is the 'can' extra")
    pytest.importorskip("canopen", reason="the CAN backend is the 'can' extra")
    import contextlib
    import io
    import threading
    import time
    import uuid
    from collections.abc import Iterator
    from dataclasses import replace

    from sortbot.cli.run import converse
    from sortbot.control.can import BusConfig, CanArm, sim_joints_for
    from sortbot.control.can.config import config_for_arm
    from sortbot.control.twin import TwinRobot
    from sortbot.language.lexicon import Lexicon
    from sortbot.language.registry import load_language
    from sortbot.perception.models import load_models
    from sortbot.planning.arm import xarm6
    from sortbot.reasoning.learning import CaseBase
    from sortbot.robot import Robot
    from sortbot.scene import read_map
    from sortbot.sim import World

    model = xarm6()
    config = config_for_arm(
        model.joint_names,
        tuple(float(v) for v in model.lower),
        tuple(float(v) for v in model.upper),
        tuple(float(v) for v in model.max_velocity),
        BusConfig("virtual", f"run-{uuid.uuid4().hex}"),
    )
    config = replace(config, heartbeat_timeout=1.0)
    home = dict(zip(model.joint_names, (float(v) for v in model.home), strict=True))
    lexicon = Lexicon.load()
    language = load_language("en", lexicon)
    learned = tmp_path / "learned-en.json"
    cases = CaseBase.load(language, learned_path=learned)
    lines = iter(
        [
            "I want small green apples",
            "two",
            "put them into the right basket",
            "yes",
            "how many small green apples are there?",
        ]
    )
    out = io.StringIO()
    done = threading.Event()

    @contextlib.contextmanager
    def faulting_arm(world: World) -> Iterator[TwinRobot]:
        # The CAN arm with a joint module that faults as soon as joint 1 turns.
        with sim_joints_for(config, home) as joints, TwinRobot(world, CanArm(config), model) as arm:

            def fault_when_moving() -> None:
                while not done.is_set():
                    if abs(joints.snapshot(1).velocity) > 1000.0:  # counts/s: joint 1 turns
                        joints.inject_fault(2)
                        return
                    time.sleep(0.005)

            watcher = threading.Thread(target=fault_when_moving, daemon=True)
            watcher.start()
            try:
                yield arm
            finally:
                done.set()

    robot = Robot(read_map(SCENE), language, cases, load_models(), lexicon, arm=faulting_arm)
    with robot:
        converse(robot, lines, out)
        assert robot.arm.status.state == "fault"
        assert robot.world.container_of(4) is None and robot.world.container_of(5) is None
    text = out.getvalue().splitlines()
    told = next(line for line in text if line.startswith("Robot: failed:"))
    assert "joint2 (node 2) drive fault" in told
    assert text[-2] == "You: how many small green apples are there?"
    assert text[-1].startswith("Robot: There are two small green apples")
    # The failed sorting request stored nothing (the question after it may be learned).
    learned_cases = CaseBase.load(language, learned_path=learned).index.cases
    assert not [c for c in learned_cases if c.learned and c.topic == "sort"]


@pytest.mark.slow
def test_a_failure_mid_way_keeps_the_moves_already_made(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    # The camera dies on the look after the first move: the run fails (exit 1, one line that
    # says where the moves are), and its --json still holds the move the arm made.
    from sortbot.cli.main import main
    from sortbot.robot import Robot, RobotError

    looks = {"n": 0}
    real_look = Robot.look

    def look_then_fail(self: Robot) -> object:
        looks["n"] += 1
        if looks["n"] > 1:
            raise RobotError("the camera stopped answering")
        return real_look(self)

    monkeypatch.setattr(Robot, "look", look_then_fail)
    script = tmp_path / "lines.txt"
    script.write_text("put the big red apple into the left basket\nyes\n", encoding="utf-8")
    out = tmp_path / "run.json"
    argv = ["run", "--scene", SCENE, "--script", str(script), "--json", str(out), "--no-learn"]
    assert main(argv) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == (
        f"sortbot run: the camera stopped answering (the moves made so far are in {out})"
    )
    assert "Traceback" not in "\n".join(err)
    doc = json.loads(out.read_text(encoding="utf-8"))
    (intention,) = doc["intentions"]
    assert intention["ok"] and intention["to"] == 6 and len(intention["objects"]) == 1
    assert {o["id"]: o["in"] for o in doc["objects"]}[intention["objects"][0]] == 6
