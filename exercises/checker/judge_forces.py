"""Judging each measured physics term on its own: the springs of each class, gravity, the damper, the mass and
the constants. Each function returns (status, message key, parameters); a term is judged only from its own
coefficients, so a wrong damper never fails the springs."""

import numpy as np

from .answer_key import CHANGE, M1
from .fit import REST_FACTOR
from .texts import fmt

TOL = 1e-3  # relative: the measurement is exact up to about 1e-6

RATIO_WORDS = ((2.0, "twice"), (0.5, "half"), (-1.0, "negative"))


def ratio_word(value, expected):
    if expected:
        for target, word in RATIO_WORDS:
            if abs(value / expected - target) < TOL * abs(target):
                return word
    return "other"


def _close(a, b, scale):
    return abs(a - b) <= TOL * abs(scale)


# ---- springs -----------------------------------------------------------------------------------------------


def slot_defects(fit, key, m_w, rest=None):
    """{(i, s): (defect, values)} for every fitted slot that is wrong; defect in missing, extra, unnormalised,
    k, rest."""
    st = fit.stencil
    have = key.present(st)
    rests = key.rest_of(st, rest)
    k = key.k
    out = {}
    for i in fit.knots:
        for s in range(st.partner.shape[1]):
            if st.partner[i, s] < 0:
                continue
            length = rests[s]
            kd, kl, kn = -fit.coef[i, s, 0] * m_w, fit.coef[i, s, 1] * m_w, -fit.coef[i, s, 2] * m_w
            there = abs(kd) * length + abs(kl) + abs(kn) * length**2 > TOL * k * length
            if not there:
                if have[i, s]:
                    out[i, s] = ("missing", {})
                continue
            if not have[i, s]:
                out[i, s] = ("extra", {})
            elif abs(kn) * length**2 > TOL * k * length:
                out[i, s] = ("unnormalised", {"k": kn})
            elif not _close(kd, k, k):
                out[i, s] = ("k", {"k": kd, "rest": kl / kd if kd else float("nan")})
            elif not _close(kl / kd, length, length):
                out[i, s] = ("rest", {"rest": kl / kd})
    return out


def _which_rest(value, key, cls):
    """'h', '√2·h', '2·h' (or 'l0') when a wrong rest length equals another class's."""
    names = {1.0: "h", 2**0.5: "√2·h", 2.0: "2·h"} if key.net else {1.0: "l0"}
    for factor, name in names.items():
        if _close(value, factor * key.rest, key.rest):
            return name
    return None


def judge_class(defects, fit, key, cls, part):
    """One spring class: part 'law' (k, rest, normalisation), 'presence' (missing, one way, ends, extra) or
    'all'. Returns (status, message key, params)."""
    st = fit.stencil
    mine = {(i, s): d for (i, s), d in defects.items() if st.cls[s] == cls}
    law = {q: d for q, d in mine.items() if d[0] in ("unnormalised", "k", "rest")}
    presence = {q: d for q, d in mine.items() if d[0] in ("missing", "extra")}
    if part == "law":
        presence = {}
    if part == "presence":
        law = {}
    if presence:
        return ("fail", *_presence(presence, fit, key, cls))
    if law:
        return ("fail", *_law(law, fit, key, cls))
    return ("pass", f"spring.ok.{cls}", {"k": fmt(key.k), "rest": fmt(key.rest_of(st)[st.cls.index(cls)])})


def _presence(presence, fit, key, cls):
    st = fit.stencil
    have = key.present(st)
    slots = [(i, s) for i in fit.knots for s in range(st.partner.shape[1]) if have[i, s] and st.cls[s] == cls]
    missing = [q for q, d in presence.items() if d[0] == "missing"]
    extra = sorted(q for q, d in presence.items() if d[0] == "extra")
    if extra and not missing:
        i, s = extra[0]
        return "spring.extra", {"a": st.knot_name(i), "b": st.knot_name(st.partner[i, s]), "task": key.task}
    if len(missing) == len(slots):
        return f"spring.missing.{cls}", {}
    by_dir = {}
    for i, s in slots:
        by_dir.setdefault(st.direction[s], []).append((i, s) in presence)
    gone = [d for d, flags in by_dir.items() if all(flags)]
    one_way = [d for d in gone if _opposite(d) not in gone]  # a spring felt at one end and not the other
    if one_way and len(gone) < len(by_dir):
        i, s = next(q for q in missing if st.direction[q[1]] == one_way[0])
        j = st.partner[i, s]
        return "spring.one_way", {"a": st.knot_name(j), "b": st.knot_name(i), "dirs": ", ".join(map(_dir, one_way))}
    if gone and len(gone) < len(by_dir):  # both ends of these springs feel nothing: the springs are not there
        return f"spring.missing_axis.{cls}", {"dirs": ", ".join(map(_dir, gone))}
    ends = {0, st.n - 1}
    if not key.net and {i for i, _ in missing} <= ends:
        return "spring.ends", {}
    i, s = sorted(missing)[0]
    return "spring.missing_one", {"a": st.knot_name(i), "b": st.knot_name(st.partner[i, s])}


