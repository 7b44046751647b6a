"""Linear stability theory: the largest stable h·ω of each method on one damped mode, and the cheap bound
on a scene's highest frequency (ω_max² ≤ 2·max_i(Σ k at i)/m)."""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np

from .. import methods as registry
from ..setup import topology
from ..twins import reference


class Estimate(NamedTuple):
    """What the stability meter (meter.py) or the cheap bound says of a scene."""

    omega_max: float  # rad/s, the highest frequency
    stable_dt: float  # s, the largest step the method takes without growth (inf: any; 0: none)
    source: str  # "lanczos" (at the state) or "bound" (the cheap bound from k, m and the stencil)


NEVER = 0.0  # a method that is unstable for every h > 0 on this mode


def amplification(method, s, zeta):
    """The matrix that one step of h·ω = s maps (x, v/ω) by (and a, for verlet), for x'' = -x - 2ζx' (ω = 1)."""
    return reference.one_step_matrix(method, np.array([[-1.0]]), np.array([[-2.0 * zeta]]), s)


def radius(method, s, zeta):
    return float(max(abs(np.linalg.eigvals(amplification(method, s, zeta)))))


@functools.lru_cache(maxsize=4096)
def limit(method, zeta=0.0, tol=1e-13):
    """Largest s = h·ω with spectral radius ≤ 1 on all of (0, s]; NEVER when small steps already grow."""
    if registry.get(method).kind == registry.IMPLICIT:
        return math.inf  # every mode decays at every step (as spectral_radius says): no scan needed
    grid = np.linspace(1e-3, 8.0, 1600)
    lo = 0.0
    for s in grid:
        if radius(method, s, zeta) > 1.0 + tol:
            break
        lo = s
    else:
        return math.inf
    if lo == 0.0:
        return NEVER
    hi = s
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if radius(method, mid, zeta) > 1.0 + tol:
            hi = mid
        else:
            lo = mid
    return lo


def omega_max(cfg) -> float:
    """Cheap safe bound on the highest angular frequency (rad/s)."""
    return math.sqrt(2.0 * topology.max_stiffness_sum(cfg) / cfg.m)


def zeta_at(cfg, omega) -> float:
    """Damping ratio of a mode of frequency ω under the spring-shaped damper: ζ = c·ω/(2k)."""
    if not cfg.damped or cfg.k == 0:
        return 0.0
    return cfg.c * omega / (2.0 * cfg.k)


def margin(cfg, substeps):
    """(h·ω_max, the method's limit at that mode) for the given substeps."""
    w = omega_max(cfg)
    return cfg.dt / substeps * w, limit(cfg.integrator, round(zeta_at(cfg, w), 6))


def estimate_bound(cfg):
    """The cheap bound's (omega_max, stable_dt, source) from the config alone: the meter's fallback."""
    w = omega_max(cfg)
    lim = limit(cfg.integrator, round(zeta_at(cfg, w), 6))
    return Estimate(w, lim / w if w > 0 else math.inf, "bound")


AUTO_SAFETY = 0.9
AUTO_CAP = 1000


def substeps_for(cfg, stable_dt) -> int:
    """The fewest substeps whose step dt/n stays under AUTO_SAFETY × stable_dt (capped; at least 1)."""
    if cfg.motion != "physics" or stable_dt == math.inf:
        return 1
    if not stable_dt > 0:
        return AUTO_CAP
    return max(1, min(AUTO_CAP, math.ceil(cfg.dt / (AUTO_SAFETY * stable_dt))))


def planned_substeps(cfg) -> int:
    """The substeps a frame of cfg takes, known from the config alone: as set, or for auto the cheap bound's plan
    (the meter plans from the state once the scene exists, up to about a third fewer)."""
    if cfg.substeps != "auto":
        return int(cfg.substeps)
    return substeps_for(cfg, estimate_bound(cfg).stable_dt)


# ---- a small linear system's exact theory (the charts' lines, the meter's reduced modes) ------------------


def spectral_radius(method, jx, jv, h, eig=None, blocks=False):
    """Largest |eigenvalue| of one step's map: from R(h·μ) on the system's eigenvalues μ where the method is a
    Runge–Kutta polynomial (its tableau), else from the matrix of its own step (reference.one_step_matrix).
    blocks: jx, jv are diagonal (uncoupled modes), so the map's eigenvalues are those of each mode's block."""
    m = registry.get(method)
    if m.kind == registry.IMPLICIT:
        return 0.0 if h > 0 else 1.0  # every mode decays (limit ∞)
    poly = m.polynomial()
    if poly is not None:
        mu = eig if eig is not None else system_eigenvalues(jx, jv)
        z = h * mu
        r = np.zeros_like(z)
        for p, coef in enumerate(poly):
            r = r + coef * z**p
        return float(np.abs(r).max())
    g = reference.one_step_matrix(method, jx, jv, h)
    if blocks:  # mode i's entries: x_i, v_i (and a_i), B apart
        n = len(jx)
        idx = np.arange(n)[:, None] + n * np.arange(len(g) // n)[None, :]
        return float(np.abs(np.linalg.eigvals(g[idx[:, :, None], idx[:, None, :]])).max())
    return float(np.abs(np.linalg.eigvals(g)).max())


def system_eigenvalues(jx, jv):
    n = len(jx)
    return np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [jx, jv]]))


def largest_stable(stable, start, cap=math.inf, grow=1.25, down=None, least=0.0, rel=5e-3, resolved=None):
    """The largest step that `stable` accepts below the first one it refuses: the one search of the theory, the
    stability chart's runs and the meter's checks (studies/). From `start`, down by factors of `down` while it is
    refused (none without `down`: 0.0 at once; 0.0 too below `least`); then up by factors of `grow` to the first
    refused step (`cap` if the scan reaches it and cap is accepted); then a bisection between the two, to `rel` of
    the step or until resolved(lo, hi) says the bracket is as fine as it can be (whole substeps). A scan up, not a
    bisection over a bracket: where the accepted steps do not form an interval it finds the first boundary."""
    lo = start
    while not stable(lo):
        if down is None:
            return 0.0
        lo /= down
        if lo < least:
            return 0.0
    hi = min(lo * grow, cap)
    while stable(hi):
        if hi >= cap:
            return cap
        lo, hi = hi, min(hi * grow, cap)
    while hi - lo > rel * lo and not (resolved is not None and resolved(lo, hi)):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return lo


def theory_limit(method, jx, jv, start=1e-5, hi=1.0, rel=1e-3, blocks=False, floor=False):
    """Largest h with spectral radius ≤ 1 (largest_stable from `start`); inf if every h up to `hi` is. blocks: see
    spectral_radius. floor: a start that is not stable means never stable (0), else the search steps down."""
    if not registry.get(method).explicit:
        return math.inf
    eig = system_eigenvalues(jx, jv) if registry.get(method).polynomial() is not None else None
    tol = 1e-9

    def stable(h):
        return spectral_radius(method, jx, jv, h, eig, blocks) <= 1 + tol

    got = largest_stable(stable, start, cap=hi, down=None if floor else 2.0, rel=rel)
    return math.inf if got >= hi else got


@functools.lru_cache(maxsize=64)
def damping_limit(method):
    """Largest h·γ with no growth on a mode of pure damping, v' = -γ·v (no stiffness): 2 for the Eulers and the
    RK2s, 2.79 for RK4; inf for backward Euler."""
    return theory_limit(method, np.zeros((1, 1)), -np.ones((1, 1)), start=1e-3, hi=100.0, rel=1e-9)
