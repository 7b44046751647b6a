"""Where a damped scene from rest starts to gain energy, measured: the step that the stability meter
(sim/theory/meter.py) is held to (tests/test_meter.py, scripts/meter_accuracy.py, docs/stability.md). f64 on the CPU.
"""

import dataclasses
import math

import numpy as np

from sim.theory.stability import largest_stable


def gains_energy(sc, frames, tol=1e-9):
    """Run `frames` frames from the start. True when a coordinate stops being finite, or the energy of the second
    half of the run rises past the start's, or the last twentieth's rises past the twentieth before the half
    (a late growth). A damped scene from rest never does either once its first steps are past; forward Euler's
    first step alone gains h²|a|²/2 (it moves v, not x), which is why the first half is not judged."""
    sc.reset()
    start = sc.energy()
    finite, later, _ = sc.energies(frames)
    if not finite:
        return True
    e = np.concatenate([[start], later])
    scale = tol * max(np.abs(e).max(), 1.0)
    half, part = len(e) // 2, max(1, len(e) // 20)
    return bool(e[half:].max() > e[0] + scale or e[-part:].max() > e[half - part : half].max() + scale)


def energy_limit(sc, cfg, start, cap, frames, rel=5e-3, by_substeps=False, scan=0.01):
    """The smallest step at which `cfg`'s scene (from its start, at rest) gains energy over `frames` frames, or
    rather the largest stable step below it: a scan up from `start` in steps of `scan` (down first, while `start`
    itself gains) to the first step that gains, then a bisection to `rel` between it and the last stable one.
    A scan, not a bisection over a bracket: on the chain the steps that gain do not form an interval (stable
    pockets lie past the first gain, where the swing settles differently), and a bisection lands on whichever
    boundary its bracket straddles. Over dt with one substep, or (by_substeps) over whole substeps of cfg.dt
    (h = dt/n), whose resolution is then 1/n. `cap` if no step up to it gains."""

    def n_of(h):
        return math.ceil(cfg.dt / h - 1e-9)

    def stable(h):
        if by_substeps:
            sc.retune(dataclasses.replace(cfg, substeps=n_of(h)))
        else:
            sc.retune(dataclasses.replace(cfg, dt=h, substeps=1))
        return not gains_energy(sc, frames)

    def resolved(lo, hi):  # by_substeps: no whole substep count lies strictly between the two
        return by_substeps and n_of(0.5 * (lo + hi)) in (n_of(lo), n_of(hi))

    lo = largest_stable(stable, start, cap, grow=1 + scan, down=1 + scan, least=1e-3 * start, rel=rel,
                        resolved=resolved)  # fmt: skip
    return cfg.dt / n_of(lo) if by_substeps and 0 < lo < cap else lo