def _opposite(d):
    if isinstance(d, str):
        return {"prev": "next", "next": "prev"}[d]
    return (-d[0], -d[1])


def _dir(d):
    if isinstance(d, str):
        return {"prev": "i − 1", "next": "i + 1"}[d]
    return f"({d[0]:+d}, {d[1]:+d})"


def _law(law, fit, key, cls):
    st = fit.stencil
    kinds = [d[0] for d in law.values()]
    kind = max(set(kinds), key=kinds.count)
    items = [(q, d) for q, d in sorted(law.items()) if d[0] == kind]
    (i, s), (_, values) = items[0]
    where = {"a": st.knot_name(i), "b": st.knot_name(st.partner[i, s])}
    if kind == "unnormalised":
        return "spring.unnormalised", where
    if kind == "k":
        ks = [d[1]["k"] for _, d in items]
        same = np.ptp(ks) <= TOL * key.k and len(items) == len(law)
        word = ratio_word(values["k"], key.k)
        if word == "negative":  # with springs alone, −a in the force or in v += a·dt read the same
            return ("spring.sign" if key.task >= 5 else "spring.sign_or_update"), where
        name = f"spring.k.{word}" if same else "spring.k_at"
        return name, {**where, "k": fmt(values["k"]), "want": fmt(key.k)}
    rest = values["rest"]
    want = key.rest_of(st)[s]
    other = _which_rest(rest, key, cls)
    return f"spring.rest.{cls}", {**where, "rest": fmt(rest), "as": other or "", "want": fmt(want)}


# ---- gravity and the damper --------------------------------------------------------------------------------


def judge_gravity(fit, key):
    g_e = np.asarray(key.g, float)
    scale = np.linalg.norm(g_e) or (9.8 if key.net else 980.0)
    gs = fit.g[fit.knots]
    wrong = np.linalg.norm(gs - g_e, axis=1) > TOL * scale
    if not wrong.any():
        return ("pass", "gravity.ok", {"g": fmt(g_e)}) if key.task >= 5 else None
    if key.task < 5:
        return "fail", "gravity.not_yet", {"g": fmt(gs[np.argmax(wrong)]), "task": key.task}
    spread = np.linalg.norm(gs - gs[wrong][0], axis=1) > TOL * scale
    if spread.any():  # knots disagree: name the first that differs from the handout
        i = fit.knots[np.argmax(wrong)]
        return "fail", "gravity.at", {"a": fit.stencil.knot_name(i), "g": fmt(fit.g[i]), "want": fmt(g_e)}
    g = gs[0]
    norm = np.linalg.norm(g)
    params = {"g": fmt(g), "want": fmt(g_e)}
    if norm < TOL * scale:
        return "fail", "gravity.missing", params
    if np.linalg.norm(g + g_e) < TOL * scale:
        return "fail", "gravity.up", params
    if abs(norm - scale) < TOL * scale:
        return "fail", "gravity.axis", params
    if abs(abs(g @ g_e) - norm * scale) < TOL * norm * scale:
        return "fail", f"gravity.size.{ratio_word(g @ g_e / scale, scale)}", params
    return "fail", "gravity.other", params


def damper_parts(fit, key, m_w, missing=()):
    """Per slot with a spring (the handout's, less those measured missing: those are the springs' items) the
    relative and axial c, and per knot the absolute c (per spring), in force units."""
    st = fit.stencil
    have = key.present(st)
    rel, ax = [], []
    for i in fit.knots:
        for s in np.flatnonzero(have[i]):
            if (i, s) in missing:
                continue
            rel.append((i, s, -fit.coef[i, s, 3] * m_w))
            ax.append(-fit.coef[i, s, 4] * m_w)
    deg = np.maximum(have.sum(axis=1), 1)
    absolute = -fit.absolute[fit.knots] * m_w / deg[fit.knots]
    return rel, np.array(ax), absolute


