"""Judging the mass and the constants from how the measured terms follow the constants when the "changed"
variant replaces them (answer_key.CHANGE): a term that does not follow its constant holds a literal, a mass that
multiplies or is missing shows in every ratio. Each function returns what items_physics.py says of it."""

import numpy as np

from .answer_key import CHANGE, M1
from .fit import REST_FACTOR
from .judge_forces import TOL, summary
from .texts import fmt


def term_ratios(fit, key, m_w):
    """Each of the task's force terms (springs, gravity, damper) as measured, over the handout's."""
    s = summary(fit, key, 1.0)
    ratios = [s["k"] * m_w / key.k] if s["k"] is not None else []
    if key.task >= 5 and s["g"] is not None:
        ratios.append(s["g"])
    if key.task >= 6 and s["c"] is not None:
        ratios.append(s["c"] * m_w / key.c)
    return ratios


def common_scale(fit, key, m_w):
    """The factor S by which every force term (springs, gravity, damper) is off alike, when a task has two or
    more and they agree (v += S·a·dt: one cause, in the update); else None."""
    ratios = term_ratios(fit, key, m_w)
    if len(ratios) < 2 or abs(ratios[0]) < TOL or abs(ratios[0] - 1) < TOL:
        return None
    return ratios[0] if np.ptp(ratios) <= TOL * abs(ratios[0]) else None


def follow_ratios(fit0, fit1, key, key1):
    """How each term changed from the handout's constants to the changed ones, against how it should have:
    1 where it follows; {term: ratio}."""
    s0, s1 = summary(fit0, key, 1.0), summary(fit1, key1, 1.0)
    out = {}
    for term, e0, e1 in (("k", key.k / key.m, key1.k / key1.m), ("c", key.c / key.m, key1.c / key1.m)):
        if s0[term] and s1[term] and abs(s0[term]) > TOL * abs(e0):
            out[term] = (s1[term] / e1) / (s0[term] / e0)
    if s0["g"] and s1["g"] and abs(s0["g"]) > TOL:
        out["g"] = s1["g"] / s0["g"]  # both already relative to their own g
    by_class = {}
    for slot, (a, b) in right_rests(fit0, fit1, key, key1).items():
        by_class.setdefault(slot[0], []).append(b / a)
    out.update({f"rest.{cls}": float(np.median(v)) for cls, v in by_class.items()})
    return out


def mass_verdict(ratios):
    """(status, key, params) for a = f/m, from how k, c and g followed m = 1 → 1.61; a term that followed m
    while another did not is named (the damper added after the division, say)."""
    right = {t for t in ("k", "c") if ratios.get(t) is not None and abs(ratios[t] - 1) < TOL}
    for term in ("k", "c"):
        r = ratios.get(term)
        which = "" if not right else (".damper" if term == "c" else ".springs")
        if r is not None and abs(r - M1 * M1) < TOL * M1 * M1:
            return "fail", "mass.times", {"m": fmt(M1)}
        if r is not None and abs(r - M1) < TOL * M1:
            return "fail", f"mass.unused{which}", {"m": fmt(M1)}
    r = ratios.get("g")
    if r is not None and abs(r - 1 / M1) < TOL:
        return "fail", "mass.gravity_divided", {"m": fmt(M1)}
    if r is not None and abs(r - M1) < TOL * M1:
        return "fail", "mass.gravity_times", {"m": fmt(M1)}
    return "pass", "mass.ok", {}


def literal_verdicts(ratios, key):
    """[(name, value)] for each constant the forces did not follow (a literal written where it belongs)."""
    out = []
    if "k" in ratios and abs(ratios["k"] - 1 / CHANGE["k"]) < TOL:
        out.append(("k", key.k))
    if "c" in ratios and abs(ratios["c"] - 1 / CHANGE["c"]) < TOL:
        out.append(("c", key.c))
    if "g" in ratios and abs(ratios["g"] - 1 / CHANGE["g"]) < TOL:
        out.append(("g", key.g))
    name = "h" if key.net else "l0"
    for term, r in ratios.items():
        if term.startswith("rest.") and abs(r - 1 / CHANGE[name]) < TOL:
            out.append((name, key.rest))
            break
    return out


def slot_rests(fit, key):
    """{(class, direction): the median over knots of measured rest / expected rest} of one fit."""
    st, have, rests = fit.stencil, key.present(fit.stencil), key.rest_of(fit.stencil)
    out = {}
    for i in fit.knots:
        for s in np.flatnonzero(have[i]):
            kd = -fit.coef[i, s, 0]
            if kd:
                out.setdefault((st.cls[s], st.direction[s]), []).append(fit.coef[i, s, 1] / kd / rests[s])
    return {slot: float(np.median(v)) for slot, v in out.items()}


def right_rests(fit0, fit1, key, key1):
    """{slot: (written, changed)}, each slot's measured rest over its key's, for the slots whose rest was right
    as written. The others say nothing of how the rest followed its constant: a rest wrong as written (or a
    missing spring, whose rest is a ratio of roundings) is for the springs' items."""
    r0, r1 = slot_rests(fit0, key), slot_rests(fit1, key1)
    return {slot: (a, r1[slot]) for slot, a in r0.items() if slot in r1 and abs(a - 1) <= TOL}


def rest_verdicts(fit0, fit1, key):
    """[(class, direction, measured rest, expected rest)] in the changed variant, for each spring class and
    direction whose rest length changed otherwise than h (or l0) did: a literal in one direction of a class
    (the class's median hides it), or sqrt(2 * h) in place of sqrt(2) * h, which equals it at h = 1 only."""
    changed = key.as_changed()
    out = []
    for slot, (a, b) in right_rests(fit0, fit1, key, changed).items():
        if abs(b / a - 1) > TOL:
            want = REST_FACTOR[slot[0]] * changed.rest
            out.append((slot[0], slot[1], b * want, want))
    return out
