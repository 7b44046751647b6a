"""The energy study behind `biyon chart energy`: how each method's total energy drifts on the undamped chain and
net. A symplectic method's error stays bounded (it conserves a nearby energy exactly); the others drift up
(forward Euler, the handout's Heun, the RK2s) or down (backward Euler, RK4 at large steps). f64 on the CPU.
"""

import dataclasses
import math

from sim import build
from sim import methods as registry
from sim.facade.scene import Scene
from sim.facade.scenes import Scenes

SCENES = ("chain", "net")
SECONDS = 60.0
SAMPLE = 0.25  # seconds per CSV point: the signed error of largest size within each window (spikes stay)
BLOWN = 1e6  # an error past a million times the motion's energy: diverged, the curve stops


def energy_scene(name):
    """The handout's chain (task 6) and net (task 8) without their dampers, f64 on the CPU."""
    common = {"precision": "f64", "arch": "cpu", "c": 0.0}
    return build("6" if name == "chain" else "8", settings=common)


def motion_energy(cfg):
    """E(start) - E(equilibrium): the energy the motion carries, which errors are measured against (the total
    energy itself depends on where y = 0 is). The equilibrium comes from relaxing the scene with backward
    Euler under a heavy damper."""
    relax = dataclasses.replace(cfg, integrator="backward-euler", c=20.0, dt=1 / 30, substeps=4)
    sc = Scene(relax)
    start = sc.energy()
    sc.advance(900)
    rest = sc.energy()
    sc.destroy()
    return start - rest


def drift_rows(scenes=SCENES, methods=registry.NAMES, substeps=(1, 4), seconds=SECONDS, progress=None):
    """Rows: scene, method, substeps, dt, t, rel_error ((E(t) - E(0)) / motion energy), status."""
    rows = []
    for name in scenes:
        base = energy_scene(name)
        scale = motion_energy(base)
        scenes = Scenes()  # one compiled scene per method: substeps are a run-time setting
        for method in methods:
            for n in substeps:
                sc = scenes.get(dataclasses.replace(base, integrator=method, substeps=n, stretch_limit=math.inf))
                sc.reset()
                rows += _run(sc, name, scale, seconds)
                if progress:
                    progress()
        scenes.clear()
    return sorted(rows, key=lambda r: (SCENES.index(r["scene"]), r["substeps"], registry.NAMES.index(r["method"])))


def _run(sc, name, scale, seconds):
    e0 = sc.energy()
    per = max(1, round(SAMPLE / sc.dt))
    frames = round(seconds / sc.dt)
    rows, worst, status = [], 0.0, "ok"
    _, energies, _ = sc.energies(frames)  # cut short after the block where a coordinate stopped being finite
    for f in range(1, frames + 1):
        e = energies[f - 1] if f <= len(energies) else math.inf
        err = (e - e0) / scale if math.isfinite(e) else math.inf
        if not math.isfinite(err) or abs(err) > BLOWN:
            status = "diverged"
        elif abs(err) > abs(worst):
            worst = err
        if f % per == 0 or status == "diverged":
            rows.append(
                dict(
                    scene=name,
                    method=sc.method,
                    substeps=sc.substeps,
                    dt=sc.h,
                    t=round(f * sc.dt, 6),
                    rel_error=worst if status == "ok" else math.nan,
                    status=status,
                )
            )
            worst = 0.0
        if status == "diverged":
            break
    return rows
