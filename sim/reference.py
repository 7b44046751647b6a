"""The integrators in plain NumPy on any acceleration function: the linear theory's amplification matrices
come from these, and they are the vectorised NumPy baseline. The Taichi kernels in integrators.py follow the
same formulas stage by stage.

accel(x, v) -> a; pinned knots (a boolean mask) keep their position and zero velocity.
"""

from __future__ import annotations

import numpy as np


def _rk(x, v, accel, h, offsets, weights):
    """Explicit Runge-Kutta whose stage i+1 starts from stage i's slope (offsets[i]: its fraction of h)."""
    dx, dv = np.zeros_like(x), np.zeros_like(v)
    sx, sv = v, accel(x, v)  # stage 0's slope
    for i, w in enumerate(weights):
        dx, dv = dx + w * sx, dv + w * sv
        if i < len(offsets):
            xs, vs = x + offsets[i] * h * sx, v + offsets[i] * h * sv
            sx, sv = vs, accel(xs, vs)
    return x + h * dx, v + h * dv


def jacobians(accel, x, v):
    """∂a/∂x and ∂a/∂v by central differences (dense: for small systems and the linear theory)."""
    n = x.size
    jx, jv = np.zeros((n, n)), np.zeros((n, n))
    flat_x, flat_v = x.reshape(-1), v.reshape(-1)
    for col in range(n):
        for flat, jac, scale in ((flat_x, jx, np.abs(flat_x).max()), (flat_v, jv, np.abs(flat_v).max())):
            eps = 1e-6 * max(scale, 1.0)
            plus, minus = flat.copy(), flat.copy()
            plus[col] += eps
            minus[col] -= eps
            if flat is flat_x:
                diff = accel(plus.reshape(x.shape), v) - accel(minus.reshape(x.shape), v)
            else:
                diff = accel(x, plus.reshape(v.shape)) - accel(x, minus.reshape(v.shape))
            jac[:, col] = diff.reshape(-1) / (2 * eps)
    return jx, jv


def _backward_euler(x, v, accel, h):
    """One linearised backward Euler step: (I − h·∂a/∂v − h²·∂a/∂x)Δv = h·(a + h·∂a/∂x·v)."""
    jx, jv = jacobians(accel, x, v)
    a0 = accel(x, v).reshape(-1)
    lhs = np.eye(x.size) - h * jv - h * h * jx
    dv = np.linalg.solve(lhs, h * (a0 + h * jx @ v.reshape(-1))).reshape(v.shape)
    vn = v + dv
    return x + h * vn, vn


def step(method, x, v, accel, h, pinned=None):
    if method == "explicit-euler":
        a = accel(x, v)
        xn, vn = x + h * v, v + h * a
    elif method == "semi-implicit-euler":
        vn = v + h * accel(x, v)
        xn = x + h * vn
    elif method == "heun-seed":  # the handout's task 7: a evaluated once, at t
        vn = v + h * accel(x, v)
        xn = x + 0.5 * h * (v + vn)
    elif method == "heun":
        xn, vn = _rk(x, v, accel, h, (1.0,), (0.5, 0.5))
    elif method == "midpoint":
        xn, vn = _rk(x, v, accel, h, (0.5,), (0.0, 1.0))
    elif method == "rk4":
        xn, vn = _rk(x, v, accel, h, (0.5, 0.5, 1.0), (1 / 6, 1 / 3, 1 / 3, 1 / 6))
    elif method == "backward-euler":
        xn, vn = _backward_euler(x, v, accel, h)
    else:
        raise ValueError(f"unknown integrator {method!r}")
    if pinned is not None and np.any(pinned):
        xn, vn = np.array(xn), np.array(vn)
        xn[pinned], vn[pinned] = x[pinned], 0.0
    return xn, vn


class SpringModel:
    """The scene's forces in NumPy from an explicit spring list: the checker's answer key and the NumPy baseline.

    springs: (S, 3) rows (a, b, rest); damper: 'relative', 'axial', or None; g: gravity vector.
    """

    def __init__(self, springs, k, c, m, g, damper="relative"):
        self.a = springs[:, 0].astype(int)
        self.b = springs[:, 1].astype(int)
        self.rest = springs[:, 2].astype(float)
        self.k, self.c, self.m = k, c, m
        self.g = np.asarray(g, dtype=float)
        self.damper = damper if c > 0 else None

    @classmethod
    def of(cls, cfg):
        from . import topology

        return cls(topology.springs(cfg), cfg.k, cfg.c, cfg.m, cfg.g, cfg.damper)

    def spring_forces(self, x, v):
        """Force on knot b of each spring (knot a feels the opposite)."""
        d = x[self.b] - x[self.a]
        length = np.linalg.norm(d, axis=1)
        e = d / np.maximum(length, 1e-30)[:, None]
        f = (-self.k * (length - self.rest))[:, None] * e
        if self.damper:
            dv = v[self.b] - v[self.a]
            f -= self.c * (np.sum(dv * e, axis=1)[:, None] * e if self.damper == "axial" else dv)
        return f

    def accel(self, x, v, pinned=None):
        f = self.spring_forces(x, v)
        total = np.zeros_like(x)
        np.add.at(total, self.b, f)
        np.add.at(total, self.a, -f)
        a = total / self.m + self.g
        if pinned is not None:
            a[pinned] = 0.0
        return a

    def step(self, method, x, v, h, pinned=None):
        return step(method, x, v, lambda xx, vv: self.accel(xx, vv, pinned), h, pinned)
