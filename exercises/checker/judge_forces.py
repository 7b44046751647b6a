"""Judging each measured physics term on its own: the springs of each class, gravity and the damper (the mass
and the constants: judge_constants.py). Each function returns (status, message key, parameters); a term is
judged only from its own coefficients, so a wrong damper never fails the springs."""

import numpy as np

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
    lacking = {i for i, _ in missing}
    if not key.net and lacking == ends:
        return "spring.ends", {}
    if not key.net and lacking <= ends:  # one end only: say which, and that the other one is right
        (i,) = lacking
        return "spring.end", {"a": st.knot_name(i), "b": st.knot_name(st.partner[i][st.partner[i] >= 0][0]),
                              "other": st.knot_name(st.n - 1 - i)}  # fmt: skip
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
        slots = [(i, s) for i in fit.knots for s in np.flatnonzero(key.present(st)[i]) if st.cls[s] == cls]
        right = [q for q in slots if q not in law]  # the slots of this class where k is the handout's
        same = np.ptp(ks) <= TOL * key.k and len(items) == len(law) and not right
        word = ratio_word(values["k"], key.k)
        if word == "negative" and not right:  # with springs alone, −a in the force or in v += a·dt read the same
            return ("spring.sign" if key.task >= 5 else "spring.sign_or_update"), where
        params = {**where, "k": fmt(values["k"]), "want": fmt(key.k)}
        rests = key.rest_of(st)
        if not _close(values["rest"], rests[s], rests[s]):  # the rest length is off too: say both, name neither
            rest = values["rest"] if abs(values["rest"]) > TOL * rests[s] else 0.0
            return "spring.k_rest", {**params, "rest": fmt(rest), "l0": fmt(rests[s])}
        degree = key.present(st).sum(axis=1)
        off_at = {int(degree[i]) for i, _ in law}
        if right and {int(degree[i]) for i, _ in right} == {1} and len(off_at) == 1 and off_at != {1}:
            # right at the knots with one spring, off at every knot with more: the springs' sum is the mistake
            (j, _), n = right[0], int(degree[i])
            return "spring.k.by_degree", {**params, "n": n, "one": st.knot_name(j)}
        return (f"spring.k.{word}" if same else "spring.k_at"), params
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
    """The median k/m, c/m and g along the handout's g of a fit (None where absent)."""
    have = key.present(fit.stencil)
    kd, cr = [], []
    for i in fit.knots:
        for s in np.flatnonzero(have[i]):
            kd.append(-fit.coef[i, s, 0])
            cr.append(-fit.coef[i, s, 3] - fit.coef[i, s, 4])
    g_e = np.asarray(key.g, float)
    out = {"k": float(np.median(kd)) if kd else None, "c": float(np.median(cr)) if cr else None}
    out["c"] = out["c"] if key.task >= 6 else None
    out["g"] = float(np.median(fit.g[fit.knots] @ g_e) / (g_e @ g_e)) if key.task >= 5 else None
    return out
