#!/usr/bin/env bash
# Set everything up, then open the live classroom window (with no display, render the demo headless instead).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/biyon demo "$@"
