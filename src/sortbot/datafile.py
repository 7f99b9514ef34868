"""Reading the project's human-editable JSON data files, with one kind of clear message."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any


def read_json_object(path: Path, what: str, error: type[Exception]) -> Mapping[str, Any]:
    """The JSON object in ``path``; any problem is ``error`` naming the file and ``what`` it is.

    >>> read_json_object(Path("/nonexistent.json"), "case file", ValueError)
    Traceback (most recent call last):
    ValueError: /nonexistent.json: case file not found
    """
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise error(f"{path}: {what} not found") from None
    except IsADirectoryError:
        raise error(f"{path}: is a directory, not a {what}") from None
    except json.JSONDecodeError as err:
        raise error(f"{path}: malformed JSON at line {err.lineno}: {err.msg}") from None
    except (OSError, UnicodeDecodeError) as err:
        raise error(f"{path}: cannot read {what} ({err})") from None
    if not isinstance(raw, Mapping):
        raise error(f"{path}: a {what} must be a JSON object")
    return raw
