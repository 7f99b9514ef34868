"""``sortbot sim render`` / ``sortbot sim random``: happy path and bad input (contracts §4)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet", reason="the simulator tests need the 'sim' extra (PyBullet)")

from sortbot.cli.main import main
from sortbot.scene import read_map
from sortbot.sensor import load_npz

PLATFORM = Path(__file__).resolve().parents[2] / "data" / "scenes" / "platform.xml"


def test_render_writes_frame_pcd_and_truth(tmp_path: Path) -> None:
    out, pcd, truth = tmp_path / "f.npz", tmp_path / "f.pcd", tmp_path / "t.xml"
    argv = ["sim", "render", "--scene", str(PLATFORM), "--out", str(out)]
    assert main([*argv, "--pcd", str(pcd), "--truth", str(truth), "--seed", "4"]) == 0
    frame = load_npz(out)
    assert frame.rgb.shape == (480, 640, 3) and frame.mount is not None
    assert [o.id for o in read_map(truth)] == [o.id for o in read_map(PLATFORM)]
    from sortbot.sensor.pcd import read_pcd

    cloud = read_pcd(pcd)
    assert cloud.xyz.shape == (480, 640, 3)
    assert np.array_equal(np.isnan(cloud.xyz[..., 2]), frame.depth == 0)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.npz", "f.pcd", "t.xml"]
    # Another seed: other noise, same picture.
    again = tmp_path / "g.npz"
    assert (
        main(["sim", "render", "--scene", str(PLATFORM), "--out", str(again), "--seed", "5"]) == 0
    )
    other = load_npz(again)
    assert np.array_equal(other.rgb, frame.rgb) and not np.array_equal(other.depth, frame.depth)


def test_random_then_render(tmp_path: Path) -> None:
    scene = tmp_path / "gt.xml"
    assert main(["sim", "random", "--seed", "3", "--out", str(scene)]) == 0
    assert len(read_map(scene)) >= 5
    assert main(["sim", "render", "--scene", str(scene), "--out", str(tmp_path / "f.npz")]) == 0


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, "no such file"),
        ("<semantic_map><object", "not well-formed"),
        (
            '<semantic_map><object id="1" name="kiwi" color="green" shape="sphere" x="0.4" '
            'y="0" z="0.66" size="0.06"/></semantic_map>',
            "unknown object class 'kiwi'",
        ),
    ],
)
def test_bad_scene_is_one_line_and_writes_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: str | None, message: str
) -> None:
    scene = tmp_path / "gt.xml"
    if content is not None:
        scene.write_text(content, encoding="utf-8")
    out = tmp_path / "f.npz"
    code = main(
        [
            "sim",
            "render",
            "--scene",
            str(scene),
            "--out",
            str(out),
            "--truth",
            str(tmp_path / "t.xml"),
        ]
    )
    err = capsys.readouterr().err
    assert code != 0
    assert message in err and err.count("\n") == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == (["gt.xml"] if content else [])


def test_unwritable_output(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("x")
    good = tmp_path / "f.npz"
    argv = ["sim", "render", "--scene", str(PLATFORM), "--out", str(good)]
    assert main([*argv, "--pcd", str(blocker / "f.pcd")]) != 0
    assert "is not a folder" in capsys.readouterr().err
    assert not good.exists()
    assert main(["sim", "render", "--scene", str(PLATFORM), "--out", "/proc/no/f.npz"]) == 2
    assert "cannot write the output (/proc: " in capsys.readouterr().err
    assert main(["sim", "render", "--scene", str(PLATFORM)]) != 0
    assert "nothing to write" in capsys.readouterr().err


def test_entry_point_runs() -> None:
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "sortbot.cli.main",
            "sim",
            "render",
            "--scene",
            "/nonexistent.xml",
            "--out",
            "/tmp/never.npz",
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2
    assert done.stderr.strip() == (
        "sortbot sim render: /nonexistent.xml: map file not found (no such file)"
    )
