"""Numerical studies behind `biyon chart`: error against cost, and the largest stable step, measured on the
Taichi scenes and predicted by linear theory. Everything here runs in f64; app/chart.py only draws.
"""

import dataclasses
import math
import time

import numpy as np
import taichi as ti

from . import build, reference, stability, topology
from .run import Diverged, check
from .scene import Scene
from .settings import INTEGRATORS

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


def stability_scene(name, k=300.0, c=5.0, seed=3):
    """Equilibrium (no gravity, springs at rest length) plus a small random push that excites every mode."""
    rng = np.random.default_rng(seed)
    common = {"precision": "f64", "arch": "cpu", "g": "0,0" if name != "net" else "0,0,0", "k": k, "c": c}
    if name == "spring":
        cfg = build("3", settings={**common, "points": "0,0;0,30"})
    elif name == "chain":
        cfg = build("4", settings={**common, "points": ";".join(f"{30 * i},0" for i in range(6)), "c": c})
    else:
        cfg = build("8", settings=common)
    x = topology.start_positions(cfg)
    push = rng.normal(0, 1e-3 * (cfg.l0 if cfg.scene != "net" else cfg.spacing), x.shape)
    if name == "spring":
        push[:, 0] = 0.0
    pinned = np.zeros(len(x), bool)
    pinned[list(cfg.fixed_indices)] = True
    kick = rng.normal(0, 1e-3, x.shape)  # velocities too: a mode of zero stiffness is only reached this way
    if name == "spring":
        kick[:, 0] = 0.0
    free = (~pinned & (np.arange(len(x)) < cfg.active))[:, None]
    return cfg, x, push * free, kick * free, pinned


# ---- work against precision ---------------------------------------------------------------------------------


def _scene_for(cache, cfg):
    key = cfg.structure()
    if key not in cache:
        cache[key] = Scene(cfg)
    sc = cache[key]
    sc.retune(cfg)
    return sc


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
    if sc.method == "backward-euler":
        return 1 + (sc.solver.iterations[None] - iterations_before) / max(sc.frame * sc.substeps, 1)
    from .integrators import STAGES

    return STAGES[sc.method]


def cost(sc, frames, repeats=5):
    """(min wall seconds per simulated second over `repeats` runs after a warm-up, force evaluations per
    simulated second). Taichi is synchronised; compile time falls in the warm-up."""
    sc.reset()
    sc.advance(1)
    best = math.inf
    evals = 0.0
    for _ in range(repeats):
        before = sc.solver.iterations[None] if sc.method == "backward-euler" else 0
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


def work_precision(scenes, methods=INTEGRATORS, ladder=(1, 2, 4, 8, 16, 32, 64, 128), repeats=5, progress=None):
    """Rows: scene, method, substeps, dt, error, wall_s_per_sim_s, force_evals_per_sim_s, status, reference_error."""
    frames = round(T_END / DT)
    cache, rows = {}, []
    for name in scenes:
        base = work_scene(name)
        omega = math.sqrt(base.k / base.m)
        if name == "spring":
            truth, ref_err = None, 0.0
        else:  # fine-step RK4, checked against itself at half the step (Richardson: its own error)
            fine = 16 * max(ladder)
            ref = run_to(_scene_for(cache, dataclasses.replace(base, integrator="rk4", substeps=fine)), frames)
            ref2 = run_to(_scene_for(cache, dataclasses.replace(base, integrator="rk4", substeps=2 * fine)), frames)
            truth, ref_err = ref2, phase_error(*ref, *ref2, omega) * 16 / 15
        for method in methods:
            for n in ladder:
                cfg = dataclasses.replace(base, integrator=method, substeps=n)
                sc = _scene_for(cache, cfg)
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


# ---- stability ----------------------------------------------------------------------------------------------

STEPS, WINDOW, CHUNK = 2000, 40, 20  # a stability run, the windows whose energies are compared, steps per check
GROWTH = 1000.0  # a blow-up: the energy past 1000× the start's (a stable numerical orbit's true energy stays far
#                  below: semi-implicit Euler's reaches 1/(1 - (hω/2)²) of it, 1000× only within 0.05 % of its limit)

POLYNOMIAL = {  # stability functions R(z) of the Runge–Kutta methods: one step multiplies a mode by R(h·μ)
    "explicit-euler": (1, 1),
    "heun": (1, 1, 1 / 2),
    "midpoint": (1, 1, 1 / 2),
    "rk4": (1, 1, 1 / 2, 1 / 6, 1 / 24),
}


def linearise(cfg, x_eq, pinned):
    """(∂a/∂x, ∂a/∂v) of the free coordinates at the equilibrium, from the NumPy answer key."""
    model = reference.SpringModel.of(cfg)
    free = ~pinned & (np.arange(len(x_eq)) < cfg.active)

    def accel(xf, vf):
        x, v = x_eq.copy(), np.zeros_like(x_eq)
        x[free], v[free] = xf, vf
        return model.accel(x, v, pinned)[free]

    return reference.jacobians(accel, x_eq[free], np.zeros_like(x_eq[free]))


