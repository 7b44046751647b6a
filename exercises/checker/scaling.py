"""A term scaled by dt (g·dt in the acceleration, a damper times dt): at the measuring dt such a term is a
millionth of itself and reads as missing. When a term's item fails, the check's waiting child measures the same
states once more at DT1 (job.Ask); a term that grew by (DT1/DT0)^p, in proportion, is scaled by dt^p. The term
items then judge the term without its dt (the springs, gravity and the damper as the file would have them at
dt = 1), the term's own item says how dt scales it, and the update is read with the term as it is at the written
dt."""

import dataclasses
import math

import numpy as np

from .answer_key import DT0, DT1
from .judge_forces import TOL
from .texts import fmt, fmt_dt, say

GROUPS = ("spring", "damper", "gravity")
ITEMS = ("item.spring.", "item.damper", "item.gravity")  # the terms' items: a failing one asks for the second dt
POWERS = (-2.0, -1.0, -0.5, 0.5, 1.0, 2.0)  # dt², dt, √dt, 1/√dt, 1/dt, 1/dt²
CLEAN = 0.05  # a measured power within this of one of POWERS is that power
PROPORTIONAL = 1e-3  # relative: the term at DT1 is its DT0 self times one factor, up to this


def second_dt(ctx, ask, judge, measure):
    """The check judged again with the small-dt states measured at DT1 as well, when a term's item failed and
    the file takes dt from its constant; None when nothing was asked or no term is scaled by dt. measure(run,
    variants) and judge(run, variants, measured) are results.py's: the measurement alone (the cheap question
    first), then the whole check with it."""
    failed = any(c.status == "fail" and c.id.startswith(ITEMS) for c in ctx.out)
    small = ctx.run.module.get("variants", {}).get("small-dt", {})
    if ctx.measured is None or not failed or "dt" not in small.get("applied", []):
        return None
    probes = ctx.variant_probes("small-dt")
    got = ask({"dt": DT1}, probes)
    if not got or any(g is None for g in got):
        return None
    module = {**ctx.run.module, "variants": {**ctx.run.module["variants"], "small-dt2": small}}
    results = {**ctx.run.results, **{("small-dt2", p.name): g for p, g in zip(probes, got, strict=True)}}
    run = dataclasses.replace(ctx.run, module=module, results=results)
    small_dt = next(v for v in ctx.variants if v.name == "small-dt")
    variants = [*ctx.variants, dataclasses.replace(small_dt, name="small-dt2", overrides={"dt": DT1})]
    measured = measure(run, variants)
    if not measured or not measured["powers"]:
        return None
    again = judge(run, variants, measured)
    return again if again.measured and again.measured["powers"] else None


def _parts(fit, key, group):
    """The group's coefficients over the fitted knots, flattened (the spring's law, the damper's relative, axial
    and absolute parts, gravity)."""
    st = fit.stencil
    have = key.present(st)[fit.knots]
    if group == "gravity":
        return fit.g[fit.knots].ravel()
    if group == "spring":
        return fit.coef[fit.knots][have][:, 0:3].ravel()
    return np.concatenate([fit.coef[fit.knots][have][:, 3:5].ravel(), fit.absolute[fit.knots]])


def _off(fit, key, group, m_w):
    """True when the group's measurement at DT0 is not the handout's term (so its item fails)."""
    st = fit.stencil
    have = key.present(st)[fit.knots]
    if group == "gravity":
        g_e = np.asarray(key.g, float)
        scale = np.linalg.norm(g_e) or (9.8 if key.net else 980.0)
        return bool(np.any(np.linalg.norm(fit.g[fit.knots] - g_e, axis=1) > TOL * scale))
    if group == "spring":
        kd = -fit.coef[fit.knots][have][:, 0] * m_w
        return bool(np.any(np.abs(kd - key.k) > TOL * key.k))
    cr = -fit.coef[fit.knots][have][:, 3] * m_w
    return bool(np.any(np.abs(cr - key.c) > TOL * (key.c or 5.0)))


def powers(f0, f2, key, m_w):
    """{group: p} for each term whose measurement at DT0 is off and which grew by (DT1/DT0)^p between the
    two, in proportion; p relative to the terms that do not scale (or to the least scaled, when every term
    scales: v += a·dt^p is the update's, said there)."""
    raw = {}
    for group in GROUPS:
        a, b = _parts(f0, key, group), _parts(f2, key, group)
        if not a.size or a @ a == 0.0:
            continue
        r = (a @ b) / (a @ a)
        if r <= 0 or np.linalg.norm(b - r * a) > PROPORTIONAL * np.linalg.norm(b):
            continue
        raw[group] = math.log(r) / math.log(DT1 / DT0)
    present = list(raw.values())
    if not present:
        return {}
    base = 0.0 if any(abs(p) < CLEAN for p in present) else min(present)
    out = {}
    for group, p in raw.items():
        near = min(POWERS, key=lambda q: abs(p - base - q))
        if abs(p - base - near) < CLEAN and _off(f0, key, group, m_w):
            out[group] = near
    return out


def rescaled(fit, found, factor):
    """`fit` with each scaled group multiplied by factor^p: 1/DT0 gives the terms without their dt, dt that at
    the written dt."""
    coef, g, absolute = fit.coef.copy(), fit.g.copy(), fit.absolute.copy()
    for group, p in found.items():
        f = factor**p
        if group == "gravity":
            g *= f
        elif group == "spring":
            coef[..., 0:3] *= f
        else:
            coef[..., 3:5] *= f
            absolute *= f
    return dataclasses.replace(fit, coef=coef, g=g, absolute=absolute)


def value(fit, key, group, m_w):
    """What the group measures as, for the message: g, or the median k or c."""
    have = key.present(fit.stencil)[fit.knots]
    if group == "gravity":
        return np.median(fit.g[fit.knots], axis=0)
    column = 0 if group == "spring" else 3
    return float(np.median(-fit.coef[fit.knots][have][:, column] * m_w))


def say_items(ctx, m, group):
    """The term's own items fail with what dt does to it, after what they say of the term without its dt."""
    key, m_w = m["key"], m["m_w"]
    ids = {"gravity": ("item.gravity",), "damper": ("item.damper",)}.get(group)
    nets = tuple(f"item.spring.{c}" for c in ("structural", "shear", "bending"))
    ids = ids or (nets if key.net else ("item.spring.law",))
    want = {"gravity": key.g, "damper": key.c, "spring": key.k}[group]
    params = {
        "term": say(f"scaled.term.{group}", ctx.lang),
        "how": say(f"scaled.power.{m['powers'][group]:g}", ctx.lang),
        "at0": fmt(value(m["raw0"], key, group, m_w)),
        "at1": fmt(value(m["raw2"], key, group, m_w)),
        "dt0": f"{DT0:g}", "dt1": f"{DT1:g}", "dt": fmt_dt(m["dt_w"]), "want": fmt(want),
        "written": fmt(value(m["fit_w"], key, group, m_w)),
    }  # fmt: skip
    for c in ctx.out:
        if c.id in ids:
            more = "" if c.status == "pass" else say("scaled.more", ctx.lang, said=c.message)
            c.status = "fail"
            ctx.restate(c, "scaled", {**params, "more": more})
