"""The shrink's situations: the simplest states of a task, from the rest state up, each one frame, in order of
simplicity (shrink.py runs them in the check's own child and reports the first where the file differs).

- rest:   every knot where its springs are at their rest length, nothing moving, nothing fixed;
- moved:  one knot moved by a tenth of the spacing along one axis (+ and −), so that its springs stretch or
          compress; a chain's end first (one spring), then the others;
- moving: one knot moving along one axis, everything else still (one relative velocity);
- drift:  every knot moving together (no relative velocity);
- pinned: one knot moved and fixed (1) or held by the mouse (2);
- frames: a moved knot, several frames (what one frame leaves behind for the next);
- again:  the rest state once more, last: a file that keeps something from one call to the next shows.
"""

from dataclasses import dataclass, field

import numpy as np

from sim.setup.settings import STAR

from .job import Probe

SHIFT = 0.1  # a moved knot: this fraction of the spacing
SPEED = {"chain": 30.0, "net": 0.5}  # a moving knot's speed
FRAMES = 3  # the "frames" level


@dataclass
class Situation:
    level: str  # rest | moved | moving | drift | pinned | frames | again
    probe: Probe
    mover: int = -1  # the knot moved, moving or fixed (-1: none, or every knot)
    axis: int = -1
    sign: int = 1
    amount: float = 0.0  # how far moved, or how fast
    pin: int = 0  # the mover's pin value
    params: dict = field(default_factory=dict)


def base_state(key, st):
    """(x, movers): the knots at rest with every spring at its rest length, in the handout's plane and axes, and
    the knots worth moving (ends and corners first: the fewest springs)."""
    n = st.n
    if key.net:
        ni, nj = st.shape
        i, j = np.divmod(np.arange(n), nj)
        x = np.stack([(j - (nj - 1) / 2) * key.rest, np.zeros(n), (i - (ni - 1) / 2) * key.rest], axis=1)
        movers = [0, nj // 2, (ni // 2) * nj + nj // 2, n - 1]
        return x, movers
    if key.task == 3:  # p0 and p1 only, p1 straight above p0 as in the handout; the other points take no part
        x = np.array(STAR, float)
        x[0], x[1] = (0.0, 0.0), (0.0, key.rest)
        return x, [1, 0]
    x = np.stack([(np.arange(n) - (n - 1) / 2) * key.rest, np.zeros(n)], axis=1)
    return x, [n - 1, 0, *range(n - 2, 0, -1)]


def ladder(key, st, written_dt):
    """Every situation of one variant, simplest first. written_dt: False in the measuring variants (dt tiny:
    positions do not move, and only the forces are compared), where the multi-frame level is left out."""
    x, movers = base_state(key, st)
    n, dim = x.shape
    zero, free = np.zeros_like(x), np.zeros(n, int)
    if key.task == 3:
        free[0] = 1  # p0 fixed, as the handout has it
    kind = "net" if key.net else "chain"
    shift, speed = SHIFT * key.rest, SPEED[kind]
    out = [Situation("rest", Probe("rest", x, zero, free, 1))]
    for j in movers:
        for axis in range(dim):
            for sign in (1, -1):
                xs = x.copy()
                xs[j, axis] += sign * shift
                out.append(Situation("moved", Probe("moved", xs, zero, free, 1), j, axis, sign, shift))
    for j in movers:
        for axis in range(dim):
            for sign in (1, -1):
                vs = zero.copy()
                vs[j, axis] = sign * speed
                out.append(Situation("moving", Probe("moving", x, vs, free, 1), j, axis, sign, speed))
    if key.task != 3:  # task 3 moves p1 alone: every knot moving together is p1 moving
        out.append(Situation("drift", Probe("drift", x, np.broadcast_to(np.eye(dim)[0] * speed, x.shape).copy(),
                                            free, 1), -1, 0, 1, speed))  # fmt: skip
    for j in movers[:2]:
        for pin in (1, 2):
            xs, fixed = x.copy(), free.copy()
            xs[j, 0] += shift
            fixed[j] = pin
            out.append(Situation("pinned", Probe("pinned", xs, zero, fixed, 1), j, 0, 1, shift, pin))
    if written_dt:
        for j in movers[:2]:
            xs = x.copy()
            xs[j, 0] += shift
            out.append(Situation("frames", Probe("frames", xs, zero, free, FRAMES), j, 0, 1, shift))
    out.append(Situation("again", Probe("again", x, zero, free, 1)))  # the rest state once more: memory shows
    return out
