"""The stability meter against the scenes (README figures): for every explicit method on the chain (task 6), the
net (task 8) and the drape, the meter's largest stable step at the start state against the largest step at which
the scene, started at rest, does not gain energy over a long run (a scan up from 0.9 of the meter's step to the
first that gains, then bisection: energy_gain.energy_limit). f64 on the CPU.

    .venv/bin/python scripts/meter_accuracy.py [chain] [net] [drape] [frames=N] [METHOD ...]

frames=N sets the run length of the chain and the net (default 20000: just past a limit the growth is slow, and
the chain only shows it once it hangs still; 3000 frames put its RK2s' and RK4's thresholds 5-6 % too high).
"""

import dataclasses
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

from sim import build, methods, runtime  # noqa: E402

runtime.init("cpu", "f64")
from sim.facade.scene import Scene  # noqa: E402
from studies.energy_gain import energy_limit  # noqa: E402

SCENES = {"chain": ("6", 20000), "net": ("8", 20000), "drape": ("drape", 120)}
# the drape's 16384 knots make each trial slow: forward Euler there needs thousands of substeps a frame (a
# bisection of about half an hour), so it runs only when named (`drape explicit-euler`)
DRAPE_METHODS = ("semi-implicit-euler", "heun-seed", "heun", "midpoint", "verlet", "rk4", "rk-gill")


def main(names, only=(), frames=None):
    print("| scene | method | meter (s) | measured (s) | meter / measured |")
    print("|---|---|---|---|---|")
    for name in names:
        task, run = SCENES[name]
        run = frames if frames and name != "drape" else run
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
                got = energy_limit(sc, cfg, 0.9 * est.stable_dt, 2 * est.stable_dt, run, by_substeps=True)
            else:
                got = energy_limit(sc, cfg, 0.9 * est.stable_dt, 2 * est.stable_dt, run)
            sc.destroy()
            ratio = est.stable_dt / got if got else float("nan")
            print(
                f"| {name} | {m.name} | {est.stable_dt:.5g} | {got:.5g} | {ratio:.3f} |"
                f"  <!-- {time.perf_counter() - start:.0f} s -->",
                flush=True,
            )


if __name__ == "__main__":
    from script_args import either, words

    args = words(__doc__, either([*SCENES, *methods.METHODS]) + r"|frames=\d+", "chain|net|drape|frames=N|METHOD")
    frames = [int(a.split("=", 1)[1]) for a in args if a.startswith("frames=")]
    scenes = [a for a in args if a in SCENES]
    names = [a for a in args if a not in SCENES and not a.startswith("frames=")]
    main(scenes or list(SCENES), names, frames[-1] if frames else None)
