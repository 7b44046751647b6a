"""The explicit methods, all read from their registry records (methods.py), all one signature:
`step(model, state_in, state_out, h)`, a Taichi function of loops over the knots (state_in is not state_out).

Each stage first evaluates every knot's acceleration from the stage state into `a`, then moves knot i using only
its own entries: the two phases are separate loops, so no knot moves while another still reads it (no in-place
race). A one-stage method needs no buffer: one loop reads state_in and writes state_out. verlet has one stage,
preceded by its drift, and reuses the a that its previous step left (`prime` sets it after the host changes the
state). NumPy twins: reference.py.
"""

import taichi as ti

from . import methods, runtime


def needs_stage_state(method) -> bool:
    m = methods.get(method)
    return m.kind in (methods.VERLET, methods.RK)


def stored_slopes(method):
    """The RK stages whose slopes a later stage or the final sum reads after their own update (the rest are used
    at once): each gets a pair of fields, so midpoint stores none and rk4 three."""
    m = methods.get(method)
    if m.kind != methods.RK:
        return ()
    last = m.stages - 1
    used = set()
    for t, row in enumerate(m.a, start=1):  # row of stage t, computed in update(t - 1)
        used |= {j for j, c in enumerate(row) if c and j < t - 1}
    used |= {j for j, w in enumerate(m.b) if w and j < last}
    return tuple(sorted(used))


@ti.func
def one_stage(method: ti.template(), x, v, a, h):
    """The one-stage methods' step of one knot (or of lane vectors): v += h·a, then x += h·((1 - β)·v(t) +
    β·v(t + h))."""
    beta = ti.static(methods.get(method).beta)
    vn = v + h * a
    xn = x
    if ti.static(beta == 1.0):
        xn = x + h * vn
    elif ti.static(beta == 0.0):
        xn = x + h * v
    else:
        xn = x + h * ((1.0 - beta) * v + beta * vn)
    return xn, vn


@ti.data_oriented
class Explicit:
    """An explicit method's step, with the buffers its stages need (declared in the scene's FieldSet `fs`)."""

    def __init__(self, method, model, fs):
        m = methods.get(method)
        self.method, self.kind, self.stages = method, m.kind, m.stages
        self.a_rows, self.b = m.a, m.b
        dim, n, real = model.dim, model.n, runtime.real()
        self.a = fs.vector(dim, real, n)  # acceleration at the current stage state (verlet: kept between steps)
        if needs_stage_state(method):
            self.xs = fs.vector(dim, real, n)  # stage state: position
            self.vs = fs.vector(dim, real, n)  # stage state: velocity (verlet: the predicted velocity)
        if self.kind == methods.VERLET:
            self.va = fs.vector(dim, real, n)  # v + ½h·a: the half kick the step completes
        kept = stored_slopes(method)
        self.slot = tuple(kept.index(j) if j in kept else -1 for j in range(self.stages))  # stage -> its fields
        self.kx = [fs.vector(dim, real, n) for _ in kept]  # stored stage slopes of x
        self.kv = [fs.vector(dim, real, n) for _ in kept]  # ... and of v

    @ti.func
    def prime(self, model: ti.template(), s: ti.template()):
        """a at the state s (verlet's next step reuses it)."""
        for i in range(model.active):
            self.a[i] = model.accel(s.x, s.v, i)

    @ti.func
    def step(self, model: ti.template(), sin: ti.template(), sout: ti.template(), h):
        if ti.static(self.kind == methods.ONE_STAGE):
            for i in range(model.n):  # one loop: nothing reads what it writes
                x, v = sin.x[i], sin.v[i]
                if i < model.active:
                    xn, vn = one_stage(self.method, x, v, model.accel(sin.x, sin.v, i), h)
                    x, v = model.settle(i, x, xn, vn)
                sout.x[i], sout.v[i] = x, v
        elif ti.static(self.kind == methods.VERLET):
            self._verlet(model, sin, sout, h)
        else:
            self._rk(model, sin, sout, h)

    @ti.func
    def _verlet(self, model: ti.template(), sin: ti.template(), sout: ti.template(), h):
        for i in range(model.n):  # drift: x += h·v + ½h²·a; the predicted velocity; the half kick
            sout.x[i] = sin.x[i]
            if i < model.active:
                a = self.a[i]
                sout.x[i] = sin.x[i] + h * sin.v[i] + 0.5 * h * h * a
                self.vs[i] = sin.v[i] + h * a
                self.va[i] = sin.v[i] + 0.5 * h * a
        for i in range(model.active):  # a(t + h) at the new position and the predicted velocity
            self.a[i] = model.accel(sout.x, self.vs, i)
        for i in range(model.n):
            x, v = sout.x[i], sin.v[i]
            if i < model.active:
                x, v = model.settle(i, sin.x[i], x, self.va[i] + 0.5 * h * self.a[i])
            sout.x[i], sout.v[i] = x, v

    @ti.func
    def _rk(self, model: ti.template(), sin: ti.template(), sout: ti.template(), h):
        for s in ti.static(range(self.stages)):
            X, V = ti.static((sin.x, sin.v) if s == 0 else (self.xs, self.vs))
            for i in range(model.active):
                self.a[i] = model.accel(X, V, i)
            last = ti.static(s == self.stages - 1)
            for i in range(ti.static(model.n if last else model.active)):
                if i < model.active:
                    kx, kv = V[i], self.a[i]  # this stage's slopes, stored if a later stage reads them
                    if ti.static(self.slot[s] >= 0):
                        self.kx[self.slot[s]][i] = kx
                        self.kv[self.slot[s]][i] = kv
                    if ti.static(not last):
                        row = ti.static(self.a_rows[s])
                        self.xs[i] = sin.x[i] + h * self._sum(row, i, s, kx, self.kx)
                        self.vs[i] = sin.v[i] + h * self._sum(row, i, s, kv, self.kv)
                    else:
                        xn = sin.x[i] + h * self._sum(ti.static(self.b), i, s, kx, self.kx)
                        vn = sin.v[i] + h * self._sum(ti.static(self.b), i, s, kv, self.kv)
                        sout.x[i], sout.v[i] = model.settle(i, sin.x[i], xn, vn)
                else:
                    sout.x[i], sout.v[i] = sin.x[i], sin.v[i]

    @ti.func
    def _sum(self, coefs: ti.template(), i, s: ti.template(), now, stored: ti.template()):
        """Σ_j coefs[j]·k_j: k_s is the slope in hand (now); earlier ones come from the stored slope fields."""
        total = now * 0
        for j in ti.static(range(len(coefs))):
            if ti.static(coefs[j] != 0.0):
                if ti.static(j == s):
                    total += ti.static(coefs[j]) * now
                else:
                    total += ti.static(coefs[j]) * stored[ti.static(self.slot[j])][i]
        return total
