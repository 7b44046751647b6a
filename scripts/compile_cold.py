"""The cold compile times of the README (Performance, the lanes' rule): task 8's first frame with an empty Taichi
offline cache, on the per-knot step and on the lanes, each in a child process whose HOME is a fresh folder.

    .venv/bin/python scripts/compile_cold.py [f32|f64] [fast] [METHOD ...]
    (default: f32, semi-implicit-euler heun rk4)

fast: with BIYON_FAST_COMPILE=1 (Taichi's optimiser off, the test suite's setting: sim/runtime.py).
"""

import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHILD = """
import sys, time
from sim import build
from sim.step import plan as plans
from sim.facade.scene import Scene
import taichi as ti
precision, lanes, method = sys.argv[1], sys.argv[2] == "lanes", sys.argv[3]
start = time.perf_counter()
cfg = build("8", settings=dict(integrator=method, precision=precision, arch="cpu"))
sc = Scene(cfg, plans.forced(cfg, plans.LANES if lanes else plans.KNOTS, plans.SERIAL))
sc.advance(1)
ti.sync()
print(f"{time.perf_counter() - start:.1f}")
"""


def first_frame_s(precision, path, method, fast=False):
    with tempfile.TemporaryDirectory() as home:  # Taichi's offline cache lives under ~/.cache
        env = dict(os.environ, HOME=home, XDG_CACHE_HOME=os.path.join(home, ".cache"), ENABLE_TAICHI_HEADER_PRINT="0")
        env.pop("TI_OFFLINE_CACHE_FILE_PATH", None)
        env.pop("BIYON_FAST_COMPILE", None)
        if fast:
            env["BIYON_FAST_COMPILE"] = "1"
        run = subprocess.run(
            [sys.executable, "-c", CHILD, precision, path, method], cwd=ROOT, env=env, capture_output=True, text=True
        )
    if run.returncode != 0:
        raise SystemExit(run.stderr[-2000:])
    return float(run.stdout.split()[-1])


if __name__ == "__main__":
    from script_args import either, words

    sys.path.insert(0, ROOT)
    from sim.methods import METHODS

    args = words(__doc__, either(["f32", "f64", "fast", *METHODS]), "f32|f64|fast|METHOD")
    precision = next((a for a in args if a in ("f32", "f64")), "f32")
    fast = "fast" in args
    names = [a for a in args if a not in ("f32", "f64", "fast")] or ["semi-implicit-euler", "heun", "rk4"]
    for method in names:
        knots, lanes = (first_frame_s(precision, path, method, fast) for path in ("knots", "lanes"))
        how = "optimiser off" if fast else "product settings"
        print(
            f"{method:>20} task 8 {precision}, cold, {how}: per-knot {knots:5.1f} s, lanes {lanes:5.1f} s", flush=True
        )
