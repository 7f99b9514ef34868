#!/usr/bin/env bash
# Prints the Python interpreter sortbot runs with: $PYTHON if set, else the project's .venv if
# setup made one, else python3 (when it may take packages from pip).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ -n "${PYTHON:-}" ]; then
  echo "$PYTHON"
elif [ -x "$root/.venv/bin/python" ]; then
  echo "$root/.venv/bin/python"
else
  echo python3
fi
