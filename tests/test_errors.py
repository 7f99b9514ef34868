"""One root exception: every error class of every package's errors.py derives from it; one way
to say that an optional extra is missing."""

from __future__ import annotations

import importlib
import inspect
from pathlib import Path

import pytest

import sortbot
from sortbot.errors import MissingExtraError, SortbotError, missing_extra_message, require

PACKAGE = Path(sortbot.__file__).resolve().parent


def _error_modules() -> list[str]:
    return sorted(
        "sortbot." + ".".join(p.relative_to(PACKAGE).with_suffix("").parts)
        for p in PACKAGE.rglob("errors.py")
    )


@pytest.mark.parametrize("module", _error_modules())
def test_every_package_error_derives_from_the_root(module: str) -> None:
    mod = importlib.import_module(module)
    errors = [
        c
        for _, c in inspect.getmembers(mod, inspect.isclass)
        if issubclass(c, BaseException) and c.__module__ == mod.__name__
    ]
    assert errors, f"{module} defines no error"
    for cls in errors:
        assert issubclass(cls, SortbotError), cls


def test_a_missing_extra_is_one_line_naming_it() -> None:
    with pytest.raises(MissingExtraError) as err:
        require("sortbot_no_such_module", "sim", "the simulator")
    assert str(err.value) == missing_extra_message("sim", "sortbot_no_such_module", "the simulator")
    assert "pip install 'sortbot[sim]'" in str(err.value) and err.value.extra == "sim"
    assert isinstance(err.value, ImportError) and "\n" not in str(err.value)
