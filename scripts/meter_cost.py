"""The stability meter's cost of the README (the meter): one warm estimate at the state on the chain (task 6), the
10×10 net (task 8, semi-implicit and forward Euler, whose estimate adds the coupled theory) and the 128² drape,
the median of 7 after a frame each. f64 on the CPU.

    .venv/bin/python scripts/meter_cost.py
"""

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

from sim import build, runtime  # noqa: E402

runtime.init("cpu", "f64")
from sim.facade.scene import Scene  # noqa: E402

CASES = (
    ("6", "semi-implicit-euler"),
    ("8", "semi-implicit-euler"),
    ("8", "explicit-euler"),
    ("drape", "semi-implicit-euler"),
)


def main():
    for task, method in CASES:
        sc = Scene(build(task, settings=dict(precision="f64", arch="cpu", integrator=method)))
        sc.estimate()  # cold: compiles, twice the Lanczos steps
        times = []
        for _ in range(7):
            sc.advance(1)
            start = time.perf_counter()
            sc.estimate()
            times.append(time.perf_counter() - start)
        print(f"task {task} {method}: {1000 * sorted(times)[3]:.0f} ms an estimate (warm, median of 7)", flush=True)


if __name__ == "__main__":
    from script_args import words

    words(__doc__)
    main()
