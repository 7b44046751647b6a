"""The stability meter against the scenes (README figures): for every explicit method on the chain (task 6), the
net (task 8) and the drape, the meter's largest stable step at the start state against the largest step at which
the scene, started at rest, does not gain energy over a long run (bisection). f64 on the CPU.

    .venv/bin/python scripts/meter_accuracy.py [chain] [net] [drape] [METHOD ...]
"""

import dataclasses
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

from sim import build, methods, runtime  # noqa: E402

runtime.init("cpu", "f64")
from sim.limits import energy_limit  # noqa: E402
from sim.scene import Scene  # noqa: E402

SCENES = {"chain": ("6", 3000), "net": ("8", 3000), "drape": ("drape", 120)}
# the drape's 16384 knots make each trial slow: forward Euler there needs thousands of substeps a frame (a
# bisection of about half an hour), so it runs only when named (`drape explicit-euler`)
DRAPE_METHODS = ("semi-implicit-euler", "heun-seed", "heun", "midpoint", "verlet", "rk4", "rk-gill")


def main(names, only=()):
    print("| scene | method | meter (s) | measured (s) | meter / measured |")
    print("|---|---|---|---|---|")
    for name in names:
        task, frames = SCENES[name]
        for m in methods.REGISTRY:
            wanted = m.name in only if only else not (name == "drape" and m.name not in DRAPE_METHODS)
            if not m.explicit or not wanted:
                continue
            cfg = build(task, settings=dict(precision="f64", arch="cpu", integrator=m.name, substeps=1))
            sc = Scene(cfg)
            est = sc.estimate()
            start = time.perf_counter()
            if name == "drape":
                cfg = dataclasses.replace(cfg, substeps=max(1, round(cfg.dt / est.stable_dt)))
                got = energy_limit(sc, cfg, 0.7 * est.stable_dt, 1.3 * est.stable_dt, frames, by_substeps=True)
            else:
                got = energy_limit(sc, cfg, 0.5 * est.stable_dt, 1.5 * est.stable_dt, frames)
            sc.destroy()
            ratio = est.stable_dt / got if got else float("nan")
            print(
                f"| {name} | {m.name} | {est.stable_dt:.5g} | {got:.5g} | {ratio:.3f} |"
                f"  <!-- {time.perf_counter() - start:.0f} s -->",
                flush=True,
            )


if __name__ == "__main__":
    scenes = [a for a in sys.argv[1:] if a in SCENES]
    main(scenes or list(SCENES), [a for a in sys.argv[1:] if a not in SCENES])
