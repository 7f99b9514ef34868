"""The case base a session reasons with, and case learning (retain).

Basic cases come from ``sortbot/data/cases/<lang>.json`` and are never written. A confirmed desire that
matched no case closely becomes a new case in the learned-cases file, written atomically, and
enters the retrieval index at once, so it is used from the next turn on.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from sortbot.language.base import Language
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.cases import (
    Case,
    CaseFile,
    Step,
    Topic,
    basic_case_path,
    read_case_file,
    write_case_file,
)
from sortbot.reasoning.errors import CaseBaseError
from sortbot.reasoning.retrieval import CaseIndex

#: A desire whose best case scored below this is retained as a new case once it is resolved.
LEARN_THRESHOLD = 0.8


class CaseBase:
    """Basic plus learned cases of one language, with their retrieval index."""

    def __init__(
        self,
        language: Language,
        basic: CaseFile,
        learned: tuple[Case, ...] = (),
        learned_path: Path | None = None,
    ) -> None:
        self.language = language
        self.home = basic.home
        self.lang = basic.language
        self._learned = list(learned)
        self.learned_path = learned_path
        self.index = CaseIndex(language, (*basic.cases, *learned))

    @classmethod
    def load(
        cls,
        language: Language,
        basic_path: Path | None = None,
        learned_path: Path | None = None,
    ) -> CaseBase:
        """Load the basic cases and, if ``learned_path`` exists, the learned ones.

        ``learned_path=None`` keeps learned cases in memory only (tests, evaluation).
        """
        basic = read_case_file(basic_path or basic_case_path(language.code))
        if basic.language != language.code:
            raise CaseBaseError(
                f"{basic_path}: cases are in {basic.language!r}, the session speaks "
                f"{language.code!r}"
            )
        learned: tuple[Case, ...] = ()
        if learned_path is not None and learned_path.exists():
            learned = read_case_file(learned_path, learned=True).cases
            clash = {c.id for c in learned} & {c.id for c in basic.cases}
            if clash:
                raise CaseBaseError(f"{learned_path}: ids already used by basic cases: {clash}")
        return cls(language, basic, learned, learned_path)

    @property
    def container_names(self) -> frozenset[str]:
        """Names the case base has seen as destinations (contracts §1)."""
        return frozenset(
            c.initial_state["Des_name"]
            for c in self.index.cases
            if "Des_name" in c.initial_state and c.topic == "sort"
        ) | frozenset(
            c.initial_state["location"]
            for c in self.index.cases
            if c.initial_state.get("location", "platform") != "platform"
        )

    def destination_names(self, lexicon: Lexicon) -> frozenset[str]:
        """Names that can be a destination: the case base's, plus the lexicon's containers."""
        concept = lexicon.concept("categories", "container")
        return self.container_names | (concept.members if concept else frozenset())

    def retain(
        self,
        topic: Topic,
        problem: str,
        state: Mapping[str, str],
        solution: tuple[Step, ...],
        final_state: Mapping[str, Any],
    ) -> Case:
        """Add a new case (Section IV-A-3's case_{n+1}) and persist it atomically."""
        case = Case(
            id=f"learned-{len(self._learned) + 1}",
            topic=topic,
            problem=problem,
            initial_state=dict(state),
            solution=solution,
            final_state=dict(final_state),
            learned=True,
        )
        taken = {c.id for c in self.index.cases}
        n = len(self._learned) + 1
        while case.id in taken:
            n += 1
            case = Case(**{**case.__dict__, "id": f"learned-{n}"})
        if self.learned_path is not None:
            write_case_file(self.learned_path, self.lang, self.home, (*self._learned, case))
        self._learned.append(case)
        self.index.add(case)
        return case