def spectral_radius(method, jx, jv, h, eig=None):
    if method in POLYNOMIAL:
        mu = eig if eig is not None else system_eigenvalues(jx, jv)
        z = h * mu
        r = np.zeros_like(z)
        for p, coef in enumerate(POLYNOMIAL[method]):
            r = r + coef * z**p
        return float(np.abs(r).max())
    n = len(jx)
    eye = np.eye(n)
    if method == "semi-implicit-euler":  # v' = v + h·a(x, v), x' = x + h·v'
        g = np.block([[eye + h * h * jx, h * (eye + h * jv)], [h * jx, eye + h * jv]])
    elif method == "heun-seed":  # v' = v + h·a, x' = x + h·v + h²/2·a
        g = np.block([[eye + h * h / 2 * jx, h * eye + h * h / 2 * jv], [h * jx, eye + h * jv]])
    elif method == "backward-euler":
        return 0.0 if h > 0 else 1.0  # every mode decays (limit ∞)
    else:
        raise ValueError(method)
    return float(np.abs(np.linalg.eigvals(g)).max())


def system_eigenvalues(jx, jv):
    n = len(jx)
    return np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [jx, jv]]))


def theory_limit(method, jx, jv, start=1e-5, hi=1.0, rel=1e-3):
    """Largest h with spectral radius ≤ 1, scanning up from `start` (a step known to be stable), then bisecting;
    inf past `hi`."""
    if method == "backward-euler":
        return math.inf
    eig = system_eigenvalues(jx, jv) if method in POLYNOMIAL else None
    tol = 1e-9

    def stable(h):
        return spectral_radius(method, jx, jv, h, eig) <= 1 + tol

    lo, h = 0.0, start
    while h < hi and stable(h):
        lo, h = h, h * 1.25
    if h >= hi:
        return math.inf
    while h - lo > rel * h:
        mid = 0.5 * (lo + h)
        lo, h = (mid, h) if stable(mid) else (lo, mid)
    return lo


def cheap_guess(cfg):
    """The largest step the cheap bound ω_max² ≤ 2·max(Σk)/m allows for this method (an underestimate)."""
    w = stability.omega_max(cfg)
    lim = stability.limit(cfg.integrator, round(stability.zeta_at(cfg, w), 6))
    return lim / w if 0 < lim < math.inf else (1.0 if lim == math.inf else 0.01)


def measured_stable(sc, x0, v0, steps=STEPS, window=WINDOW, chunk=CHUNK):
    """Stable: finite, no spring past the stretch limit, the energy never above GROWTH × the start's (a blow-up
    that later saturates into a whirl still counts), and the energy of the last window not above the first
    window's (a slow growth near the limit counts too).

    Between the windows the steps run `chunk` at a time in one launch each (a frame of many substeps)."""
    h = sc.dt
    sc.set_state(x0, v0)
    sc.time = sc.frame = 0
    e_start = sc.measure()[2]

    def advance(n):
        sc.dt, sc.substeps = h * n, n
        sc.advance(1)
        finite, stretch, e = sc.measure()
        return e if finite and stretch <= sc.cfg.stretch_limit and e <= GROWTH * e_start else None

    def window_max():
        energies = [advance(1) for _ in range(window)]
        return None if None in energies else max(energies)

    try:
        first = window_max()
        if first is None:
            return False
        for _ in range((steps - 2 * window) // chunk):
            if advance(chunk) is None:
                return False
        last = window_max()
        return last is not None and last <= first
    finally:
        sc.dt, sc.substeps = h, 1


def measured_limit(sc, x0, v0, guess, hi=1.0, rel=5e-3):
    """Largest stable h: scan up from `guess` by 25 % steps to the first unstable one, then bisect."""

    def stable(h):
        sc.dt = h
        return measured_stable(sc, x0, v0)

    lo = min(guess, hi)
    while not stable(lo):
        lo /= 2
        if lo < 1e-6:
            return 0.0
    up = lo * 1.25
    while stable(up):
        if up >= hi:
            return math.inf
        lo, up = up, min(up * 1.25, hi)
    while up - lo > rel * lo:
        mid = 0.5 * (lo + up)
        lo, up = (mid, up) if stable(mid) else (lo, mid)
    return lo


def stability_rows(
    scenes, methods=INTEGRATORS, ks=(100, 300, 1000, 3000, 10000), cs=(1, 2.5, 5, 10, 20), progress=None
):
    """Rows: scene, method, k, c, measured largest stable dt, theory's, ratio."""
    rows, cache = [], {}
    sweeps = [(k, 5.0, "k") for k in ks] + [(300.0, c, "c") for c in cs]
    for name in scenes:
        for k, c, swept in sweeps:
            cfg, x_eq, push, kick, pinned = stability_scene(name, k, c)
            jx, jv = linearise(cfg, x_eq, pinned)
            for method in methods:
                run_cfg = dataclasses.replace(cfg, integrator=method, substeps=1, stretch_limit=1.5)
                guess = cheap_guess(run_cfg)  # from the cheap bound on ω_max: no knowledge of the theory's answer
                theory = theory_limit(method, jx, jv, start=0.8 * guess)
                sc = _scene_for(cache, run_cfg)
                measured = measured_limit(sc, x_eq + push, kick, guess)
                rows.append(
                    dict(
                        scene=name,
                        knots=cfg.knots,
                        method=method,
                        swept=swept,
                        k=k,
                        c=c,
                        measured_dt=measured,
                        theory_dt=theory,
                        ratio=measured / theory if math.isfinite(theory) and theory > 0 else math.nan,
                    )
                )
                if progress:
                    progress()
    return rows
