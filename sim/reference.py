"""The integrators in plain NumPy on any acceleration function: the linear theory's amplification matrices
come from these, and they are the vectorised NumPy baseline. The Taichi kernels in integrators.py follow the
same formulas stage by stage.

accel(x, v) -> a; pinned knots (a boolean mask) keep their position and zero velocity.
"""

from __future__ import annotations

import numpy as np


def _rk(x, v, accel, h, c, b):
    """Explicit Runge-Kutta with a diagonal Butcher tableau (c: stage offsets, b: weights)."""
    dx, dv = np.zeros_like(x), np.zeros_like(v)
    xs, vs = x, v
    for ci, bi in zip(c, b):
        if ci is not None:  # stage state from the previous stage's slope
            xs, vs = x + ci * h * slope_x, v + ci * h * slope_v
        slope_x, slope_v = vs, accel(xs, vs)
        dx, dv = dx + bi * slope_x, dv + bi * slope_v
    return x + h * dx, v + h * dv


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
        xn, vn = _rk(x, v, accel, h, (None, 1.0), (0.5, 0.5))
    elif method == "midpoint":
        xn, vn = _rk(x, v, accel, h, (None, 0.5), (0.0, 1.0))
    elif method == "rk4":
        xn, vn = _rk(x, v, accel, h, (None, 0.5, 0.5, 1.0), (1 / 6, 1 / 3, 1 / 3, 1 / 6))
    else:
        raise ValueError(f"unknown integrator {method!r}")
    if pinned is not None and np.any(pinned):
        xn, vn = np.array(xn), np.array(vn)
        xn[pinned], vn[pinned] = x[pinned], 0.0
    return xn, vn
