#!/usr/bin/env bash
# Set everything up, then lint and run the whole test suite on two workers (pytest-xdist; the machine has two
# cores). Extra arguments go to pytest: -m "not slow" is the everyday tier, -n 0 runs in this one process.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/ruff check .
.venv/bin/python -m pytest -n "${BIYON_TEST_WORKERS:-2}" --dist worksteal "$@"