def judge_damper(fit, key, m_w, missing=()):
    rel, ax, absolute = damper_parts(fit, key, m_w, missing)
    c = key.c
    scale = c or 5.0
    cr = np.array([r[2] for r in rel])
    if not len(cr):
        return None
    small = lambda a: np.all(np.abs(a) < TOL * scale)  # noqa: E731
    if key.task < 6:
        if small(cr) and small(ax) and small(absolute):
            return None
        return "fail", "damper.not_yet", {"task": key.task}
    if small(cr) and small(ax) and small(absolute):
        return "fail", "damper.missing", {"c": fmt(c)}
    if small(cr) and small(ax):
        return "fail", "damper.absolute", {"c": fmt(c)}
    if small(cr) and small(absolute) and np.allclose(ax, c, rtol=TOL):
        return ("pass", "damper.axial_ok", {"c": fmt(c)}) if key.net else ("fail", "damper.axial", {"c": fmt(c)})
    if small(ax) and small(absolute) and np.allclose(cr, c, rtol=TOL):
        return "pass", "damper.ok", {"c": fmt(c)}
    if small(ax) and small(absolute) and np.ptp(cr) <= TOL * scale:
        if cr[0] < 0:
            return "fail", "damper.sign", {"c": fmt(c)}
        return "fail", f"damper.c.{ratio_word(cr[0], c)}", {"cm": fmt(cr[0]), "c": fmt(c)}
    off = [r for r in rel if abs(r[2] - c) > TOL * scale]
    if off and all(abs(r[2]) < TOL * scale for r in off):
        i, s, _ = off[0]
        st = fit.stencil
        return "fail", "damper.one_way", {"a": st.knot_name(i), "b": st.knot_name(st.partner[i, s])}
    return "fail", "damper.other", {"c": fmt(c)}


# ---- the mass and the constants ----------------------------------------------------------------------------


def summary(fit, key, m_w):
    """The median k/m, c/m, g along the handout's g, and rest/expected of a fit (None where absent)."""
    st = fit.stencil
    have = key.present(st)
    rests = key.rest_of(st)
    kd, kl, cr, cls_rest = [], [], [], {}
    for i in fit.knots:
        for s in np.flatnonzero(have[i]):
            kd.append(-fit.coef[i, s, 0])
            kl.append(fit.coef[i, s, 1])
            cr.append(-fit.coef[i, s, 3] - fit.coef[i, s, 4])
            if kd[-1]:
                cls_rest.setdefault(st.cls[s], []).append(kl[-1] / kd[-1] / rests[s])
    g_e = np.asarray(key.g, float)
    out = {"k": float(np.median(kd)) if kd else None, "c": float(np.median(cr)) if cr else None}
    out["c"] = out["c"] if key.task >= 6 else None
    out["g"] = float(np.median(fit.g[fit.knots] @ g_e) / (g_e @ g_e)) if key.task >= 5 else None
    out["rest"] = {c: float(np.median(v)) for c, v in cls_rest.items()}
    return out


def common_scale(fit, key, m_w):
    """The factor S by which every force term (springs, gravity, damper) is off alike, when a task has two or
    more and they agree (v += S·a·dt: one cause, in the update); else None."""
    s = summary(fit, key, 1.0)
    ratios = [s["k"] * m_w / key.k] if s["k"] is not None else []
    if key.task >= 5 and s["g"] is not None:
        ratios.append(s["g"])
    if key.task >= 6 and s["c"] is not None:
        ratios.append(s["c"] * m_w / key.c)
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
    for cls, r0 in s0["rest"].items():
        r1 = s1["rest"].get(cls)
        if r1 and r0:
            out[f"rest.{cls}"] = r1 / r0
    return out


def mass_verdict(ratios):
    """(status, key, params) for a = f/m, from how k, c and g followed m = 1 → 1.61."""
    for term in ("k", "c"):
        r = ratios.get(term)
        if r is not None and abs(r - M1 * M1) < TOL * M1 * M1:
            return "fail", "mass.times", {"m": fmt(M1)}
        if r is not None and abs(r - M1) < TOL * M1:
            return "fail", "mass.unused", {"m": fmt(M1)}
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


def rest_verdicts(fit0, fit1, key):
    """[(class, direction, measured rest, expected rest)] in the changed variant, for each spring class and
    direction whose rest length changed otherwise than h (or l0) did: a literal in one direction of a class
    (the class's median hides it), or sqrt(2 * h) in place of sqrt(2) * h, which equals it at h = 1 only."""
    changed = key.as_changed()
    r0, r1 = slot_rests(fit0, key), slot_rests(fit1, changed)
    out = []
    for slot, a in r0.items():
        b = r1.get(slot)
        if b is None or not a or abs(a - 1) > TOL:
            continue  # the rest length is wrong already as written: the springs' items say so
        if abs(b / a - 1) > TOL:
            want = REST_FACTOR[slot[0]] * changed.rest
            out.append((slot[0], slot[1], b * want, want))
    return out
