"""The case base a session reasons with, and case learning (retain).

Basic cases come from ``sortbot/data/cases/<lang>.json`` and are never written. A confirmed desire that
matched no case closely becomes a new case in the learned-case store (:mod:`.store`: shared
safely with other sessions, nothing lost under kill -9) and enters the retrieval index at once,
so it is used from the next turn on; cases other sessions learn are picked up at the next turn.
When learning cannot be stored, the session says so once and goes on learning in memory.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping
from dataclasses import replace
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
)
from sortbot.reasoning.errors import CaseBaseError
from sortbot.reasoning.retrieval import CaseIndex
from sortbot.reasoning.store import LearnedStore, next_learned_id, now_iso

#: A desire whose best case scored below this is retained as a new case once it is resolved.
LEARN_THRESHOLD = 0.8

#: Told a sentence when learning cannot be stored (the CLI prints it; the default logs it).
ProblemHandler = Callable[[str], None]
_log = logging.getLogger("sortbot.learning")


class CaseBase:
    """Basic plus learned cases of one language, with their retrieval index."""

    def __init__(
        self,
        language: Language,
        basic: CaseFile,
        learned: tuple[Case, ...] = (),
        store: LearnedStore | None = None,
        on_problem: ProblemHandler | None = None,
    ) -> None:
        self.language = language
        self.home = basic.home
        self.lang = basic.language
        self._basic = basic.cases
        self._stored = learned  # the store's cases as last read
        self._unsaved: list[Case] = []  # learned here while the store could not be written
        self.store = store
        self.writable = store is not None
        self._on_problem = on_problem or _log.warning
        self._index = CaseIndex(language, (*basic.cases, *learned))

    @property
    def learned_path(self) -> Path | None:
        return self.store.path if self.store is not None else None

    @classmethod
    def load(
        cls,
        language: Language,
        basic_path: Path | None = None,
        learned_path: Path | None = None,
        on_problem: ProblemHandler | None = None,
    ) -> CaseBase:
        """Load the basic cases and the learned ones of ``learned_path`` (checked now).

        ``learned_path=None`` keeps learned cases in memory only (tests, evaluation). A store
        that must not be used raises :class:`CaseBaseError`; one that can be read but not
        written is told to ``on_problem`` and the session learns in memory.
        """
        basic = read_case_file(basic_path or basic_case_path(language.code))
        if basic.language != language.code:
            raise CaseBaseError(
                f"{basic_path}: cases are in {basic.language!r}, the session speaks "
                f"{language.code!r}"
            )
        if learned_path is None:
            return cls(language, basic, on_problem=on_problem)
        store = LearnedStore(learned_path, language.code, basic.home)
        problem = store.check()
        learned = store.read()
        clash = {c.id for c in learned} & {c.id for c in basic.cases}
        if clash:
            raise CaseBaseError(f"{learned_path}: ids already used by basic cases: {clash}")
        base = cls(language, basic, learned, store, on_problem)
        if problem is not None:
            base._lose_store(problem)
        return base

    @property
    def index(self) -> CaseIndex:
        """The retrieval index, with what other sessions stored since the last look."""
        self.refresh()
        return self._index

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
        """Add a new case (Section IV-A-3's case_{n+1}) and store it (or keep it in memory)."""
        draft = Case(
            id="",
            topic=topic,
            problem=problem,
            initial_state=dict(state),
            solution=solution,
            final_state=dict(final_state),
            learned=True,
        )
        taken = frozenset(c.id for c in (*self._basic, *self._unsaved))
        if self.store is not None and self.writable:
            try:
                case = self.store.add(draft, taken)
            except CaseBaseError as err:
                self._lose_store(f"{err}; what I learn stays in memory for this session")
            else:
                self._sync(self.store.read())
                return case
        known = (*self._stored, *self._unsaved)
        case = replace(draft, id=next_learned_id(known, taken), learned_at=now_iso())
        self._unsaved.append(case)
        self._index.add(case)
        return case

    def refresh(self) -> bool:
        """Take in what other sessions stored (or removed); True if anything changed."""
        if self.store is None or not self.store.changed():
            return False
        try:
            stored = self.store.read()
        except CaseBaseError as err:
            self.store = None  # never overwrite a file someone broke: nothing they gave is lost
            self._lose_store(f"{err}; I keep the cases I had and learn in memory")
            return False
        self._sync(stored)
        return True

    def _sync(self, stored: tuple[Case, ...]) -> None:
        before = self._stored
        self._stored = stored
        if stored[: len(before)] == before:  # only additions: extend the index
            for case in stored[len(before) :]:
                self._index.add(case)
            return
        ids = {c.id for c in stored}
        taken = frozenset(ids | {c.id for c in self._basic})
        unsaved: list[Case] = []
        for case in self._unsaved:  # a stored id now names another case: renumber ours
            if case.id in ids:
                case = replace(case, id=next_learned_id((*stored, *unsaved), taken))
            unsaved.append(case)
        self._unsaved = unsaved
        self._index = CaseIndex(self.language, (*self._basic, *stored, *unsaved))

    def _lose_store(self, message: str) -> None:
        self.writable = False
        self._on_problem(message)
