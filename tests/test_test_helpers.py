"""Helpers shared by the tests of a folder live once, in its conftest.py (issue 11): a test
module that writes out again a function its folder's conftest defines has a copy to drift."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

TESTS = Path(__file__).parent


def _functions(path: Path) -> set[str]:
    tree = ast.parse(path.read_text("utf-8"))
    return {n.name for n in tree.body if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)}


@pytest.mark.parametrize(
    "conftest", sorted(TESTS.rglob("conftest.py")), ids=lambda p: str(p.relative_to(TESTS))
)
def test_no_module_writes_out_its_conftest_helpers_again(conftest: Path) -> None:
    shared = {name for name in _functions(conftest) if not name.startswith("pytest_")}
    copies = {
        str(module.relative_to(TESTS)): sorted(_functions(module) & shared)
        for module in sorted(conftest.parent.glob("test_*.py"))
    }
    assert not {m: names for m, names in copies.items() if names}, (
        f"use the helpers of {conftest.relative_to(TESTS)} instead"
    )
