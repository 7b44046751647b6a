"""The integrators in plain NumPy on any acceleration function: the linear theory's amplification matrices
come from these, and they are the vectorised NumPy baseline. The Taichi kernels in integrators.py follow the
same formulas stage by stage.

accel(x, v) -> a; pinned knots (a boolean mask) keep their position and zero velocity.
"""

from __future__ import annotations

import numpy as np

from .. import methods
from ..physics import terms


def _rk(x, v, accel, h, method):
    """Explicit Runge-Kutta from the method's Butcher tableau: stage i starts from x + h·Σ_j a[i][j]·k_j."""
    kx, kv = [v], [accel(x, v)]  # stage slopes of x and v
    for row in method.a:
        xs = x + h * sum(c * k for c, k in zip(row, kx, strict=False) if c)
        vs = v + h * sum(c * k for c, k in zip(row, kv, strict=False) if c)
        kx.append(vs)
        kv.append(accel(xs, vs))
    dx = sum(w * k for w, k in zip(method.b, kx, strict=True) if w)
    dv = sum(w * k for w, k in zip(method.b, kv, strict=True) if w)
    return x + h * dx, v + h * dv


def verlet(x, v, a, accel, h):
    """Velocity Verlet from (x, v) and a, the acceleration the previous step left: (x, v, a) at t + h.
    a(t + h) is evaluated at the new position and the predicted velocity v + h·a (the same as v(t + h) when
    nothing depends on velocity, where this is exact Störmer–Verlet), and is reused by the next step."""
    xn = x + h * v + 0.5 * h * h * a
    an = accel(xn, v + h * a)
    return xn, v + 0.5 * h * (a + an), an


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
    """One step of `method` (a name in methods.py) from (x, v). verlet starts afresh, with a = accel(x, v): the
    first step of a run (`steps` carries a from step to step, as the Taichi scene does)."""
    return steps(method, x, v, accel, h, 1, pinned)


def steps(method, x, v, accel, h, count, pinned=None):
    """count steps of `method` from (x, v); pinned knots keep their position and get zero velocity."""
    m = methods.get(method)
    a = accel(x, v) if m.kind == methods.VERLET else None
    for _ in range(count):
        if m.kind == methods.ONE_STAGE:
            a = accel(x, v)
            vn = v + h * a
            if m.beta == 1.0:  # the same operations as the Taichi kernels (passes.one_stage)
                xn = x + h * vn
            elif m.beta == 0.0:
                xn = x + h * v
            else:
                xn = x + h * ((1.0 - m.beta) * v + m.beta * vn)
        elif m.kind == methods.RK:
            xn, vn = _rk(x, v, accel, h, m)
        elif m.kind == methods.VERLET:
            xn, vn, a = verlet(x, v, a, accel, h)
        else:
            xn, vn = _backward_euler(x, v, accel, h)
        if pinned is not None and np.any(pinned):
            xn, vn = np.array(xn), np.array(vn)
            xn[pinned], vn[pinned] = x[pinned], 0.0
        x, v = xn, vn
    return x, v


def one_step_matrix(method, jx, jv, h):
    """The matrix by which one step of `method` maps the state it carries on the linear system a = jx·x + jv·v:
    (x, v), or (x, v, a) for verlet (whose a is carried from step to step). From the method's own step, so that
    the stability theory cannot disagree with the code."""
    n = len(jx)
    parts = 3 if methods.get(method).kind == methods.VERLET else 2
    basis = np.eye(parts * n)  # one row per basis state: the rows of x, v (and a)
    x, v = basis[:, :n], basis[:, n : 2 * n]

    def accel(xx, vv):
        return xx @ jx.T + vv @ jv.T

    if parts == 3:
        out = verlet(x, v, basis[:, 2 * n :], accel, h)
    else:
        out = steps(method, x, v, accel, h, 1)
    return np.hstack(out).T


class SpringModel:
    """The scene's forces in NumPy from an explicit spring list: the checker's answer key and the NumPy baseline.

    springs: (S, 3) rows (a, b, rest); damper: 'relative', 'axial', or None; g: gravity vector; drag: the air
    drag rate. The knot terms (gravity, air drag) are sim/physics/terms.py's NumPy halves.
    """

    def __init__(self, springs, k, c, m, g, damper="relative", drag=0.0):
        self.a = springs[:, 0].astype(int)
        self.b = springs[:, 1].astype(int)
        self.rest = springs[:, 2].astype(float)
        self.k, self.c, self.m = k, c, m
        self.g = np.asarray(g, dtype=float)
        self.damper = damper if c > 0 else None
        self.drag = drag  # air drag rate (sim/physics/terms.py)
        self._ends = np.concatenate([self.b, self.a])  # each spring's force lands on b, and its opposite on a

    @classmethod
    def of(cls, cfg):
        from ..setup import topology

        return cls(topology.springs(cfg), cfg.k, cfg.c, cfg.m, cfg.g, cfg.damper, cfg.drag)

    def spring_forces(self, x, v):
        """Force on knot b of each spring (knot a feels the opposite). x, v: (knots, D), or a batch of states
        (..., knots, D), each row the same bits as alone."""
        d = x[..., self.b, :] - x[..., self.a, :]
        length = np.linalg.norm(d, axis=-1)
        e = d / np.maximum(length, 1e-30)[..., None]
        f = (-self.k * (length - self.rest))[..., None] * e
        if self.damper:
            dv = v[..., self.b, :] - v[..., self.a, :]
            f -= self.c * (np.sum(dv * e, axis=-1)[..., None] * e if self.damper == "axial" else dv)
        return f

    def accel(self, x, v, pinned=None):
        """The acceleration of (knots, D) states, or of a batch (..., knots, D) with pinned (..., knots)."""
        f = self.spring_forces(x, v)
        both = np.concatenate([f, -f], axis=-2)  # summed in the order np.add.at on b, then on a, would: the same bits
        n, dim = x.shape[-2], x.shape[-1]
        batch = int(np.prod(x.shape[:-2], dtype=int))
        ends = self._ends if batch == 1 else (self._ends + n * np.arange(batch)[:, None]).ravel()  # a state's own bins
        flat = both.reshape(-1, dim)
        total = np.stack([np.bincount(ends, flat[:, d], batch * n) for d in range(dim)], axis=1).reshape(x.shape)
        a = terms.numpy_accel(self, total / self.m, v)
        if pinned is not None:
            a[pinned] = 0.0
        return a

    def step(self, method, x, v, h, pinned=None):
        return step(method, x, v, lambda xx, vv: self.accel(xx, vv, pinned), h, pinned)

    def steps(self, method, x, v, h, count, pinned=None):
        return steps(method, x, v, lambda xx, vv: self.accel(xx, vv, pinned), h, count, pinned)
