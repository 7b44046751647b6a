#!/usr/bin/env bash
# Idempotent set-up: system packages for software Vulkan, a virtual screen, the sandbox, the browser the
# report tests drive and a Japanese font for the window's verdict (when missing and installable),
# then .venv/ with biyon installed. Quick the second time: it reinstalls only when pyproject.toml changed.
set -euo pipefail
cd "$(dirname "$0")/.."

want=(mesa-vulkan-drivers libvulkan1 xvfb xdotool bubblewrap chromium fonts-ipafont-gothic)
missing=()
if command -v dpkg-query >/dev/null 2>&1; then
  for pkg in "${want[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
fi
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo -n"
  if command -v apt-get >/dev/null 2>&1 && { [ -z "$sudo" ] || sudo -n true 2>/dev/null; }; then
    echo "setup: installing ${missing[*]}" >&2
    $sudo apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
  else
    echo "setup: cannot install ${missing[*]} (needs root and apt-get); windows and rendering may be unavailable" >&2
  fi
fi

py=""
for cand in python3.13 python3.12 python3.11 python3.10 python3; do
  if command -v "$cand" >/dev/null 2>&1 &&
     "$cand" -c 'import sys; sys.exit(not ((3, 10) <= sys.version_info[:2] < (3, 14)))' 2>/dev/null; then
    py="$cand"; break
  fi
done
[ -n "$py" ] || { echo "setup: needs Python 3.10 to 3.13" >&2; exit 1; }

# a venv without pip is one whose creation was interrupted: make it again
{ [ -x .venv/bin/python ] && .venv/bin/python -c 'import pip' 2>/dev/null; } || "$py" -m venv --clear .venv
stamp=$(sha256sum pyproject.toml | cut -c1-16)
if [ "$(cat .venv/.biyon-stamp 2>/dev/null)" != "$stamp" ] || [ ! -x .venv/bin/biyon ]; then
  echo "setup: installing biyon into .venv" >&2
  # pip byte-compiles one file at a time: --no-compile, then compileall on every core. The byte code matters
  # where PYTHONDONTWRITEBYTECODE is set (as on the machines this project is tested on): Python then caches
  # nothing it compiles, and every process that imports Taichi, NumPy or Matplotlib compiles them again
  .venv/bin/python -m pip install -q --no-compile --disable-pip-version-check -e '.[test]'
  .venv/bin/python -m compileall -q -j 0 "$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')" >/dev/null 2>&1 || true
  echo "$stamp" > .venv/.biyon-stamp
fi
# biyon's own modules, compiled again where they changed (a file that does not compile is Python's to report)
.venv/bin/python -m compileall -q -j 0 app sim exercises >/dev/null 2>&1 || true
