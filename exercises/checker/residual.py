"""Reading what the term fit leaves unexplained (measure.Fit.residual): when the forces are not sums of the task's
terms, no term item may name a cause, since the fit spreads whatever is left over the terms it has. Instead,
say what the residual shows:
- the forces depend on what ran before (the first fit probe's state, run again last, gives another frame):
  an accumulator such as acc is not reset;
- the forces come out in whole numbers: an integer field or accumulator;
- a knot feels a force from a knot it has no spring to: the fit with up to five extra partners explains it;
- the forces change when every knot is moved by one vector: a force of p1 + p0, or of a position, not of p1 − p0;
- only the knots at the chain's ends (the net's edges) are unexplained: an index past the end, a bound that lets
  a spring reach outside;
- otherwise, plainly, that the forces are not sums of the task's springs, dampers and gravity.

A correct file leaves about 1e-12 unexplained (rounding), a float32 accumulator about 1e-7; the mistakes above
leave 1e-4 or more. RESIDUAL lies between.
"""

import numpy as np

from .fit import columns, solve
from .probes import AGAIN, SHIFTED
from .texts import fmt

RESIDUAL = 1e-5
SEARCHED = 8  # knots, the least explained first, searched for extra partners (one found is enough to name)
LOOPED = 1e-4  # points moved inside the force loop leave 1e-6 to 1e-5 even at dt = 1e-6: below this, try that first


def _extra(x, v, i, j):
    """The spring and damper columns of one more partner j of knot i: (U=3, D) for one state."""
    d = x[i] - x[j]
    length = np.linalg.norm(d)
    e = d / length if length > 0 else np.zeros_like(d)
    return np.stack([d, e, v[i] - v[j]])


def partner(stencil, states, i, most=5):
    """The first of up to `most` knots (not among i's in the stencil) whose springs to knot i, added one at a
    time, each the one that explains most, explain i's forces; or None."""
    n = stencil.n
    near = 2 * stencil.shape[1] + 2 if len(stencil.shape) == 2 else n  # a net: index slips stay this close
    have = set(stencil.partner[i][stencil.partner[i] >= 0])
    cols = [columns(stencil, x, v)[i] for x, v, _ in states]  # (U, D) each
    b = np.concatenate([a[i] for _, _, a in states])
    found = []
    for _ in range(most):
        best, best_res = None, np.inf
        for j in range(max(0, i - near), min(n, i + near + 1)):
            if j == i or j in have or j in found:
                continue
            a_mat = _matrix(
                [np.concatenate([c, _extra(x, v, i, j)]) for c, (x, v, _) in zip(cols, states, strict=True)]
            )
            _, res = solve(a_mat, b)
            if res < best_res:
                best, best_res = j, res
        if best is None:
            return None
        found.append(best)
        cols = [np.concatenate([c, _extra(x, v, i, best)]) for c, (x, v, _) in zip(cols, states, strict=True)]
        if best_res < RESIDUAL:
            return found[0]
    return None


def _matrix(cols):
    a_mat = np.concatenate([c.T for c in cols])  # (P·D, U)
    return a_mat[:, np.abs(a_mat).sum(axis=0) > 0]


def unexplained(ctx, m):
    """None when the fit explains the forces; else (message key, params) for the one item that says why."""
    again = ctx.traj(AGAIN, "small-dt")
    first = ctx.traj("fit0", "small-dt")
    if again is not None and first is not None:
        scale = max(np.abs(first[1][1] - first[1][0]).max(), 1e-300)
        if np.abs(again[1][1] - first[1][1]).max() > RESIDUAL * scale:
            return "forces.memory", {}
        shifted = ctx.traj(SHIFTED, "small-dt")
        if shifted is not None:
            off = np.abs(shifted[1][1] - first[1][1]).max(axis=1)
            if off.max() > RESIDUAL * scale:  # at the ends alone: an index past the end reads what is not a knot
                st = m["fit0"].stencil
                where = {"a": st.knot_name(int(np.argmax(off)))}
                return _at_edges(st, np.flatnonzero(off > RESIDUAL * scale)) or ("forces.position", where)
    f0 = m["fit0"]
    order = f0.knots[np.argsort(-f0.residual[f0.knots])]  # the least explained knot first
    worst = int(order[0])
    if f0.residual[worst] <= RESIDUAL:
        return None
    st, states = f0.stencil, m["states0"]
    name = st.knot_name
    acc = np.stack([a[f0.knots] for _, _, a in states]) * m["tau0"] / m["dt_w"] if m["tau0"] == m["literal"] else None
    a = np.stack([s[2][f0.knots] for s in states]) if acc is None else acc
    if _whole(a):
        return "forces.whole", {"a": name(worst), "value": fmt(states[0][2][worst])}
    for i in [int(q) for q in order[:SEARCHED] if f0.residual[q] > RESIDUAL]:  # a knot with few extra partners
        j = partner(st, states, i)
        if j is not None:
            return "forces.partner", {"a": name(i), "b": name(j), "task": ctx.task}
    bad = [int(i) for i in f0.knots if f0.residual[i] > RESIDUAL]
    return _at_edges(st, bad) or ("forces.unexplained", {"a": name(worst), "res": f"{f0.residual[worst]:.2g}"})


WHOLE_BELOW = 1e5  # an acceleration below this shows a fraction (measured to about 1e-8); above, any is "whole"


def _whole(a):
    """True when the accelerations are whole numbers: every one of them that can show a fraction (most must),
    within 1e-4 of an integer, and not all zero. A few huge ones (a division by a small number) decide nothing."""
    small = np.abs(a) < WHOLE_BELOW
    if 2 * small.sum() < a.size or not np.abs(a[small]).max(initial=0) > 0:
        return False
    return bool(np.abs(a[small] - np.round(a[small])).max() < 1e-4)


def _at_edges(stencil, bad):
    """("forces.ends" | "forces.edges", params) when every knot in `bad` is one that a spring past the chain's end
    or the net's edge would reach out of (it has a slot with no partner) and some knots are not; else None."""
    edge = (stencil.partner < 0).any(axis=1)
    if len(bad) and edge[bad].all() and not edge.all():
        return ("forces.edges" if len(stencil.shape) == 2 else "forces.ends"), {"a": stencil.knot_name(int(bad[0]))}
    return None
