"""Measuring a submission's physics term by term from its one-frame map.

The acceleration a submission gives knot i is fitted, per knot, as a sum of candidate terms, each with its own
coefficient:
  for every possible partner j of i (the chain's two neighbours, the net's 12-neighbour stencil), with
  d = x_i − x_j, l = |d|, e = d/l, w = v_i − v_j:
      d, e, l·d            the spring: −k(l − l0)e = −k·d + k·l0·e; a missing normalisation, −k(l − l0)d, shows
                           as an l·d term
      w, (w·e)e            the damper on the relative velocity, in full or along the spring
  and once per knot: a constant vector (gravity) and v_i (a damper on the absolute velocity).
The handout's physics has coefficients −k/m, k·l0/m, 0, −c/m, 0, g, 0. The probes are random states (randomly
turned, so that gravity's fixed direction is told apart from the springs'), the step a tiny dt, so that every
method and every loop order reduces to Δv = a·dt. The fit is exact up to rounding when the student's forces are
sums of such terms; a residual says they are not.
"""

import math
from dataclasses import dataclass

import numpy as np

from sim.setup import topology
from sim.setup.topology import HALF_STENCIL

TERMS = ("d", "e", "ld", "w", "axial")  # the per-partner columns, in order
NET_OFFSETS = [  # the net's 12 partners, from sim/setup/topology.py's stencil: each kind's half, then its negation
    (o, kind) for kind, half in HALF_STENCIL.items() for o in (*half, *((-di, -dj) for di, dj in half))
]
REST_FACTOR = {**topology.REST_FACTOR, "segment": 1.0}  # a chain's segment: l0


@dataclass
class Stencil:
    """Every knot's possible partners: partner[i, s] (−1: none), with the spring class and direction of slot s."""

    partner: np.ndarray  # (n, S) int
    cls: list  # per slot: "segment" | "structural" | "shear" | "bending"
    direction: list  # per slot: "prev"/"next" or (di, dj)
    shape: tuple  # (n,) for a chain, (ni, nj) for a net

    @property
    def n(self):
        return self.partner.shape[0]

    def knot_name(self, i):
        if len(self.shape) == 1:
            return f"p{i}"
        return f"({i // self.shape[1]}, {i % self.shape[1]})"


def chain_stencil(n):
    partner = np.full((n, 2), -1)
    for i in range(n):
        if i > 0:
            partner[i, 0] = i - 1
        if i < n - 1:
            partner[i, 1] = i + 1
    return Stencil(partner, ["segment", "segment"], ["prev", "next"], (n,))


def net_stencil(ni, nj):
    partner = np.full((ni * nj, len(NET_OFFSETS)), -1)
    for i in range(ni):
        for j in range(nj):
            for s, ((di, dj), _) in enumerate(NET_OFFSETS):
                if 0 <= i + di < ni and 0 <= j + dj < nj:
                    partner[i * nj + j, s] = (i + di) * nj + (j + dj)
    return Stencil(partner, [c for _, c in NET_OFFSETS], [o for o, _ in NET_OFFSETS], (ni, nj))


# ---- states --------------------------------------------------------------------------------------------------


def _turn(rng, dim):
    """A random rotation matrix."""
    if dim == 2:
        a = rng.uniform(0, 2 * math.pi)
        return np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def rest_state(stencil, rest, rng, stretch=0.0):
    """Knots with every spring of the stencil at length rest·factor (stretch = 0), randomly turned and placed;
    stretch > 0 changes each segment (chain) or knot (net) by up to that fraction of the spacing."""
    if len(stencil.shape) == 1:
        n = stencil.shape[0]
        x = np.zeros((n, 2))
        for i in range(1, n):
            a = rng.uniform(0, 2 * math.pi)
            s = 1.0 + rng.uniform(-stretch, stretch)
            x[i] = x[i - 1] + rest * s * np.array([math.cos(a), math.sin(a)])
        return x - x.mean(axis=0) + rng.uniform(-rest, rest, 2)
    ni, nj = stencil.shape
    i, j = np.divmod(np.arange(ni * nj), nj)
    x = np.stack([(j - (nj - 1) / 2) * rest, np.zeros(ni * nj), (i - (ni - 1) / 2) * rest], axis=1)
    x += rng.uniform(-stretch, stretch, x.shape) * rest
    return x @ _turn(rng, 3).T + rng.uniform(-rest, rest, 3)


# ---- the fit -------------------------------------------------------------------------------------------------


