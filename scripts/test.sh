#!/usr/bin/env bash
# The project's checks: lint, format, types, tests (unit, property, doctests).
set -euo pipefail
cd "$(dirname "$0")/.."
PY="$(bash scripts/python.sh)"
"$PY" -m ruff check src tests bench
"$PY" -m ruff format --check src tests bench
"$PY" -m mypy
"$PY" -m pytest "$@"
