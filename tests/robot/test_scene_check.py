"""A scene that puts objects where the camera cannot see them or the arm cannot reach them is
reported when the world is built, naming the ids."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from sortbot import data_dir
from sortbot.robot.scene_check import SceneCheck, check_scene
from sortbot.scene import SceneObject, SemanticMap, read_map, write_map

PLATFORM = read_map(data_dir() / "scenes" / "platform.xml")


def _with(*extra: SceneObject) -> SemanticMap:
    return SemanticMap((*PLATFORM.objects, *extra))


def test_the_platform_is_all_in_view_and_reach() -> None:
    assert check_scene(PLATFORM) == SceneCheck()
    assert check_scene(PLATFORM).problems() == []


def test_objects_out_of_view_and_out_of_reach_are_named() -> None:
    # 8: on the table's far corner, under the camera (out of its view) and beyond the arm's
    # stretch; 9: a basket far to the side; 10: in view and in reach (nothing to say).
    far = SceneObject(8, "apple", "red", "sphere", 1.05, -0.70, 0.66, 0.07)
    wide = SceneObject(9, "basket", "brown", "box", 0.5, 1.6, 0.65, 0.3)
    near = SceneObject(10, "apple", "green", "sphere", 0.30, 0.20, 0.66, 0.07)
    check = check_scene(_with(far, wide, near))
    assert check.unseen == (8, 9)
    assert check.unreachable == (8, 9)
    assert check.problems() == [
        "objects 8, 9 are not wholly in the camera's view",
        "objects 8, 9 are out of the arm's reach",
    ]


def test_sim_render_warns_before_it_renders(tmp_path: Path) -> None:
    pytest.importorskip(
        "pybullet", reason="the simulator is the 'sim' extra: bash scripts/setup.sh"
    )
    scene = tmp_path / "far.xml"
    write_map(_with(SceneObject(8, "apple", "red", "sphere", 1.05, -0.70, 0.66, 0.07)), scene)
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sortbot",
            "sim",
            "render",
            "--scene",
            str(scene),
            "--out",
            str(tmp_path / "f.npz"),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    lines = [x for x in r.stderr.splitlines() if not x.startswith("pybullet build time")]
    assert lines == [
        "sortbot sim render: warning: object 8 is not wholly in the camera's view",
        "sortbot sim render: warning: object 8 is out of the arm's reach",
    ]
