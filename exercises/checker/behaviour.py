"""The verdict by behaviour: what the submission's update() did in each situation the checker put it in, beside
what the answer key does there (sim/twins/reference.py's SpringModel with the handout's springs).

The situations are the app's: random states, knots fixed (1) and held by the mouse (2) anywhere, one frame and
several, every constant changed (k, c, m, l0 or h, g, dt) all together and one at a time, a net of another,
non-square size. A submission
behaves when one accepted method (and, on the net, one accepted damper) reproduces every situation.

Tolerance: each situation is compared by how far the state moved, |x_f − x_key,f| / max_f |x_key,f − x0| (and
the same for v). Rounding in f64 leaves about 1e-15 of that; a float32 accumulator (an accepted alternative,
ε = 6e-8 a frame) about 1e-7 over the few frames of a situation; the smallest mistake the probes meet moves a
term by 1e-3 or more. TOL = 1e-6 lies between them.
"""

import math
from dataclasses import dataclass

import numpy as np

from sim.methods import REGISTRY
from sim.twins.reference import SpringModel

from .answer_key import DT0, LONGER, RESIZED, key_for, springs_of
from .probes import ALONE
from .texts import fmt_dt

TOL = 1e-6
ACCEPTED = {  # the methods the update item passes (with the registry's note); anything else fails it
    "default": {m.name for m in REGISTRY if m.explicit},
    7: {m.name for m in REGISTRY if m.explicit and m.task7},
}
# the situations judged, per variant: which of its probes, and how a message names them
SITUATIONS = {
    "written": ("random", "random2", "edge", "low", "held0", "held1", "close", "handout", "star", "net"),
    "changed": None,  # every fit probe
    "resized": None,
}


@dataclass
class Mismatch:
    """Where the submission first leaves the answer key: the situation, the frame, the knot, what differs."""

    situation: str  # a message key: behaviour.where.<...>
    params: dict
    frame: int
    knot: str
    quantity: str  # "position" | "velocity"
    want: np.ndarray
    got: np.ndarray
    method: str = ""  # the accepted method and damper it comes closest to: the shrink's answer key
    damper: str = "relative"


def situations(ctx, key):
    """[(variant, probe, key constants, stencil)] of every probe that this submission ran and the judge reads."""
    out = []
    for variant in ctx.variants:
        alone = variant.name.startswith(ALONE)
        if variant.name not in SITUATIONS and not alone:
            continue
        names = SITUATIONS.get(variant.name)
        applied = set(ctx.run.module.get("variants", {}).get(variant.name, {}).get("applied", []))
        if not set(variant.overrides) <= applied:
            continue  # a missing constant: the constants item says which (a file without NI, NJ is not resized)
        k, shape = key, None
        if variant.name == "changed":
            k = key.as_changed()
        elif variant.name == "resized":
            shape = RESIZED
        elif variant.name == f"{ALONE}position":
            shape = LONGER
        elif alone:
            _, k = key.alone(variant.name.removeprefix(ALONE))
        st = key.stencil(shape)
        for p in variant.probes:
            if names is None or p.name in names:
                out.append((variant, p, k, st))
    return out


def model_of(k, st, damper):
    """The answer key's SpringModel with constants k on stencil st."""
    return SpringModel(springs_of(k, st, k.rest), k.k, k.c, k.m, k.g, damper)


def _describe(variant, k):
    if variant.name == "changed":
        return "behaviour.where.changed", {
            "values": ", ".join(
                f"{n} = {_short(getattr(k, 'rest' if n in ('l0', 'h') else n))}" for n in k.names if n != "dt"
            ),
            "dt": f"{DT0:g}",
        }
    if variant.name == "resized":
        return "behaviour.where.resized", {"ni": RESIZED[0], "nj": RESIZED[1]}
    if variant.name == f"{ALONE}position":
        return "behaviour.where.longer", {"n": LONGER}
    if variant.name.startswith(ALONE):
        ((name, value),) = variant.overrides.items()
        return "behaviour.where.alone", {"name": name, "value": fmt_dt(value) if name == "dt" else _short(value)}
    return "", {}


def _short(value):
    if isinstance(value, tuple):
        return "(" + ", ".join(f"{float(c):.6g}" for c in value) + ")"
    return f"{float(value):.6g}"


def _probe_where(p):
    if p.name == "close":
        return "behaviour.where.close", {}
    if p.name.startswith("held"):
        return "behaviour.where.held", {"frames": p.frames}
    if p.name.startswith("random"):
        return "behaviour.where.random", {}
    if p.name in ("edge", "low"):
        return f"behaviour.where.{p.name}", {}
    return "behaviour.where.start", {"frames": p.frames}


