"""Linear stability theory: the largest stable h·ω of each method on one damped mode, and the cheap bound
on a scene's highest frequency (ω_max² ≤ 2·max_i(Σ k at i)/m)."""

from __future__ import annotations

import functools
import math

import numpy as np

from . import reference, topology

NEVER = 0.0  # a method that is unstable for every h > 0 on this mode


def amplification(method, s, zeta):
    """The matrix that one step of h·ω = s maps (x, v/ω) by (and a, for verlet), for x'' = -x - 2ζx' (ω = 1)."""
    return reference.one_step_matrix(method, np.array([[-1.0]]), np.array([[-2.0 * zeta]]), s)


def radius(method, s, zeta):
    return float(max(abs(np.linalg.eigvals(amplification(method, s, zeta)))))


@functools.lru_cache(maxsize=4096)
def limit(method, zeta=0.0, tol=1e-13):
    """Largest s = h·ω with spectral radius ≤ 1 on all of (0, s]; NEVER when small steps already grow."""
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


AUTO_SAFETY = 0.9
AUTO_CAP = 1000


def auto_substeps(cfg) -> int:
    """Fewest substeps that keep h·ω_max under the method's limit with a safety margin (capped)."""
    w = omega_max(cfg)
    if w == 0.0 or cfg.motion != "physics":
        return 1
    lim = limit(cfg.integrator, round(zeta_at(cfg, w), 6))
    if lim == NEVER:
        return AUTO_CAP
    return max(1, min(AUTO_CAP, math.ceil(cfg.dt * w / (AUTO_SAFETY * lim))))