def columns(stencil, x, v):
    """The candidate terms at every knot: (n, U, D) with U = 5·S + D + 1."""
    n, dim = x.shape
    p = np.where(stencil.partner >= 0, stencil.partner, 0)
    have = (stencil.partner >= 0)[:, :, None]
    d = (x[:, None, :] - x[p]) * have
    length = np.linalg.norm(d, axis=2, keepdims=True)
    e = np.divide(d, length, out=np.zeros_like(d), where=length > 0)
    w = (v[:, None, :] - v[p]) * have
    axial = np.sum(w * e, axis=2, keepdims=True) * e
    per = np.stack([d, e, length * d, w, axial], axis=2)  # (n, S, 5, D)
    cols = [per.reshape(n, -1, dim), np.broadcast_to(np.eye(dim), (n, dim, dim)), v[:, None, :]]
    return np.concatenate(cols, axis=1)


@dataclass
class Fit:
    """Per knot: coef (n, S, 5) for the partner terms, g (n, D), absolute (n,), residual (n,) relative."""

    stencil: Stencil
    coef: np.ndarray
    g: np.ndarray
    absolute: np.ndarray
    residual: np.ndarray
    knots: np.ndarray  # which knots were fitted

    def accel(self, x, v):
        """The fitted acceleration of every knot (0 for knots not fitted)."""
        cols = columns(self.stencil, x, v)
        theta = self.theta()
        a = np.einsum("nud,nu->nd", cols, theta)
        a[~np.isin(np.arange(len(x)), self.knots)] = 0.0
        return a

    def theta(self):
        n, s, _ = self.coef.shape
        return np.concatenate([self.coef.reshape(n, -1), self.g, self.absolute[:, None]], axis=1)

    def scaled(self, factor):
        return Fit(self.stencil, self.coef * factor, self.g * factor, self.absolute * factor, self.residual, self.knots)


def solve(a_mat, b):
    """Least squares with every column scaled to unit length: (coefficients, largest residual relative to b)."""
    norm = np.linalg.norm(a_mat, axis=0)
    norm[norm == 0] = 1.0
    sol = np.linalg.lstsq(a_mat / norm, b, rcond=None)[0] / norm
    return sol, np.abs(a_mat @ sol - b).max() / max(np.abs(b).max(), 1e-300)


def fit(stencil, states, knots):
    """Fit the terms to [(x, v, a)] at the given knots; slots without a partner get 0."""
    n, dim = states[0][0].shape
    s = stencil.partner.shape[1]
    cols = np.stack([columns(stencil, x, v) for x, v, _ in states])  # (P, n, U, D)
    target = np.stack([a for _, _, a in states])  # (P, n, D)
    theta = np.zeros((n, cols.shape[2]))
    residual = np.zeros(n)
    for i in knots:
        use = np.flatnonzero(np.abs(cols[:, i]).sum(axis=(0, 2)) > 0)  # drop slots with no partner
        a_mat = cols[:, i][:, use, :].transpose(0, 2, 1).reshape(-1, len(use))
        theta[i, use], residual[i] = solve(a_mat, target[:, i].reshape(-1))
    coef = theta[:, : 5 * s].reshape(n, s, 5)
    return Fit(stencil, coef, theta[:, 5 * s : 5 * s + dim], theta[:, -1], residual, np.asarray(knots))


def drift_tau(x0, x1, v0, v1, free):
    """The time a uniform drift u moved the knots by: Δx = τ·u + γ·Δv, fitted for τ (and γ) over the free knots."""
    u, dv = v0[free].reshape(-1), (v1 - v0)[free].reshape(-1)
    (tau, _), *_ = np.linalg.lstsq(np.stack([u, dv], axis=1), (x1 - x0)[free].reshape(-1), rcond=None)
    return float(tau)


# ---- the update ----------------------------------------------------------------------------------------------


def one_stage(x0, v0, x1, v1, a, free):
    """Fit Δv = τv·a and Δx = τx·v + γ·Δv over the free knots: (τx, γ, τv, residual relative)."""
    dv, dx = (v1 - v0)[free].reshape(-1), (x1 - x0)[free].reshape(-1)
    af, vf = a[free].reshape(-1), v0[free].reshape(-1)
    tau_v = float(dv @ af / max(af @ af, 1e-300))
    mat = np.stack([vf, dv], axis=1)
    (tau_x, gamma), *_ = np.linalg.lstsq(mat, dx, rcond=None)
    res_v = np.abs(dv - tau_v * af).max() / max(np.abs(dv).max(), 1e-300)
    res_x = np.abs(dx - mat @ np.array([tau_x, gamma])).max() / max(np.abs(dx).max(), 1e-300)
    return float(tau_x), float(gamma), tau_v, float(max(res_v, res_x))
