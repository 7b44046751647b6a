"""The forces measured term by term: the fits of both measuring variants (and of the second dt, where it was
asked: scaling.py), the update's one-stage numbers, and the dt power of v += a·dt^p."""

import dataclasses

import numpy as np

from . import judge_constants, scaling
from .answer_key import DT0, DT1, H, key_for
from .fit import drift_tau, fit
from .judge_update import update_numbers
from .probes import CHECKS_OF_FIT


def _fit_data(ctx, variant, key, dt=DT0):
    """[(x, v, a)] from a measuring variant's fit probes (run at `dt`), its τ, and the knots that never moved;
    or None."""
    probes = [p for p in ctx.variant_probes(variant) if p.name not in CHECKS_OF_FIT]
    trajs = [ctx.traj(p.name, variant) for p in probes]
    if any(t is None for t in trajs) or not all(np.isfinite(t[0]).all() and np.isfinite(t[1]).all() for t in trajs):
        return None
    fitted = key.fitted()
    moved = np.zeros(len(probes[0].x0), bool)
    for (x, v), p in zip(trajs, probes, strict=True):
        moved |= np.any(x[1] != p.x0, axis=1) | np.any(v[1] != p.v0, axis=1)
    live = fitted[moved[fitted]]
    if len(live) == 0:
        return None
    drift = drift_tau(probes[0].x0, trajs[0][0][1], probes[0].v0, trajs[0][1][1], live)
    applied = "dt" in ctx.run.module.get("variants", {}).get(variant, {}).get("applied", [])
    # the variant's dt, unless the drift moved as far as the written dt (a literal) or dt is not a constant
    literal = not applied or abs(drift - ctx.constant("dt", H)) < 1e-6 * H
    tau = drift if literal else dt
    states = [(p.x0, p.v0, (t[1][1] - p.v0) / tau) for p, t in zip(probes[1:], trajs[1:], strict=True)]
    stuck = [i for i in fitted if not moved[i]]
    return states, tau, live, stuck, literal and applied


def measure(ctx):
    """Fits of both measuring variants, the update's one-stage numbers, and the dt power of v += a·dt^p."""
    key = key_for(ctx.task)
    st = key.stencil()
    d0 = _fit_data(ctx, "small-dt", key)
    d1 = _fit_data(ctx, "changed", key)
    if d0 is None:
        return None
    states, tau0, live, stuck, dt_literal = d0
    f0 = fit(st, states, live)
    f1 = fit(st, d1[0], d1[2]) if d1 is not None else None
    dt_w = ctx.constant("dt", H)
    m_w = ctx.constant("m", key.m)
    m_w = m_w if isinstance(m_w, float) and m_w > 0 else key.m
    literal = tau0 if dt_literal else None  # the literal's value, where the positions moved by one
    if dt_literal and _velocity_takes_dt(f0, key, m_w, tau0):  # only the position step has the literal
        factor = tau0 / DT0
        f0, f1 = f0.scaled(factor), (f1.scaled(factor) if f1 is not None else None)
        states, tau0 = [(x, v, a * factor) for x, v, a in states], DT0
    forgotten = _velocity_forgotten(f0, tau0)
    if forgotten:  # v = a·dt: Δv/dt = a − v/dt, read as a damper on v of exactly 1/dt; the update's, said there
        f0 = dataclasses.replace(f0, absolute=f0.absolute + 1 / tau0)
        f1 = dataclasses.replace(f1, absolute=f1.absolute + 1 / d1[1]) if f1 is not None else None
    m = {"key": key, "fit0": f0, "fit1": f1, "tau0": tau0, "stuck": stuck, "dt_literal": dt_literal}
    m["literal"], m["forgotten"] = literal, forgotten
    m["states0"] = states
    m["dt_w"] = dt_w if isinstance(dt_w, float) and dt_w > 0 else H
    m["m_w"] = m_w
    _scaled_terms(ctx, m, key, st)
    m["update"] = update_numbers(ctx, m)
    scale = judge_constants.common_scale(m["fit0"], key, m["m_w"])
    if scale is not None:  # every term off alike: the update's factor, not the forces'
        m["fit0"] = m["fit0"].scaled(1 / scale)
        m["fit1"] = m["fit1"].scaled(1 / scale) if m["fit1"] is not None else None
        m["update"]["tau_v"] *= scale
    return m


def _velocity_takes_dt(f0, key, m_w, tau0):
    """True when the forces read at the literal's τ are all off by DT0/τ alike: the velocity step used the
    variant's dt, and only the positions moved by the literal."""
    ratios, want = judge_constants.term_ratios(f0, key, m_w), DT0 / tau0
    return bool(ratios) and all(abs(r - want) < 1e-3 * want for r in ratios)


def _velocity_forgotten(f0, tau0):
    """True when every fitted knot's acceleration holds −v/τ exactly: v = a·dt, the old velocity dropped."""
    absolute = f0.absolute[f0.knots]
    return bool(len(absolute)) and bool(np.all(np.abs(absolute * tau0 + 1) < 1e-3))


def _scaled_terms(ctx, m, key, st):
    """With the states measured at a second dt too (scaling.py): the terms scaled by dt, the fits that the term
    items judge (those terms without their dt) and the update's fit (those terms at the written dt)."""
    m["powers"] = {}
    d2 = _fit_data(ctx, "small-dt2", key, DT1) if any(v.name == "small-dt2" for v in ctx.variants) else None
    if d2 is None:
        return
    f2 = fit(st, d2[0], d2[2])
    found = scaling.powers(m["fit0"], f2, key, m["m_w"])
    if not found:
        return
    m["powers"] = found
    m["raw0"], m["raw2"] = m["fit0"], f2  # the measurements themselves, for the messages
    m["fit0"] = scaling.rescaled(m["fit0"], found, 1 / DT0)
    m["fit1"] = scaling.rescaled(m["fit1"], found, 1 / DT0) if m["fit1"] is not None else None
    m["fit_w"] = scaling.rescaled(m["fit0"], found, m["dt_w"])
