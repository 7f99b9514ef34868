"""The phrasebook: reply templates per language (``sortbot/data/phrases/<lang>.json``)."""

from __future__ import annotations

import string
from collections.abc import Mapping
from pathlib import Path

from sortbot import data_dir
from sortbot.datafile import read_json_object
from sortbot.dialogue.errors import DialogueError


class Phrasebook:
    """Templates by key; ``say(key, **fields)`` fills one."""

    def __init__(self, templates: Mapping[str, str], source: str) -> None:
        self._templates = dict(templates)
        self._source = source

    @classmethod
    def load(cls, lang: str, path: Path | None = None) -> Phrasebook:
        p = path or data_dir() / "phrases" / f"{lang}.json"
        raw = read_json_object(p, f"phrasebook for language {lang!r}", DialogueError)
        if not all(isinstance(v, str) for v in raw.values()):
            raise DialogueError(f"{p}: a phrasebook maps keys to template strings")
        for key, template in raw.items():
            try:
                list(string.Formatter().parse(template))
            except ValueError as err:
                raise DialogueError(f"{p}: template {key!r} is malformed ({err})") from None
        return cls(raw, str(p))

    def say(self, key: str, **fields: object) -> str:
        try:
            template = self._templates[key]
        except KeyError:
            raise DialogueError(f"{self._source}: phrasebook has no template {key!r}") from None
        try:
            return template.format(**fields)
        except (KeyError, IndexError) as err:
            raise DialogueError(f"{self._source}: template {key!r} needs field {err}") from None
