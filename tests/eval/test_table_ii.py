"""Table II on the development sets: the mechanisms show the paper's pattern."""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot.eval.episodes import read_episodes
from sortbot.eval.runner import Resources, rates, run_episodes


@pytest.fixture(scope="module")
def resources() -> Resources:
    return Resources()


@pytest.mark.slow
@pytest.mark.parametrize("folder", ["eval", "heldout"])
@pytest.mark.parametrize("lang", ["en", "zh"])
def test_pattern_of_table_ii(folder: str, lang: str, resources: Resources, repo_data: Path) -> None:
    episodes, bad = read_episodes(repo_data / folder / f"{lang}.jsonl")
    assert not bad
    results = run_episodes(episodes, ["proposed", "cbr-bdi", "rule-based"], resources)
    proposed, cbr, rule = (rates(results[m]) for m in ("proposed", "cbr-bdi", "rule-based"))
    for ds in "1234":
        assert proposed[ds] >= 0.90, (lang, ds, proposed)
    assert cbr["1"] > 0.5 and max(cbr[d] for d in "234") < 0.3
    assert rule["1"] < cbr["1"] and max(rule[d] for d in "234") == 0.0
