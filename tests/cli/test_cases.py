"""``sortbot cases``: list and prune what the robot learned (contracts §4)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sortbot.cli.main import main
from sortbot.reasoning.cases import PICK_AND_PLACE, Case
from sortbot.reasoning.store import LearnedStore


def learned(tmp_path: Path, lang: str = "en", n: int = 2) -> Path:
    path = tmp_path / f"learned-{lang}.json"
    store = LearnedStore(path, lang)
    for i in range(n):
        store.add(Case("", "sort", f"toss lemon {i}", {"Obj_name": "lemon"}, PICK_AND_PLACE))
    return path


def test_list_json_and_remove(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = learned(tmp_path)
    assert main(["cases", "--learned", str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [c["id"] for c in doc["cases"]] == ["learned-1", "learned-2"]
    first = doc["cases"][0]
    assert first["problem"] == "toss lemon 0" and first["slots"] == {"Obj_name": "lemon"}
    assert first["learned_at"].endswith("Z")
    assert main(["cases", "remove", "learned-1", "--learned", str(path)]) == 0
    assert "removed learned-1" in capsys.readouterr().out
    assert main(["cases", "list", "--learned", str(path)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 1 and lines[0].startswith("learned-2\t") and "toss lemon 1" in lines[0]
    # The store's language is used when --lang is not given; a wrong one is refused.
    zh = learned(tmp_path, "zh", 1)
    assert main(["cases", "--learned", str(zh), "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)["cases"]) == 1
    assert main(["cases", "--learned", str(zh), "--lang", "en"]) == 2
    assert "in 'zh', not 'en'" in capsys.readouterr().err


def test_default_store_and_refusals(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("SORTBOT_LEARNED_DIR", str(tmp_path))
    assert main(["cases"]) == 0
    assert "no learned cases in" in capsys.readouterr().out
    learned(tmp_path, "zh", 1)
    assert main(["cases", "--lang", "zh", "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)["cases"]) == 1
    assert main(["cases", "remove", "learned-7", "--lang", "zh"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no learned case 'learned-7' (ids: learned-1)" in err[0]
    ro = learned(tmp_path, "en", 1)
    ro.chmod(0o444)
    assert main(["cases", "remove", "learned-1", "--learned", str(ro)]) == 2
    assert "read-only" in capsys.readouterr().err and len(LearnedStore(ro, "en").read()) == 1
    broken = tmp_path / "broken.json"
    broken.write_text("[" * 100_000, encoding="utf-8")
    assert main(["cases", "--learned", str(broken)]) == 2
    assert "nested too deeply" in capsys.readouterr().err
