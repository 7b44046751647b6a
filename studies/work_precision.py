"""The work-precision study behind `biyon chart work-precision`: error against cost on the Taichi scenes (the
stability study is in stability_chart.py, the energy study in energy_drift.py). Everything here runs in f64;
app/chart.py only draws.
"""

import dataclasses
import math
import time

import numpy as np
import taichi as ti

from sim import build
from sim import methods as registry
from sim.facade.run import Diverged, check
from sim.facade.scenes import Scenes

T_END = 1.0  # simulated seconds at which errors are measured
DT = 1.0 / 30.0  # a frame of the studies: its substeps make the dt ladder, from 1/30 s (where methods fail) down
COST_FRAMES = 30  # simulated frames per timed run (wall time is reported per simulated second)
FLOOR = 10.0  # a point within 10× of the reference's own error is marked "floor" (not used in fits)


# ---- scenes -----------------------------------------------------------------------------------------------


def work_scene(name):
    """The three scenes of the work-precision chart (f64, CPU)."""
    common = {"precision": "f64", "arch": "cpu", "dt": DT}
    if name == "spring":  # task 6's damper, no gravity: the exact solution is known
        return build("6", settings={**common, "points": "0,0;0,50", "g": "0,0"})
    if name == "chain":  # task 6's chain released straight and level: a smooth swing, no violent start
        return build("6", settings={**common, "points": ";".join(f"{30 * i},0" for i in range(6))})
    return build("8", settings=common)


def exact_spring(t, x0=20.0, k=300.0, c=5.0, m=1.0):
    """Stretch of the damped single spring released from rest: the spec's exact solution."""
    decay = c / (2 * m)
    wd = math.sqrt(k / m - decay**2)
    return math.exp(-decay * t) * (x0 * math.cos(wd * t) + decay * x0 / wd * math.sin(wd * t))


def exact_spring_velocity(t, x0=20.0, k=300.0, c=5.0, m=1.0):
    """d/dt of exact_spring."""
    decay = c / (2 * m)
    wd = math.sqrt(k / m - decay**2)
    return -math.exp(-decay * t) * x0 * (wd + decay**2 / wd) * math.sin(wd * t)


# ---- work against precision ---------------------------------------------------------------------------------


def run_to(sc, frames):
    """(positions, velocities) after `frames` frames from the start, or None if it diverged."""
    sc.reset()
    try:
        for _ in range(frames):
            sc.advance(1)
        check(sc)
    except Diverged:
        return None
    return sc.state()


def phase_error(x, v, x_ref, v_ref, omega):
    """max over knots of |(Δx, Δv/ω)|: a norm that no phase coincidence at T can hide."""
    return float(np.sqrt(np.sum((x - x_ref) ** 2, axis=1) + np.sum((v - v_ref) ** 2, axis=1) / omega**2).max())


def force_evals_per_step(sc, iterations_before):
    if sc.implicit:
        return 1 + (sc.solver.iterations[None] - iterations_before) / max(sc.frame * sc.substeps, 1)
    return registry.get(sc.method).stages


def cost(sc, frames, repeats=5):
    """(min wall seconds per simulated second over `repeats` runs after a warm-up, force evaluations per
    simulated second). Taichi is synchronised; compile time falls in the warm-up."""
    sc.reset()
    sc.advance(1)
    best = math.inf
    evals = 0.0
    for _ in range(repeats):
        before = sc.solver.iterations[None] if sc.implicit else 0
        sc.reset()
        ti.sync()
        start = time.perf_counter()
        for _ in range(frames):
            sc.advance(1)
        ti.sync()
        best = min(best, time.perf_counter() - start)
        evals = force_evals_per_step(sc, before)
    simulated = frames * sc.dt
    return best / simulated, evals * sc.substeps * frames / simulated


def work_precision(scenes, methods=registry.NAMES, ladder=(1, 2, 4, 8, 16, 32, 64, 128), repeats=5, progress=None):
    """Rows: scene, method, substeps, dt, error, wall_s_per_sim_s, force_evals_per_sim_s, status, reference_error."""
    frames = round(T_END / DT)
    cache, rows = Scenes(), []
    for name in scenes:
        base = work_scene(name)
        omega = math.sqrt(base.k / base.m)
        if name == "spring":
            truth, ref_err = None, 0.0
        else:  # fine-step RK4, checked against itself at half the step (Richardson: its own error)
            fine = 16 * max(ladder)
            ref = run_to(cache.get(dataclasses.replace(base, integrator="rk4", substeps=fine)), frames)
            ref2 = run_to(cache.get(dataclasses.replace(base, integrator="rk4", substeps=2 * fine)), frames)
            truth, ref_err = ref2, phase_error(*ref, *ref2, omega) * 16 / 15
        for method in methods:
            for n in ladder:
                cfg = dataclasses.replace(base, integrator=method, substeps=n)
                sc = cache.get(cfg)
                got = run_to(sc, frames)
                if got is None or not np.all(np.isfinite(got[0])):
                    err, status = math.nan, "diverged"
                elif name == "spring":
                    exact = np.zeros((2, 2))
                    exact[1] = (0.0, 30.0 + exact_spring(T_END))
                    vel = np.zeros((2, 2))
                    vel[1, 1] = exact_spring_velocity(T_END)
                    err, status = phase_error(got[0], got[1], exact, vel, omega), "ok"
                else:
                    err = phase_error(*got, *truth, omega)
                    status = "ok" if err > FLOOR * ref_err else "floor"
                wall, evals = cost(sc, COST_FRAMES, repeats) if status != "diverged" else (math.nan, math.nan)
                rows.append(
                    dict(
                        scene=name,
                        knots=base.knots,
                        method=method,
                        substeps=n,
                        dt=DT / n,
                        error=err,
                        wall_s_per_sim_s=wall,
                        force_evals_per_sim_s=evals,
                        status=status,
                        reference_error=ref_err,
                    )
                )
                if progress:
                    progress()
    return rows


def fitted_order(rows, scene, method, last=3):
    """Least-squares slope of log(error) against log(dt) over the `last` smallest-dt stable points above the
    reference's floor (the asymptotic range)."""
    pts = sorted(
        (r["dt"], r["error"])
        for r in rows
        if r["scene"] == scene and r["method"] == method and r["status"] == "ok" and r["error"] > 0
    )
    pts = pts[:last]
    if len(pts) < 2:
        return math.nan
    lx, ly = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(lx, ly, 1)[0])
