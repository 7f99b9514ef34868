"""Run episodes against mechanisms and collect Table II (the paper's Section V)."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from sortbot.eval.episodes import Episode
from sortbot.eval.user import Mechanism, Result, play
from sortbot.language.base import Language
from sortbot.language.lexicon import Lexicon
from sortbot.language.registry import load_language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.model import SemanticMap
from sortbot.scene.xml_io import read_map

#: name -> "module:factory"; each factory is ``(scene, language, cases, lexicon) -> Mechanism``.
MECHANISMS = {
    "proposed": "sortbot.dialogue.session:Session",
    "cbr-bdi": "sortbot.dialogue.baselines.cbr_bdi:CbrBdi",
    "rule-based": "sortbot.dialogue.baselines.rule_based:RuleBased",
}
Factory = Callable[..., Mechanism]


def factory(name: str) -> Factory:
    module, attr = MECHANISMS[name].split(":")
    made: Factory = getattr(importlib.import_module(module), attr)
    return made


@dataclass
class Resources:
    """Languages, case bases and scenes, loaded once per run and shared read-only."""

    lexicon: Lexicon = field(default_factory=Lexicon.load)
    languages: dict[str, Language] = field(default_factory=dict)
    cases: dict[str, CaseBase] = field(default_factory=dict)
    scenes: dict[Path, SemanticMap] = field(default_factory=dict)

    def language(self, code: str) -> Language:
        if code not in self.languages:
            self.languages[code] = load_language(code, self.lexicon)
        return self.languages[code]

    def case_base(self, code: str) -> CaseBase:
        if code not in self.cases:
            self.cases[code] = CaseBase.load(self.language(code))
        return self.cases[code]

    def scene(self, path: Path) -> SemanticMap:
        if path not in self.scenes:
            self.scenes[path] = read_map(path)
        return self.scenes[path]


def make_robot(mechanism: str, episode: Episode, res: Resources) -> Mechanism:
    build = factory(mechanism)
    lang = res.language(episode.lang)
    return build(
        res.scene(episode.scene),
        lang,
        res.case_base(episode.lang),
        lexicon=res.lexicon,
        learn=False,
    )


def run_episodes(
    episodes: Iterable[Episode],
    mechanisms: Iterable[str],
    res: Resources,
    tick: Callable[[], None] | None = None,
) -> dict[str, list[Result]]:
    out: dict[str, list[Result]] = {}
    for mechanism in mechanisms:
        results = out.setdefault(mechanism, [])
        for episode in episodes:
            results.append(play(episode, make_robot(mechanism, episode, res)))
            if tick:
                tick()
    return out


def rates(results: list[Result]) -> dict[str, float]:
    """Correct rate per dataset (eq. 22's S = R / M), datasets with no episode left out."""
    out: dict[str, float] = {}
    for ds in (1, 2, 3, 4):
        group = [r for r in results if r.episode.dataset == ds]
        if group:
            out[str(ds)] = sum(r.correct for r in group) / len(group)
    return out


def repeats(results: list[Result]) -> dict[str, int]:
    """Verbatim repeats beyond two per dataset (issue 9's "never stuck": target 0)."""
    return {
        str(ds): sum(r.repeats for r in results if r.episode.dataset == ds) for ds in (1, 2, 3, 4)
    }


def turns_per_correct(results: list[Result]) -> dict[str, float | None]:
    out: dict[str, float | None] = {}
    for ds in (1, 2, 3, 4):
        good = [r.robot_turns for r in results if r.episode.dataset == ds and r.correct]
        out[str(ds)] = sum(good) / len(good) if good else None
    return out
