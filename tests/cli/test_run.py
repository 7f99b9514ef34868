"""``sortbot run``: the whole loop in simulation, scripted (contracts §4)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.cli.test_chat_and_eval import SCENE, sortbot

pytest.importorskip("pybullet", reason="the simulator is the 'sim' extra: bash scripts/setup.sh")
pytest.importorskip("numba", reason="perception is the 'perception' extra: bash scripts/setup.sh")


def test_the_papers_task_end_to_end(tmp_path: Path) -> None:
    script = tmp_path / "lines.txt"
    script.write_text(
        "I want small green apples\ntwo\nput them into the right basket\nyes\n"
        "what is in the right basket?\n",
        encoding="utf-8",
    )
    out, rec = tmp_path / "run.json", tmp_path / "rec"
    r = sortbot(
        "run", "--scene", SCENE, "--script", str(script), "--json", str(out), "--record", str(rec)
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


def test_run_bad_input(tmp_path: Path) -> None:
    r = sortbot("run", "--scene", SCENE, "--script", str(tmp_path / "none.txt"))
    assert r.returncode == 2 and "no such script file" in r.stderr
    bad = tmp_path / "bad.xml"
    bad.write_text("<semantic_map><object/></semantic_map>", encoding="utf-8")
    r = sortbot("run", "--scene", str(bad), "--script", str(bad))
    assert r.returncode == 2 and "attribute 'id' is missing" in r.stderr
    assert "Traceback" not in r.stderr
