#!/usr/bin/env bash
# Set everything up, then lint (ruff, and import-linter's contracts) and run the whole test suite on one worker
# more than the CPUs (pytest-xdist).
# Extra arguments go to pytest: -m "not slow" is the everyday tier, -n 0 runs in this one process.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/ruff check .
.venv/bin/lint-imports --no-logo  # the import layers: pyproject.toml's [tool.importlinter] contracts
# one worker more than the CPUs (at most 8): workers often wait on a child process (a check's sandbox, a CLI run,
# Xvfb), and a spare one keeps the CPUs busy (docs/testing.md)
workers=$(( $(nproc 2>/dev/null || echo 1) + 1 ))
[ "$workers" -le 8 ] || workers=8
.venv/bin/python -m pytest -n "${BIYON_TEST_WORKERS:-$workers}" --dist worksteal "$@"
