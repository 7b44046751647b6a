"""The stability study behind `biyon chart stability`: the largest stable step of each method, measured on the
Taichi scenes (a scan up, then bisection) and predicted by linear theory (the spectral radius of the method's
one-step map on the linearised system). f64 on the CPU.
"""

import dataclasses
import math

import numpy as np

from sim import build
from sim import methods as registry
from sim.facade.scenes import Scenes
from sim.setup import topology
from sim.theory import stability
from sim.theory.stability import largest_stable, theory_limit
from sim.twins import reference


def stability_scene(name, k=300.0, c=5.0, seed=3, net=None):
    """Equilibrium (no gravity, springs at rest length) plus a small random push that excites every mode. `net`:
    the net's (NI, NJ), else task 8's."""
    rng = np.random.default_rng(seed)
    common = {"precision": "f64", "arch": "cpu", "g": "0,0" if name != "net" else "0,0,0", "k": k, "c": c}
    if name == "spring":
        cfg = build("3", settings={**common, "points": "0,0;0,30"})
    elif name == "chain":
        cfg = build("4", settings={**common, "points": ";".join(f"{30 * i},0" for i in range(6)), "c": c})
    else:
        cfg = build("8", settings={**common, **({"size": f"{net[0]},{net[1]}"} if net else {})})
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


# ---- stability ----------------------------------------------------------------------------------------------

STEPS, WINDOW, CHUNK = 2000, 40, 20  # a stability run, the windows whose energies are compared, steps per check
GROWTH = 1000.0  # a blow-up: the energy past 1000× the start's (a stable numerical orbit's true energy stays far
#                  below: semi-implicit Euler's reaches 1/(1 - (hω/2)²) of it, 1000× only within 0.05 % of its limit)


def linearise(cfg, x_eq, pinned):
    """(∂a/∂x, ∂a/∂v) of the free coordinates at the equilibrium, from the NumPy answer key."""
    model = reference.SpringModel.of(cfg)
    free = ~pinned & (np.arange(len(x_eq)) < cfg.active)

    def accel(xf, vf):
        x, v = x_eq.copy(), np.zeros_like(x_eq)
        x[free], v[free] = xf, vf
        return model.accel(x, v, pinned)[free]

    return reference.jacobians(accel, x_eq[free], np.zeros_like(x_eq[free]))


def cheap_guess(cfg):
    """The largest step the cheap bound ω_max² ≤ 2·max(Σk)/m allows for this method (an underestimate)."""
    w = stability.omega_max(cfg)
    lim = stability.limit(cfg.integrator, round(stability.zeta_at(cfg, w), 6))
    return lim / w if 0 < lim < math.inf else (1.0 if lim == math.inf else 0.01)


def measured_stable(sc, x0, v0, h, steps=STEPS, window=WINDOW, chunk=CHUNK):
    """Stable: finite, no spring past the stretch limit, the energy never above GROWTH × the start's (a blow-up
    that later saturates into a whirl still counts), and the energy of the last window not above the first
    window's (a slow growth near the limit counts too).

    Between the windows the steps run `chunk` at a time in one launch each (a frame of many substeps)."""
    base = sc.cfg
    sc.set_state(x0, v0)
    sc.time = sc.frame = 0
    e_start = sc.measure()[2]

    def run(frames, n):
        """The energies of `frames` frames of n steps, or None at a blow-up."""
        sc.retune(dataclasses.replace(base, dt=h * n, substeps=n))
        finite, e, stretch = sc.energies(frames)
        return e if finite and stretch <= sc.cfg.stretch_limit and e.max() <= GROWTH * e_start else None

    try:
        first = run(window, 1)
        if first is None or run((steps - 2 * window) // chunk, chunk) is None:
            return False
        last = run(window, 1)
        return last is not None and last.max() <= first.max()
    finally:
        sc.retune(base)


def measured_limit(sc, x0, v0, guess, hi=1.0, rel=5e-3):
    """Largest stable h (largest_stable): scan up from `guess` by 25 % steps to the first unstable one, then bisect;
    inf if every h up to `hi` is stable."""

    def stable(h):
        return measured_stable(sc, x0, v0, h)

    got = largest_stable(stable, min(guess, hi), cap=hi, down=2.0, least=1e-6, rel=rel)
    return math.inf if got >= hi else got


def stability_rows(
    scenes, methods=registry.NAMES, ks=(100, 300, 1000, 3000, 10000), cs=(1, 2.5, 5, 10, 20), progress=None, net=None
):
    """Rows: scene, method, k, c, measured largest stable dt, theory's, ratio. `net`: the net's size (task 8's by
    default; the quick chart's is smaller, the theory's dense eigenvalues cost the cube of its coordinates)."""
    rows, cache = [], Scenes()
    sweeps = [(k, 5.0, "k") for k in ks] + [(300.0, c, "c") for c in cs]
    for name in scenes:
        for k, c, swept in sweeps:
            cfg, x_eq, push, kick, pinned = stability_scene(name, k, c, net=net)
            jx, jv = linearise(cfg, x_eq, pinned)
            for method in methods:
                run_cfg = dataclasses.replace(cfg, integrator=method, substeps=1, stretch_limit=1.5)
                guess = cheap_guess(run_cfg)  # from the cheap bound on ω_max: no knowledge of the theory's answer
                theory = theory_limit(method, jx, jv, start=0.8 * guess)
                sc = cache.get(run_cfg)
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
