#!/usr/bin/env bash
# The project's checks: lint, types, tests (unit, property, doctests).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
"$PY" -m ruff check src tests bench
"$PY" -m ruff format --check src tests bench
"$PY" -m mypy
"$PY" -m pytest "$@"
