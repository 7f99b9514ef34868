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


@pytest.mark.slow
@pytest.mark.parametrize("folder", ["eval", "heldout", "heldout2", "heldout3"])
@pytest.mark.parametrize("lang", ["en", "zh"])
def test_proposed_is_right_on_every_development_episode(
    folder: str, lang: str, resources: Resources, repo_data: Path
) -> None:
    """The sets the dialogue was developed on stay at 100% (issue 9): a change that breaks one
    episode of them names it here, with what the robot said."""
    episodes, bad = read_episodes(repo_data / folder / f"{lang}.jsonl")
    assert not bad
    results = run_episodes(episodes, ["proposed"], resources)["proposed"]
    wrong = [r for r in results if not r.correct]
    assert not wrong, [(r.episode.id, r.reason, r.transcript[-3:]) for r in wrong[:3]]