def _compare(model, method, group, dt, moving=None):
    """[(relative error, frame, knot index, quantity, want, got)] of each (probe, x, v) in `group` (as many frames
    each, one model): the submission's frames against the key's, whose steps run on the group's states at once
    (each state the same bits as alone). Pinned knots, and those not in `moving` (task 3 moves p1 only), keep
    their state as it was."""
    pinned = np.array([p.fixed.astype(bool) for p, _, _ in group])
    if moving is not None:
        pinned = pinned | ~np.isin(np.arange(pinned.shape[1]), moving)
    x0, v0 = np.array([p.x0 for p, _, _ in group]), np.array([p.v0 for p, _, _ in group])
    xr, vr = x0, v0
    keys_x, keys_v = [], []
    for _ in range(len(group[0][1]) - 1):
        xr, vr = model.step(method, xr, vr, dt, pinned)
        keys_x.append(xr)
        keys_v.append(vr)
    shape = (len(keys_x), *x0.shape)
    kx, kv = np.array(keys_x).reshape(shape), np.array(keys_v).reshape(shape)  # (frames, probe, knot, D)
    kx[:, pinned], kv[:, pinned] = x0[pinned], v0[pinned]
    return [_worst(kx[:, n], kv[:, n], x, v, p) for n, (p, x, v) in enumerate(group)]


def _worst(kx, kv, x, v, p):
    worst = (0.0, 0, 0, "position", None, None)
    for quantity, key_states, got, start in (("position", kx, x[1:], p.x0), ("velocity", kv, v[1:], p.v0)):
        moved = np.abs(key_states - start).max() if key_states.size else 0.0
        scale = moved + 1e-12 * max(np.abs(start).max(), 1.0)
        diff = np.abs(got - key_states).max(axis=2)  # (frames, knots)
        if not np.isfinite(got).all():
            bad = ~np.isfinite(got).all(axis=2)
            f, i = np.argwhere(bad)[0]
            return (math.inf, int(f) + 1, int(i), quantity, key_states[f, i], got[f, i])
        f, i = np.unravel_index(int(np.argmax(diff)), diff.shape)
        err = diff[f, i] / scale
        if err > worst[0]:
            worst = (float(err), int(f) + 1, int(i), quantity, key_states[f, i], got[f, i])
    return worst


def judge(ctx, dampers=None):
    """(the accepted method that reproduces every situation, None) or (None, the Mismatch of the method that
    comes closest); (None, None) when the submission ran no situation (the probe items say why)."""
    key = key_for(ctx.task)
    cases = []
    for variant, p, k, st in situations(ctx, key):
        traj = ctx.traj(p.name, variant.name)
        if traj is None or ctx.error(p.name, variant.name):
            continue
        cases.append((variant, p, k, st, traj))
    if not cases:
        return None, None
    dampers = dampers or (("relative", "axial") if key.net else ("relative",))
    # the cases of one variant with as many frames share a model and are stepped together: a group
    groups = {}
    for n, (variant, _, _, _, (x, _)) in enumerate(cases):
        groups.setdefault((variant.name, len(x)), []).append(n)
    group_of = {n: g for g, members in groups.items() for n in members}
    moving = [1] if key.task == 3 else None
    # the closest method reproduces the most situations (then: the smallest worst error), so that the mismatch
    # shown is where the file parts from the method it follows, not a situation of a method it never followed
    best = None  # ((situations missed, worst error), the worst case, method)
    accepted = ACCEPTED.get(ctx.task, ACCEPTED["default"])
    models = {}  # (group, damper) -> its answer-key model: the same for every method
    for method in [m.name for m in REGISTRY if m.name in accepted]:  # the registry's order: a stable answer
        for damper in dampers:
            worst, missed, errs = None, 0, {}
            for n, (variant, p, k, st, _) in enumerate(cases):
                g = group_of[n]
                if n not in errs:  # the whole group's errors, from one batch of key steps
                    if (g, damper) not in models:
                        models[g, damper] = model_of(k, st, damper)
                    members = groups[g]
                    group = [(cases[q][1], *cases[q][4]) for q in members]
                    errs.update(zip(members, _compare(models[g, damper], method, group, k.dt, moving), strict=True))
                err = errs[n]
                missed += err[0] > TOL
                if worst is None or err[0] > worst[0][0]:
                    worst = (err, variant, p, k, st)
                if best is not None and (missed, worst[0][0]) >= best[0]:
                    break  # already no closer than the best candidate so far
            if best is None or (missed, worst[0][0]) < best[0]:
                best = ((missed, worst[0][0]), worst, method, damper)
            if missed == 0:
                return method, None
    (_, f, i, quantity, want, got), variant, p, k, st = best[1]
    situation, params = where_of(variant, p, key)
    miss = Mismatch(situation, params, f, st.knot_name(i), quantity, np.asarray(want), np.asarray(got))
    miss.method, miss.damper = best[2], best[3]
    return None, miss


def where_of(variant, p, key):
    """(message key, params) naming the situation of probe p of `variant` (key: the task's answer key)."""
    situation, params = _describe(variant, key.as_changed())
    where, more = _probe_where(p)
    return situation or where, {**more, **params}
