"""The update rule of one frame, read with the forces already measured: Δv = τv·a and Δx = τx·v + γ·Δv for
the one-stage methods (γ/τx = 1, 0, ½: semi-implicit Euler, forward Euler, the handout's Heun; τx and τv say
how dt is used), else the multi-stage methods and "moved inside the force loop" tried with the student's own
forces."""

import math

import numpy as np

from sim import methods as registry
from sim.twins.reference import step

from .fit import one_stage
from .texts import fmt, fmt_dt, fmt_pair

ONE_STAGE = 1e-4  # the frame is one stage (Δv = τv·a, Δx = τx·v + γ·Δv) up to this residual (relative)
# ... or up to this one where v += a·dt^p with p > 1: the small-dt variant's Δv is then DT0^(p−1) times as small
# against v's rounding, and the measured forces that much noisier (their error, not the frame's, is the residual)
ONE_STAGE_NOISY = 1e-2
MATCH = 1e-4  # a multi-stage or loop-order candidate matches the submission's step (relative)
# the multi-stage methods, tried with the student's forces
MULTI = tuple(m.name for m in registry.REGISTRY if m.explicit and m.kind != registry.ONE_STAGE)
# the wrong orders of the loops, each with its one-stage methods: "loop:" each point moved right after its own
# force, "vloop:" each point's velocity changed right after its force (positions after every force), "first:"
# every point moved before any force is computed
ORDERS = ("loop", "vloop", "first")
LOOPS = tuple(f"{o}:{m}" for o in ORDERS for m in ("semi-implicit-euler", "explicit-euler", "heun-seed"))


def _written_pair(ctx):
    """The two random probes of the written variant: x0, v0, x1, v1, pinned (stacked)."""
    out = []
    for name in ("random", "random2"):
        p = ctx.probes[name]
        x, v = ctx.traj(name)
        out.append((p.x0, p.v0, x[1], v[1], p.fixed.astype(bool)))
    return out


POWERS = (-1.0, 0.0, 0.5, 2.0)  # v += a·dt^p as students write it wrong: a / dt, a, a·sqrt(dt), a·dt²


def update_numbers(ctx, m):
    """τx, γ, τv of one frame as written, with the small-dt fit's forces; rescales the fits when v += a·dt^p."""
    f0 = m.get("fit_w", m["fit0"])  # a term scaled by dt as it is at the written dt (scaling.py)
    pairs = _written_pair(ctx)
    free = [np.isin(np.arange(len(p[0])), f0.knots) & ~p[4] for p in pairs]
    stack = [
        np.concatenate(parts)
        for parts in zip(*[(p[0][f], p[1][f], p[2][f], p[3][f]) for p, f in zip(pairs, free, strict=True)], strict=True)
    ]
    a = np.concatenate([f0.accel(p[0], p[1])[f] for p, f in zip(pairs, free, strict=True)])
    every = np.ones(len(a), bool)
    tau_x, gamma, tau_v, res = one_stage(*stack, a, every)
    power = 1.0
    if not m.get("powers") and res < ONE_STAGE_NOISY and tau_v > 0 and abs(math.log(m["dt_w"] / m["tau0"])) > 1:
        p = math.log(tau_v / m["tau0"]) / math.log(m["dt_w"] / m["tau0"])
        near = min(POWERS, key=lambda q: abs(p - q))
        # the forces look scaled by tau0^(p−1) only because dt is used as dt^p
        if abs(p - near) < 0.02 and (res < ONE_STAGE or near > 1):
            power = near
            factor = m["tau0"] ** (1 - power)
            m["fit0"] = f0.scaled(factor)
            m["fit1"] = m["fit1"].scaled(factor) if m["fit1"] is not None else None
            tau_v /= factor
    return {"tau_x": tau_x, "gamma": gamma, "tau_v": tau_v, "res": res, "power": power}


def _one_stage_tol(u):
    """The residual up to which the frame reads as one stage."""
    return ONE_STAGE_NOISY if u["power"] > 1 else ONE_STAGE


