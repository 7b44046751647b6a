"""The shrunk counterexample: when a file differs from the answer key, the simplest situation where it still
differs, found in the check's own child (job.Ask: a module loaded already runs new states without a compile).

The variants are tried from the handout's constants outwards: dt tiny (only the forces count), the handout's dt
(the update too), one constant changed at a time, the net of another size, every constant changed. In each,
situations.py's ladder runs in one round, simplest first; the first situation that differs is the
counterexample, and the others of that round say what its difference follows (sensitivity): the knot that
moved, the axis, stretched against compressed, a velocity of its own against a relative one.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from sim import build
from sim.methods import REGISTRY
from sim.twins.reference import SpringModel

from . import differs
from .answer_key import DT0, LONGER, RESIZED, key_for, springs_of
from .behaviour import ACCEPTED, TOL, model_of
from .job import Probe
from .situations import Situation, ladder


@dataclass
class Counter:
    """The smallest situation found, and what differs there."""

    variant: str  # small-dt | written | alone.<name> (alone.position: a longer chain) | resized | changed
    key: object  # the answer key's constants there
    stencil: object
    sit: object  # situations.Situation
    knot: int
    frame: int  # 1-based
    quantity: str  # acceleration | position
    want: np.ndarray
    got: np.ndarray
    why: tuple  # (message key, params)
    spring: tuple | None  # (partner, rest, length) of the one spring that the move changed at `knot`
    measuring: bool  # dt tiny: the forces alone
    fit_holds: bool = True  # the term fit predicts the file in every situation of the measuring round


def _variants(ctx, key):
    """(name, overrides, Key, shape, measuring) in the order tried: the handout's constants first."""
    applied = set(ctx.run.module.get("variants", {}).get("changed", {}).get("applied", []))
    out = [("small-dt", {"dt": DT0}, dataclasses.replace(key, dt=DT0), None, True), ("written", {}, key, None, False)]
    for name in key.names:
        if name in applied:
            overrides, k = key.alone(name)
            out.append((f"alone.{name}", overrides, k, None, False))
    sized = set(ctx.run.module.get("variants", {}).get("resized", {}).get("applied", []))
    if key.net and {"NI", "NJ"} <= sized:
        out.append(("resized", {"NI": RESIZED[0], "NJ": RESIZED[1]}, key, RESIZED, False))
    longer = set(ctx.run.module.get("variants", {}).get("alone.position", {}).get("applied", []))
    if not key.net and "position" in longer:
        out.append(("alone.position", key.alone("position")[0], key, LONGER, False))
    if applied:
        out.append(("changed", key.changed(), key.as_changed(), None, True))
    return out


def _key_runs(model, method, k, sits, moving):
    """The answer key's (x, v) trajectory of each situation, stepped in batches of equal frames."""
    out = [None] * len(sits)
    by_frames = {}
    for n, s in enumerate(sits):
        by_frames.setdefault(s.probe.frames, []).append(n)
    for frames, members in by_frames.items():
        x = np.array([sits[n].probe.x0 for n in members])
        v = np.array([sits[n].probe.v0 for n in members])
        pinned = np.array([sits[n].probe.fixed != 0 for n in members])
        if moving is not None:
            pinned |= ~np.isin(np.arange(pinned.shape[1]), moving)
        xs, vs = [x], [v]
        for _ in range(frames):
            x, v = model.step(method, x, v, k.dt, pinned)
            x, v = np.array(x), np.array(v)
            x[pinned], v[pinned] = xs[0][pinned], vs[0][pinned]
            xs.append(x)
            vs.append(v)
        for q, n in enumerate(members):
            out[n] = (np.array([a[q] for a in xs]), np.array([a[q] for a in vs]))
    return out


def _fit_holds(fit, k, sits, gots):
    """Does the term fit predict the file's Δv/dt at every knot of every situation of a measuring round?"""
    if fit is None:
        return True
    scale = max(k.k * k.rest / k.m, np.linalg.norm(k.g), 1.0)
    for s, got in zip(sits, gots, strict=True):
        if got is None or s.probe.frames != 1:
            continue
        a = (got[1][1] - s.probe.v0) / k.dt
        predicted = fit.accel(s.probe.x0, s.probe.v0)
        live = fit.knots[(s.probe.fixed[fit.knots] == 0)]
        if len(live) and np.abs(a[live] - predicted[live]).max() > differs.SAME * scale:
            return False
    return True


def _candidates(ctx, key, method, damper):
    """The accepted (method, damper) pairs: the handout's method, then the behaviour item's closest, then the
    rest. The shrink keeps the one whose first difference comes in the latest variant (the earlier on a tie), so
    that a file right in one method at the tiny dt is not shown another method's difference there, and a file
    that follows no method is shown the handout's answer."""
    dampers = ("relative", "axial") if key.net else ("relative",)
    accepted = ACCEPTED.get(ctx.task, ACCEPTED["default"])
    pairs = [(m.name, d) for m in REGISTRY if m.name in accepted for d in dampers]
    first = [(build(str(ctx.task)).integrator, "relative"), (method, damper)]  # the handout's own method first
    first = [q for n, q in enumerate(first) if q in pairs and q not in first[:n]]
    return first + [q for q in pairs if q not in first]


