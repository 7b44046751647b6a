"""What NumPy's OpenBLAS threads cost a process (docs/testing.md): the median CPU seconds (the process's own and
its threads', as the kernel counts them) of a check child's start (NumPy, Taichi and `ti.init` as
exercises/checker/runner.py starts them) and of `import numpy` alone, with OpenBLAS's default threads (one a CPU)
and with OPENBLAS_NUM_THREADS=1 (what the checker's child and the test suite set), taking turns, N runs each.

    .venv/bin/python scripts/blas_cost.py [--runs 9]

Run it on an otherwise idle machine.
"""

import argparse
import os
import statistics
import sys

from import_cost import cpu_of  # this folder is the script's first on sys.path

STARTS = {
    "check child": "import numpy, taichi as ti; ti.init(arch=ti.cpu, offline_cache=False, log_level=ti.ERROR)",
    "import numpy": "import numpy",
}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=9)
    args = p.parse_args()
    base = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    base["ENABLE_TAICHI_HEADER_PRINT"] = "0"
    envs = {"default threads": base, "OPENBLAS_NUM_THREADS=1": dict(base, OPENBLAS_NUM_THREADS="1")}
    for name, code in STARTS.items():
        argv = [sys.executable, "-I", "-c", code]
        cpu = {label: [] for label in envs}
        for _ in range(args.runs):
            for label, env in envs.items():
                cpu[label].append(cpu_of(argv, None, env))
        print(f"{name:<14}" + "  ".join(f"{label}: {statistics.median(v):.3f} s" for label, v in cpu.items()))


if __name__ == "__main__":
    main()