def identify_method(ctx, m):
    """The one-stage reading, or the multi-stage / loop-order method that reproduces the frame with the measured
    forces: (method or None, problem (key, params) or None)."""
    u, dt = m["update"], m["dt_w"]
    if u["res"] < _one_stage_tol(u):
        problem = _tau_problem(u, dt, ctx.task)
        if problem:
            return None, problem
        ratio = u["gamma"] / u["tau_x"]
        for method, target in (("semi-implicit-euler", 1.0), ("explicit-euler", 0.0), ("heun-seed", 0.5)):
            if abs(ratio - target) < 1e-5:
                return method, None
        return None, ("update.gamma", {"ratio": fmt(ratio)})
    f0 = m.get("fit_w", m["fit0"])
    best, err = None, math.inf
    for method in [*MULTI, *LOOPS]:
        e = 0.0
        for x0, v0, x1, v1, pinned in _written_pair(ctx):
            xs, vs = _candidate(method, f0, x0, v0, dt, pinned)
            free = ~pinned & np.isin(np.arange(len(x0)), f0.knots)
            scale_x = max(np.abs(x1[free] - x0[free]).max(), 1e-300)
            scale_v = max(np.abs(v1[free] - v0[free]).max(), 1e-300)
            e = max(e, np.abs(xs[free] - x1[free]).max() / scale_x, np.abs(vs[free] - v1[free]).max() / scale_v)
        if e < err:
            best, err = method, e
    if err < MATCH:
        return best, None
    x0, v0, x1, _, pinned = _written_pair(ctx)[0]
    want = "heun-seed" if ctx.task == 7 else "semi-implicit-euler"
    xs, _ = _candidate(want, f0, x0, v0, dt, pinned)
    i = int(np.argmax(np.abs(xs - x1).max(axis=1)))
    want_i, got_i = fmt_pair(xs[i], x1[i])
    return None, ("update.unknown", {"a": f0.stencil.knot_name(i), "want": want_i, "got": got_i})


def _candidate(method, f, x0, v0, dt, pinned):
    accel = lambda xx, vv: np.where(pinned[:, None], 0.0, f.accel(xx, vv))  # noqa: E731
    order, _, name = method.rpartition(":")
    if order:
        return {"loop": moved_in_loop, "vloop": velocity_in_loop, "first": moved_first}[order](
            name, accel, x0, v0, dt, pinned
        )
    return step(method, x0, v0, accel, dt, pinned)


def _x_step(method, v, vn):
    return {"semi-implicit-euler": vn, "explicit-euler": v, "heun-seed": 0.5 * (v + vn)}[method]


def velocity_in_loop(method, accel, x, v, h, pinned):
    """Each point's velocity changed right after its own force (later points' dampers see it), then every point
    moved in a second loop."""
    v0, v = v.copy(), v.copy()
    for i in range(len(x)):
        if not pinned[i]:
            v[i] = v[i] + h * accel(x, v)[i]
    free = ~pinned[:, None]
    return np.where(free, x + h * _x_step(method, v0, v), x), v


def moved_first(method, accel, x, v, h, pinned):
    """Every point moved by its velocity before any force is computed; the forces then from the moved state."""
    free = ~pinned[:, None]
    x1 = np.where(free, x + h * v, x)
    vn = np.where(free, v + h * accel(x1, v), v)
    return (x1 if method == "explicit-euler" else np.where(free, x + h * _x_step(method, v, vn), x)), vn


def moved_in_loop(method, accel, x, v, h, pinned):
    """Each point moved right after its own force, before the next point's (one loop, in index order)."""
    x, v = x.copy(), v.copy()
    for i in range(len(x)):
        if pinned[i]:
            continue
        a = accel(x, v)[i]
        vn = v[i] + h * a
        x[i] = x[i] + h * _x_step(method, v[i], vn)
        v[i] = vn
    return x, v


def _tau_problem(u, dt, task):
    tx, tv, gamma = u["tau_x"], u["tau_v"], u["gamma"]
    tol = 0.1 * _one_stage_tol(u)  # τ is read to a tenth of the frame's residual
    close = lambda a, b: abs(a - b) <= tol * abs(b)  # noqa: E731
    if task == 7 and close(tx, 2 * dt) and close(gamma, dt) and close(tv, dt):
        return "update.half_missing", {}
    for which, tau in (("x", tx), ("v", tv)):
        if close(tau, dt):
            continue
        if close(tau, 1.0):
            return f"update.{which}_no_dt", {}
        if close(tau, -dt):
            return f"update.{which}_sign", {}
        if close(tau, dt * dt):
            return f"update.{which}_dt_twice", {}
        return f"update.{which}_dt", {"tau": fmt_dt(tau), "dt": fmt_dt(dt)}
    return None
