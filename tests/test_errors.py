"""One root exception: every error class of every package's errors.py derives from it; one way
to say that an optional extra is missing."""

from __future__ import annotations

import importlib
import inspect
import sys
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


def _block(monkeypatch: pytest.MonkeyPatch, *modules: str) -> None:
    """Make ``import MODULE`` fail as if the extra were not installed."""
    for name in modules:
        monkeypatch.setitem(sys.modules, name, None)


@pytest.mark.parametrize(
    ("guard", "blocked", "extra"),
    [
        ("sortbot.nodes.deps:require_dds", ("cyclonedds", "cyclonedds.domain"), "dds"),
        ("sortbot.nodes.record:_require_mcap", ("mcap", "mcap.writer"), "dds"),
        ("sortbot.web.deps:require_web", ("starlette",), "web"),
        ("sortbot.sim.world:_pybullet", ("pybullet",), "sim"),
        ("sortbot.planning.arm:pybullet_data_path", ("pybullet_data",), "sim"),
    ],
)
def test_every_guard_reports_a_missing_extra_the_one_way(
    monkeypatch: pytest.MonkeyPatch, guard: str, blocked: tuple[str, ...], extra: str
) -> None:
    module, _, name = guard.partition(":")
    check = getattr(importlib.import_module(module), name)
    _block(monkeypatch, *blocked)
    with pytest.raises(MissingExtraError) as err:
        check()
    assert err.value.extra == extra and f"pip install 'sortbot[{extra}]'" in str(err.value)


def test_a_missing_extra_ends_a_command_with_exit_1(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from sortbot.cli.main import main

    _block(monkeypatch, "cyclonedds", "cyclonedds.domain")
    assert main(["launch"]) == 1  # cli/errors.py: a missing extra is 1, bad input 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line == "sortbot launch: " + missing_extra_message("dds", "cyclonedds", "the node graph")


def test_each_guarded_module_names_the_extra_that_installs_it() -> None:
    """EXTRA_OF against pyproject.toml: the extra named for a module lists its distribution."""
    import importlib.metadata
    import re
    import tomllib

    from sortbot.errors import EXTRA_OF, missing_extra

    pyproject = tomllib.loads((PACKAGE.parents[1] / "pyproject.toml").read_text("utf-8"))
    extras = pyproject["project"]["optional-dependencies"]
    installed = importlib.metadata.packages_distributions()
    checked = 0
    for module, extra in EXTRA_OF.items():
        listed = {re.split(r"[<>=!~\[; ]", d, maxsplit=1)[0].lower() for d in extras[extra]}
        for dist in installed.get(module, []):
            assert dist.lower() in listed, f"{module} ({dist}) is not in the '{extra}' extra"
            checked += 1
        err = missing_extra(ImportError(name=f"{module}.sub"), "this", "sim")
        assert err.extra == extra and f"({module} missing)" in str(err)
    assert checked >= len(EXTRA_OF) // 2  # most of them installed here (the dev extra)
