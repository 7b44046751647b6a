"""What byte code saves a process (docs/testing.md). A fresh clone of this repository and a fresh venv with biyon
installed without byte code, as where PYTHONDONTWRITEBYTECODE is set (Python then compiles every module it
imports from source, each time, and caches none): a check child's start (`python -I -B`, NumPy, Taichi and
`ti.init` as exercises/checker/runner.py starts it; -B: its read-only sandbox writes no byte code either) and
two CLI starts. Beside it the same clone and venv compiled as scripts/setup.sh compiles them, the two taking
turns, N runs each. The median CPU seconds.

    .venv/bin/python scripts/import_cost.py [--runs 5]

It needs the wheels pip installs from (offline here: PIP_FIND_LINKS) and an otherwise idle machine.
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import sysconfig
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STARTS = {
    "check child": ["-I", "-B", "-c", "import numpy, taichi as ti; ti.init(arch=ti.cpu, offline_cache=False)"],
    "biyon chart --help": ["-m", "app", "chart", "--help"],
    "biyon trace --help": ["-m", "app", "trace", "--help"],
}


def cpu_of(argv, cwd, env):
    """CPU seconds of one run of argv (its own and its children's)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(argv, cwd=cwd, env=env, check=True, capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def fresh(tmp, name, compiled):
    """A clone of this repository and a venv with biyon installed into it, without byte code or with it (compiled
    as scripts/setup.sh compiles them); the venv's python."""
    clone, venv = os.path.join(tmp, name), os.path.join(tmp, f"{name}-venv")
    subprocess.run(["git", "clone", "-q", ROOT, clone], check=True)
    subprocess.run([sys.executable, "-m", "venv", venv], check=True)
    python = os.path.join(venv, "bin", "python")
    subprocess.run([python, "-m", "pip", "install", "-q", "--no-compile", "--disable-pip-version-check", "-e", clone],
                   check=True, capture_output=True)  # fmt: skip
    if compiled:
        purelib = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                 check=True, capture_output=True, text=True).stdout.strip()  # fmt: skip
        for where in (purelib, *(os.path.join(clone, d) for d in ("app", "sim", "exercises"))):
            subprocess.run([python, "-m", "compileall", "-q", "-j", "0", where], check=True, capture_output=True)
    return python, clone


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=5)
    args = p.parse_args()
    env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0", PYTHONDONTWRITEBYTECODE="1")
    with tempfile.TemporaryDirectory() as tmp:
        ways = {"without": fresh(tmp, "none", False), "with": fresh(tmp, "compiled", True)}
        cpu = {(name, way): [] for name in STARTS for way in ways}
        for _ in range(args.runs):  # the two take turns: the machine's drift reaches both alike
            for name, argv in STARTS.items():
                for way, (python, clone) in ways.items():
                    cpu[name, way].append(cpu_of([python, *argv], clone, env))
    for name in STARTS:
        a, b = (statistics.median(cpu[name, way]) for way in ways)
        print(f"{name:22s} CPU {a:.2f} s without byte code, {b:.2f} s with it", flush=True)
    print(f"(Python {sysconfig.get_python_version()}, {args.runs} runs each, the medians)")


if __name__ == "__main__":
    main()
