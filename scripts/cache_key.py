"""Which compiles Taichi's offline cache serves (docs/performance.md): task 8's rk4 scene and its first frame, in
a new process each time and a private cache folder, built first ("first") or after task 4's scene ("after"):

    .venv/bin/python scripts/cache_key.py [ORDER ...]   (default: first first after after first)

A kernel's cache key holds the ids of the fields it touches, and those count every field the process made
before: the same scene built after another is a different key, compiled cold once, then found."""

import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHILD = """
import sys, time
from sim import build, runtime
from sim.step import plan as plans
from sim.facade.scene import Scene
import taichi as ti
runtime.init("cpu", "f64")
if sys.argv[1] == "after":
    cfg = build("4", settings=dict(integrator="heun", precision="f64", arch="cpu"))
    Scene(cfg, plans.forced(cfg, plans.KNOTS, plans.SERIAL)).advance(1)
start = time.perf_counter()
cfg = build("8", settings=dict(integrator="rk4", precision="f64", arch="cpu"))
Scene(cfg, plans.forced(cfg, plans.KNOTS, plans.SERIAL)).advance(1)
ti.sync()
print(f"{time.perf_counter() - start:.2f}")
"""


def main(orders):
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, TI_OFFLINE_CACHE_FILE_PATH=cache, ENABLE_TAICHI_HEADER_PRINT="0")
        env.pop("BIYON_FAST_COMPILE", None)  # the product's settings
        for order in orders:
            argv = [sys.executable, "-c", CHILD, order]
            run = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True)
            if run.returncode:
                raise SystemExit(run.stderr[-2000:])
            print(f"task 8 rk4 built {order:<5}: {float(run.stdout.split()[-1]):5.2f} s", flush=True)


if __name__ == "__main__":
    from script_args import words

    main(words(__doc__, "first|after", "first|after") or ["first", "first", "after", "after", "first"])
