#!/usr/bin/env bash
# The project's checks: lint, format, types, tests (unit, property, doctests) with coverage.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="$(bash scripts/python.sh)"
"$PY" -m ruff check src tests bench
"$PY" -m ruff format --check src tests bench
"$PY" -m mypy                                      # src, tests and bench
# Every test (slow ones included; `-m "not slow"` skips them while iterating), with coverage.
"$PY" -m pytest --cov=sortbot --cov-report=term:skip-covered "$@"
