"""The commands of contracts §4 as a user runs them."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

from sortbot import data_dir

if TYPE_CHECKING:
    from tests.conftest import Sortbot

SCENE = str(data_dir() / "scenes" / "platform.xml")


def test_chat_from_piped_input(sortbot: Sortbot) -> None:
    lines = "What is that on the platform?\nput the big red apple in the left basket\nyes\n"
    r = sortbot("chat", "--scene", SCENE, "--no-learn", "--explain", stdin=lines)
    assert r.returncode == 0, r.stderr
    out = r.stdout.splitlines()
    assert out[0] == "Robot: I am Wuster, what can I do for you?"
    assert "You: yes" in out and "Robot: Okay." in out
    assert any(line.startswith("  case=ask-what-1") for line in out)


def test_chat_in_chinese(sortbot: Sortbot) -> None:
    r = sortbot("chat", "--scene", SCENE, "--lang", "zh", "--no-learn", stdin="平台上有什么？\n")
    assert r.returncode == 0, r.stderr
    assert "苹果" in r.stdout


def test_chat_bad_input_is_one_line(tmp_path: Path, sortbot: Sortbot) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text("<semantic_map><object id='x'/></semantic_map>", encoding="utf-8")
    for args in (
        ["--scene", str(bad)],
        ["--scene", str(tmp_path / "none.xml")],
        ["--scene", SCENE, "--lang", "fr"],
        ["--nope"],
    ):
        r = sortbot("chat", *args)
        assert r.returncode != 0
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert "Traceback" not in r.stderr


def test_chat_with_a_broken_learned_file(tmp_path: Path, sortbot: Sortbot) -> None:
    learned = tmp_path / "learned.json"
    learned.write_text("{oops", encoding="utf-8")
    r = sortbot("chat", "--scene", SCENE, "--learned", str(learned))
    assert r.returncode == 2 and "malformed JSON" in r.stderr
    assert learned.read_text(encoding="utf-8") == "{oops"  # nothing the user gave is lost


def test_eval_writes_json_and_plot(tmp_path: Path, sortbot: Sortbot) -> None:
    eps = tmp_path / "e.jsonl"
    good = {
        "id": "x-1",
        "lang": "en",
        "dataset": 1,
        "scene": SCENE,
        "say": "put the big red apple into the left basket",
        "answers": {},
        "expect": {"act": "sort", "count": 1, "from": [1], "to": 6},
    }
    eps.write_text(json.dumps(good) + "\nnot json\n", encoding="utf-8")
    out, png = tmp_path / "r.json", tmp_path / "t.png"
    r = sortbot("eval", str(eps), "--json", str(out), "--plot", str(png), "--quiet")
    # The good episode is scored and written; the bad line is told and makes the exit 2.
    assert r.returncode == 2, r.stderr
    assert ":2: skipped: malformed JSON" in r.stderr
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["rates"]["proposed"] == {"1": 1.0}
    assert doc["rates"]["rule-based"] == {"1": 1.0}
    assert doc["episodes"][0]["transcript"][1]["act"] == "confirm"
    assert png.stat().st_size > 1000
    assert doc["skipped"] == [{"line": 2, "id": None, "reason": doc["skipped"][0]["reason"]}]
    r = sortbot("eval", str(tmp_path / "missing.jsonl"))
    assert r.returncode == 2 and "no such file" in r.stderr
