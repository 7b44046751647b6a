"""How one situation's response differs from the answer key's (the relative error of each knot and frame, the
first situation that differs) and what that difference follows, read from the other situations of its round:
none, twice, half, opposite, another direction; "it matches while the spring is stretched", "… along +y"."""

import numpy as np

from .behaviour import TOL

FLOOR = 1e-3  # a difference smaller than a stretch of this fraction of the rest length moves nothing worth saying
SAME = 1e-3  # relative: two responses read as equal, or as a plain ratio, within this
RATIOS = ((2.0, "twice"), (0.5, "half"), (-1.0, "opposite"), (0.0, "none"), (1.0, "slightly"))


def errors(k, sit, key_run, got, measuring):
    """(frames, knots) relative errors of the file's trajectory against the key's, and which quantity shows it
    (a knot that is not finite on either side errs infinitely)."""
    with np.errstate(invalid="ignore", over="ignore"):
        ev, ex = relative(k, sit, key_run, got, measuring)
    return np.nan_to_num(ev, nan=np.inf), np.nan_to_num(ex, nan=np.inf)


def relative(k, sit, key_run, got, measuring):
    (kx, kv), (fx, fv) = key_run, got
    x0, v0 = sit.probe.x0, sit.probe.v0
    floor = FLOOR * k.k * k.rest / k.m * k.dt  # the Δv of a spring stretched by FLOOR of its rest length
    scale_v = max(np.abs(kv[1:] - v0).max(), floor)
    ev = np.abs(fv[1:] - kv[1:]).max(axis=2) / scale_v
    if measuring:  # dt tiny: positions move by rounding only
        return ev, np.zeros_like(ev)
    scale_x = max(np.abs(kx[1:] - x0).max(), floor * k.dt)
    return ev, np.abs(fx[1:] - kx[1:]).max(axis=2) / scale_x


def first(k, sits, keys, gots, measuring):
    """The index of the first situation that differs, its (frame, knot) and quantity; or None."""
    for n, (s, kr, got) in enumerate(zip(sits, keys, gots, strict=True)):
        if got is None:
            continue
        if not (np.isfinite(got[0]).all() and np.isfinite(got[1]).all()):
            bad = ~(np.isfinite(got[0]).all(axis=2) & np.isfinite(got[1]).all(axis=2))[1:]
            f, i = np.argwhere(bad)[0]
            return n, int(f), int(i), "position"
        ev, ex = errors(k, s, kr, got, measuring)
        err = np.maximum(ev, ex)
        if err.max() > TOL:
            f, i = np.unravel_index(int(np.argmax(err)), err.shape)
            return n, int(f), int(i), "acceleration" if ev[f, i] >= ex[f, i] else "position"
    return None


def response(run, sit, knot, frame, quantity, dt):
    """What situation `sit` does at `knot`: Δv/dt over the frame, or the displacement after it."""
    x, v = run
    if quantity == "acceleration":
        return (v[frame] - v[frame - 1])[knot] / dt
    return (x[frame] - sit.probe.x0)[knot]


def ratio_of(df, dk):
    """('none' | 'twice' | 'half' | 'opposite' | 'other' | 'direction' | 'should_not', ratio): how the file's
    change df reads against the key's dk."""
    nk = np.linalg.norm(dk)
    if nk == 0 or nk < 1e-9 * max(np.linalg.norm(df), 1e-300):
        return "should_not", 0.0
    r = float(df @ dk / (nk * nk))
    if np.linalg.norm(df - r * dk) > SAME * nk:
        return "direction", r
    for target, word in RATIOS:
        if abs(r - target) <= SAME * max(abs(target), 1.0):
            return word, r
    return "other", r


def same_at(k, sit, kr, got, knot, measuring):
    if got is None:
        return False
    ev, ex = errors(k, sit, kr, got, measuring)
    return float(np.maximum(ev, ex)[:, knot].max()) <= TOL


def why(k, sits, keys, gots, n, frame, knot, quantity, measuring, spring):
    """(message key, params): what the difference at situation n follows, from the other situations of the
    round (they share the base: the rest state, situation 0, which matched)."""
    s = sits[n]
    if s.level in ("rest", "again"):
        return "shrunk.why.rest", {}
    if s.level == "pinned":
        return "shrunk.why.pinned", {"pin": s.pin}
    if s.level == "frames":
        return "shrunk.why.frames", {"f": frame}
    args = (knot, frame, quantity, k.dt)
    dk = response(keys[n], s, *args) - response(keys[0], sits[0], *args)
    df = response(gots[n], s, *args) - response(gots[0], sits[0], *args)
    word, r = ratio_of(df, dk)
    params = {"ratio": f"{r:.3g}"}
    if s.level == "drift":
        return "shrunk.why.drift", params
    cause = f"shrunk.why.{word}"
    # what else holds: the same knot moved the other way, or along another axis
    other = [q for q, t in enumerate(sits) if t.level == s.level and t.mover == s.mover and t.axis == s.axis
             and t.sign != s.sign]  # fmt: skip
    if other and same_at(k, sits[other[0]], keys[other[0]], gots[other[0]], knot, measuring):
        o = sits[other[0]].probe.x0
        if spring is not None and (np.linalg.norm(o[knot] - o[spring[0]]) - spring[1]) * (spring[2] - spring[1]) < 0:
            params["state"] = "compressed" if spring[2] > spring[1] else "stretched"  # where it matches
            return cause, {**params, "but": "spring"}
        return cause, {**params, "but": "sign"}
    axes = [q for q, t in enumerate(sits) if t.level == s.level and t.mover == s.mover and t.axis != s.axis]
    fine = [sits[q].axis for q in axes if same_at(k, sits[q], keys[q], gots[q], knot, measuring)]
    if fine:
        return cause, {**params, "but": "axis", "other_axis": fine[0]}
    return cause, params


def spring_at(k, st, sit, knot):
    """(partner, rest, length) when the situation changed exactly one spring at `knot`: the mover's."""
    j = sit.mover
    if sit.level not in ("moved", "pinned", "frames") or j < 0 or j == knot:
        return None
    slots = np.flatnonzero(st.partner[knot] == j)
    have = k.present(st)
    if len(slots) != 1 or not have[knot, slots[0]]:
        return None
    rest = k.rest_of(st)[slots[0]]
    return j, float(rest), float(np.linalg.norm(sit.probe.x0[knot] - sit.probe.x0[j]))
