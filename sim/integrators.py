"""Per-knot update rules of each integrator, stage by stage.

All integrators share one shape: for each stage s, first every knot's acceleration is evaluated from the
stage state (X_s, V_s) into `a`, then `update(scene, i, s, h)` moves knot i using only its own entries.
The two phases are separate loops, so no knot moves while another still reads it (no in-place race).
Stage 0 reads (x, v); later stages read the stage state (xs, vs). NumPy twins: reference.py.
"""

import taichi as ti

STAGES = {
    "explicit-euler": 1,
    "semi-implicit-euler": 1,
    "heun-seed": 1,
    "heun": 2,
    "midpoint": 2,
    "rk4": 4,
    "backward-euler": 1,  # implicit: its own solver (implicit.py), not these stage updates
}

DESCRIPTION = {
    "explicit-euler": "forward Euler: p += v(t)·dt, v += a(t)·dt (order 1)",
    "semi-implicit-euler": "the handout's tasks 3–6: v += a·dt, then p += v(t+dt)·dt (symplectic, order 1)",
    "heun-seed": "the handout's task 7: v' = v + a(t)·dt, p += ½(v + v')·dt, a evaluated once (order 1)",
    "heun": "two-stage Heun (trapezoid RK2, second force evaluation at the predicted state, order 2)",
    "midpoint": "two-stage midpoint RK2 (force evaluated at t + dt/2, order 2)",
    "rk4": "classical fourth-order Runge–Kutta (order 4)",
    "backward-euler": "linearised backward Euler (Baraff–Witkin), matrix-free CG: stable at any dt, damps (order 1)",
}

# rk4 stage offsets and weights (slopes summed into xa, va with weights 1, 2, 2, 1, divided by 6 at the end)
_RK4_NEXT = (0.5, 0.5, 1.0)
_RK4_WEIGHT = (1.0, 2.0, 2.0, 1.0)


@ti.func
def one_stage(method: ti.template(), x, v, a, h):
    """The one-stage methods' step of one knot: (x, v) at t and a(t) to (x, v) at t + h."""
    xn, vn = x, v
    if ti.static(method == "explicit-euler"):
        xn, vn = x + h * v, v + h * a
    elif ti.static(method == "semi-implicit-euler"):
        vn = v + h * a
        xn = x + h * vn
    elif ti.static(method == "heun-seed"):
        vn = v + h * a
        xn = x + 0.5 * h * (v + vn)
    return xn, vn


@ti.func
def update(sc: ti.template(), i, s: ti.template(), h):
    if sc.pin[i] != 0:
        # Pinned (fixed or held by the mouse): still, zero velocity, and so is its stage state.
        sc.v[i] = sc.v[i] * 0
        if ti.static(STAGES[sc.method] > 1):
            sc.xs[i] = sc.x[i]
            sc.vs[i] = sc.v[i]
    else:
        a = sc.a[i]
        if ti.static(STAGES[sc.method] == 1):
            sc.x[i], sc.v[i] = one_stage(sc.method, sc.x[i], sc.v[i], a, h)
        elif ti.static(sc.method == "heun"):
            if ti.static(s == 0):
                sc.xa[i] = sc.v[i]
                sc.va[i] = a
                sc.xs[i] = sc.x[i] + h * sc.v[i]
                sc.vs[i] = sc.v[i] + h * a
            else:
                sc.x[i] += 0.5 * h * (sc.xa[i] + sc.vs[i])
                sc.v[i] += 0.5 * h * (sc.va[i] + a)
        elif ti.static(sc.method == "midpoint"):
            if ti.static(s == 0):
                sc.xs[i] = sc.x[i] + 0.5 * h * sc.v[i]
                sc.vs[i] = sc.v[i] + 0.5 * h * a
            else:
                sc.x[i] += h * sc.vs[i]
                sc.v[i] += h * a
        elif ti.static(sc.method == "rk4"):
            slope_x = ti.static(sc.V[s])[i]
            if ti.static(s == 0):
                sc.xa[i] = slope_x
                sc.va[i] = a
            else:
                sc.xa[i] += ti.static(_RK4_WEIGHT[s]) * slope_x
                sc.va[i] += ti.static(_RK4_WEIGHT[s]) * a
            if ti.static(s < 3):
                sc.xs[i] = sc.x[i] + ti.static(_RK4_NEXT[s]) * h * slope_x
                sc.vs[i] = sc.v[i] + ti.static(_RK4_NEXT[s]) * h * a
            else:
                sc.x[i] += h / 6.0 * sc.xa[i]
                sc.v[i] += h / 6.0 * sc.va[i]
