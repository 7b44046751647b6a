"""What a check's child spends compiling a file (docs/testing.md): Taichi started as the checker's child starts it
(exercises/checker/runner.py `start_taichi`), with extra `ti.init` settings given as JSON, then four variants of
the file (as written, dt, k and h, another net size) loaded and run one frame each, as a failing task-8 check's
child does before its pause. Each setting in a fresh process, the settings taking turns.

    .venv/bin/python scripts/child_compile.py [--file F] [--turns 3] ['{}' '{"opt_level": 0}' ...]
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHILD = r"""
import json, os, sys, time
t0 = time.perf_counter()
sys.path.insert(0, ".")
import numpy as np
import runner
import taichi as ti

settings = json.loads(sys.argv[1])
init = ti.init
ti.init = lambda **kw: init(**{**kw, **settings})  # start_taichi's settings, these on top
ti_ = runner.start_taichi()
t1 = time.perf_counter()
source = open("submission.py").read()
copy = runner.state_kernel(ti_)
fields = {}
for vi, overrides in enumerate([{}, {"dt": 0.001}, {"k": 411.0, "h": 1.3}, {"NI": 7, "NJ": 5}]):
    module, _ = runner.load(source, f"s{vi}", overrides)
    n = module.NI * module.NJ
    if n not in fields:  # as the runner does: one field set a shape
        fields[n] = (ti.Vector.field(3, ti.f64, n), ti.Vector.field(3, ti.f64, n), ti.field(ti.i32, n))
    x, v, pin = fields[n]
    xa = np.random.default_rng(vi).random((n, 3))
    copy(x, v, pin, xa, xa, np.zeros(n, np.int32), 1)
    module.update(x, v, pin)
    ti.sync()
t2 = time.perf_counter()
print(f"start {t1 - t0:.2f} s, four variants {t2 - t1:.2f} s, CPU {time.process_time():.2f} s", flush=True)
os._exit(0)
"""


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--file", default=os.path.join(ROOT, "exercises", "solutions", "task8.py"))
    p.add_argument("--turns", type=int, default=3)
    p.add_argument("settings", nargs="*", default=["{}"], help="ti.init settings as JSON, one set an argument")
    args = p.parse_args()
    work = tempfile.mkdtemp(prefix="biyon-child-compile-")
    try:
        shutil.copy(os.path.join(ROOT, "exercises", "checker", "runner.py"), work)
        shutil.copy(os.path.join(ROOT, "sim", "frontend.py"), work)
        shutil.copy(args.file, os.path.join(work, "submission.py"))
        with open(os.path.join(work, "child.py"), "w") as fh:
            fh.write(CHILD)
        env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
        for _ in range(args.turns):
            for settings in args.settings:
                r = subprocess.run([sys.executable, "-I", "child.py", settings], cwd=work, env=env,
                                   capture_output=True, text=True, timeout=300)  # fmt: skip
                line = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr.strip()[-200:]
                print(f"{settings:50s} {line}", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