def shrink(ctx, ask, method, damper, fit=None):
    """The Counter of the simplest situation where the file differs from the answer key (run with the accepted
    method and damper that it follows furthest), or None: it differs in none of them, or the child is gone."""
    key = key_for(ctx.task)
    moving = [1] if key.task == 3 else None
    holds = True  # the small-dt round (the first) says whether the term fit's reading holds
    left = _candidates(ctx, key, method, damper)
    best = None  # (position of the first difference, Counter's parts)
    for rank, (name, overrides, k, shape, measuring) in enumerate(_variants(ctx, key)):
        st = key.stencil(shape)
        sits = ladder(k, st, not measuring)
        sits[-1:-1] = _first_state(ctx, name, st)  # before "again", which stays last
        gots = ask(overrides, [s.probe for s in sits])
        if gots is None:
            return None
        if name == "small-dt":
            holds = _fit_holds(fit, k, sits, gots)
        models, still = {}, []
        for cand in left:
            if cand[1] not in models:
                models[cand[1]] = model_of(k, st, cand[1])
            keys = _key_runs(models[cand[1]], cand[0], k, sits, moving)
            found = differs.first(k, sits, keys, gots, measuring)
            if found is None:
                still.append(cand)
            elif best is None or rank > best[0]:  # a later variant; in the same one, the closest method first
                best = (rank, (name, k, st, sits, keys, gots, measuring, found, cand))
        left = still
        if not left:  # every candidate has differed: the latest first difference is the counterexample
            break
    if best is None or left:  # one method reproduces every situation: the shrink has nothing simpler to show
        return None
    name, k, st, sits, keys, gots, measuring, (n, f, i, quantity), (method, damper) = best[1]
    frame = f + 1
    s = sits[n]
    if quantity == "position":  # shown as the positions after the frame
        want, got = keys[n][0][frame][i], gots[n][0][frame][i]
    else:
        want, got = (differs.response(run, s, i, frame, quantity, k.dt) for run in (keys[n], gots[n]))
    spring = differs.spring_at(k, st, s, i)
    why = differs.why(k, sits, keys, gots, n, frame, i, quantity, measuring, spring)
    if _remembers(k, sits, gots, measuring):
        why = ("shrunk.why.memory", {})
    elif _rest_at_first(k, st, sits, gots, measuring, method, damper, moving):
        why = ("shrunk.why.first_call", {})
    return Counter(name, k, st, s, i, frame, quantity, want, got, why, spring, measuring, holds)


def _first_state(ctx, name, st):
    """[the situation of the state that this variant's module was first called with, at rest], or []: a file
    that measures its springs on its first call takes that state for the rest state (the window's reload)."""
    first = next((v.probes[0] for v in ctx.variants if v.name == name and v.probes), None)
    if first is None or len(first.x0) != st.n:
        return []
    zero = np.zeros_like(first.x0)
    return [Situation("first", Probe("first", first.x0, zero, np.zeros(st.n, int), 1))]


def _rest_at_first(k, st, sits, gots, measuring, method, damper, moving):
    """True when the file does, in every situation of the round, what the answer key does with each spring's
    rest length taken from the state that the module was first called with: it measured them on that call."""
    n = next((q for q, s in enumerate(sits) if s.level == "first"), None)
    if n is None:
        return False
    first = sits[n].probe.x0
    springs = springs_of(k, st, k.rest).astype(float)
    a, b = springs[:, 0].astype(int), springs[:, 1].astype(int)
    springs[:, 2] = np.linalg.norm(first[a] - first[b], axis=1)
    if np.allclose(springs[:, 2], springs_of(k, st, k.rest)[:, 2]):
        return False  # that state was at rest: nothing to tell apart
    model = SpringModel(springs, k.k, k.c, k.m, k.g, damper)
    keys = _key_runs(model, method, k, sits, moving)
    return differs.first(k, sits, keys, gots, measuring) is None


def _remembers(k, sits, gots, measuring):
    """True when the round's last situation, the rest state again, came out otherwise than its first: the file
    keeps something from one call to the next."""
    if sits[-1].level != "again" or gots[0] is None or gots[-1] is None:
        return False
    ev, ex = differs.errors(k, sits[0], gots[0], gots[-1], measuring)
    return float(np.maximum(ev, ex).max()) > TOL


def picture(c):
    """The counterexample as data for a drawing: the knots, the springs, the knot that differs and the one that
    moved, and the answer key's and the file's value there."""
    springs = springs_of(c.key, c.stencil)
    return {
        "x": np.round(c.sit.probe.x0, 6).tolist(),
        "v": np.round(c.sit.probe.v0, 6).tolist(),
        "fixed": c.sit.probe.fixed.astype(int).tolist(),
        "edges": springs[:, :2].astype(int).tolist(),
        "knot": c.knot,
        "mover": c.sit.mover,
        "quantity": c.quantity,
        "want": np.asarray(c.want, float).tolist(),
        "got": np.asarray(c.got, float).tolist(),
    }
