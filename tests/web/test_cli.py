"""``sortbot serve``'s bad input: one line, exit 2, before the robot starts."""

from __future__ import annotations

import socket
from pathlib import Path

import pytest

from sortbot.cli.main import main

pytest.importorskip("starlette", reason="the web console tests need the 'web' extra")
pytest.importorskip("pybullet", reason="sortbot serve needs the 'sim' extra")


def one_error(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


def test_a_missing_scene(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["serve", "--scene", str(tmp_path / "nope.xml")]) == 2
    assert "nope.xml" in one_error(capsys)


def test_a_taken_port(capsys: pytest.CaptureFixture[str]) -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        assert main(["serve", "--port", str(port)]) == 2
    assert f"cannot listen on 127.0.0.1:{port}" in one_error(capsys)


def test_a_short_token(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("SORTBOT_WEB_TOKEN", "short")
    assert main(["serve", "--host", "0.0.0.0", "--port", "1"]) == 2
    assert "SORTBOT_WEB_TOKEN must be at least 16" in one_error(capsys)


def test_a_bad_port(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["serve", "--port", "99999"]) == 2
    assert "port 99999" in one_error(capsys)


def test_config_without_the_graph(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["serve", "--port", "0", "--config", str(tmp_path / "g.toml")]) == 2
    assert "--config is for --launch or --attach" in one_error(capsys)


def test_launch_with_a_missing_description(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    pytest.importorskip("cyclonedds", reason="--launch needs the 'dds' extra")
    code = main(["serve", "--port", "0", "--launch", "--config", str(tmp_path / "g.toml")])
    assert code == 2  # bad input, said before anything starts
    assert "g.toml: no such launch configuration" in one_error(capsys)
