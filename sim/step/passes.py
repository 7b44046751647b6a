"""An explicit method's step as passes over the knots, written once for both layouts: per knot (integrators.py)
and on the lanes (lanes.py, an AVX register of knots a loop iteration).

The registry's record says which passes a step makes (methods.Method.passes): one for the one-stage methods,
drift then kick for verlet, one a stage for Runge–Kutta. Each pass reads what its neighbours wrote in the pass
before and writes elsewhere (RK stage states alternate between two copies), so no iteration reads what another
writes, and a pass can run over the knots in any order or in parallel. The last pass settles (pins, contact) into
the other copy of the state: a step goes from copy s to copy 1 - s.

A layout holds the fields (X, V: the two copies of the state; XS, VS: stage states; A, VA: verlet's kept
acceleration and half kick; KX, KV: stored RK slopes), each a handle that only the layout reads, and says how to
read and write them at a place (r, b): a knot (r = i, b = 0) or a block of lanes (row r, block b), as lists of
components (scalars, or lane vectors) that the term functions take:
- comps(F, r, b): F's components there;
- put(F, r, b, values): written where neighbours read them (the lanes: with the halo copies);
- keep(F, r, b, values): written for this place alone;
- accel_at(X, V, r, b): the acceleration at the state (X, V), zero where pinned (Model.accel);
- finish(s, r, b, x0, xn, vn): Model.settle of the step from x0 to (xn, vn), into copy `to(s)`.

A Runge-Kutta method of several stages settles in place (to(s) = s): its last pass reads its own place's state
and its neighbours' stage states, never their positions, so its step goes from copy 0 into copy 0, and a layout
compiles its passes once, not once for each copy: compile time, which a first frame waits for. A one-pass
method reads its neighbours' positions as it goes: it steps from copy s into copy 1 - s. So does verlet, whose
kick could settle in place too: its serial lanes ran slower so, and its two short passes compile quickly either
way (docs/testing.md, "Kept instead").
"""

import taichi as ti

from .. import methods
from ..frontend import data_oriented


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
    """The one-stage methods' step of one component (a scalar or a lane vector): v += h·a, then
    x += h·((1 - β)·v(t) + β·v(t + h))."""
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


@data_oriented
class Passes:
    """The passes of `method`'s step; a layout's class derives from it and calls fields() with its field maker."""

    def fields(self, method, make, copies=None):
        """The fields the method's passes use, each from make() (one field handle of the layout); copies: the
        state's two copies as ((x, v), (x, v)) where the layout has them already."""
        rec = methods.get(method)
        assert rec.explicit
        self.method, self.kind, self.stages = method, rec.kind, rec.stages
        self.passes = len(rec.passes)
        # RK of several stages: the step settles into the copy it came from (the module's docstring)
        self.in_place = self.kind == methods.RK and self.passes > 1
        self.rows = tuple(rec.a) + (tuple(rec.b),)  # RK: stage t's row of a, then the weights b
        (x0, v0), (x1, v1) = copies or ((make(), make()), (make(), make()))
        self.X, self.V = (x0, x1), (v0, v1)  # the state and its ping-pong twin
        if self.kind in (methods.RK, methods.VERLET):  # stage states, two that alternate (verlet and RK2: one)
            count = 2 if self.kind == methods.RK and self.stages > 2 else 1
            self.XS = [make() for _ in range(count)]
            self.VS = [make() for _ in range(count)]
        if self.kind == methods.VERLET:
            self.A = make()  # a at the state, kept between steps
            self.VA = make()  # v + ½h·a: the half kick the step completes
        kept = stored_slopes(method)
        self.slot = tuple(kept.index(j) if j in kept else -1 for j in range(self.stages))  # stage -> its fields
        self.KX = [make() for _ in kept]  # stored stage slopes of x
        self.KV = [make() for _ in kept]  # ... and of v

    def to(self, s):
        """The copy that a step from copy s settles into."""
        return s if self.in_place else 1 - s

    @ti.func
    def run_pass(self, p: ti.template(), s: ti.template(), r, b, h):
        """Pass p of a step from copy s, at place (r, b)."""
        if ti.static(self.kind == methods.ONE_STAGE):
            self._one_stage(s, r, b, h)
        elif ti.static(self.kind == methods.VERLET):
            if ti.static(p == 0):
                self._drift(s, r, b, h)
            else:
                self._kick(s, r, b, h)
        else:
            self._stage(p, s, r, b, h)

    @ti.func
    def prime_at(self, r, b):
        """verlet: the acceleration that its next step reuses, at copy 0 as it now is."""
        self.keep(self.A, r, b, self.accel_at(self.X[0], self.V[0], r, b))

    @ti.func
    def _one_stage(self, s: ti.template(), r, b, h):
        x, v = self.comps(self.X[s], r, b), self.comps(self.V[s], r, b)
        acc = self.accel_at(self.X[s], self.V[s], r, b)
        xn, vn = [x[a] for a in ti.static(range(len(x)))], [v[a] for a in ti.static(range(len(v)))]
        for a in ti.static(range(len(x))):
            xn[a], vn[a] = one_stage(self.method, x[a], v[a], acc[a], h)
        self.finish(s, r, b, x, xn, vn)

    @ti.func
    def _drift(self, s: ti.template(), r, b, h):
        """verlet, pass 0: x + h·v + ½h²·a into the stage state, the predicted velocity v + h·a, the half kick."""
        x, v, acc = self.comps(self.X[s], r, b), self.comps(self.V[s], r, b), self.comps(self.A, r, b)
        self.keep(self.VA, r, b, [v[a] + 0.5 * h * acc[a] for a in ti.static(range(len(x)))])
        xs = [x[a] + h * v[a] + 0.5 * h * h * acc[a] for a in ti.static(range(len(x)))]
        self.put(self.XS[0], r, b, xs)
        self.put(self.VS[0], r, b, [v[a] + h * acc[a] for a in ti.static(range(len(x)))])

    @ti.func
    def _kick(self, s: ti.template(), r, b, h):
        """verlet, pass 1: a(t + h) at the new position and the predicted velocity, kept for the next step."""
        acc = self.accel_at(self.XS[0], self.VS[0], r, b)
        self.keep(self.A, r, b, acc)
        x0, xn, va = self.comps(self.X[s], r, b), self.comps(self.XS[0], r, b), self.comps(self.VA, r, b)
        self.finish(s, r, b, x0, xn, [va[a] + 0.5 * h * acc[a] for a in ti.static(range(len(x0)))])

    @ti.func
    def _stage(self, t: ti.template(), s: ti.template(), r, b, h):
        """Stage t of an explicit RK step from copy s: its slopes (v and a at the stage state), then the next stage
        state y + h·Σ a_tj·k_j or, at the last stage, y + h·Σ b_j·k_j."""
        XT, VT = ti.static(self._stage_in(s, t))
        kx = self.comps(VT, r, b)
        kv = self.accel_at(XT, VT, r, b)
        if ti.static(self.slot[t] >= 0):
            self.keep(self.KX[self.slot[t]], r, b, kx)
            self.keep(self.KV[self.slot[t]], r, b, kv)
        x0, v0 = self.comps(self.X[s], r, b), self.comps(self.V[s], r, b)
        coefs = ti.static(self.rows[t])
        sx, sv = self._sum(coefs, t, r, b, kx, self.KX), self._sum(coefs, t, r, b, kv, self.KV)
        xn = [x0[a] + h * sx[a] for a in ti.static(range(len(x0)))]
        vn = [v0[a] + h * sv[a] for a in ti.static(range(len(x0)))]
        if ti.static(t == self.stages - 1):
            self.finish(s, r, b, x0, xn, vn)
        else:
            self.put(self.XS[t % 2], r, b, xn)
            self.put(self.VS[t % 2], r, b, vn)

    def _stage_in(self, s, t):
        """The state that stage t reads: copy s, or the stage state that stage t - 1 wrote."""
        return (self.X[s], self.V[s]) if t == 0 else (self.XS[(t - 1) % 2], self.VS[(t - 1) % 2])

    @ti.func
    def _sum(self, coefs: ti.template(), t: ti.template(), r, b, now, stored: ti.template()):
        """Σ_j coefs[j]·k_j, component by component: k_t is the slope in hand (now); earlier ones are stored."""
        total = [now[a] * 0 for a in ti.static(range(len(now)))]
        for j in ti.static(range(len(coefs))):
            if ti.static(coefs[j] != 0.0):
                if ti.static(j == t):
                    for a in ti.static(range(len(now))):
                        total[a] += ti.static(coefs[j]) * now[a]
                else:
                    k = self.comps(stored[ti.static(self.slot[j])], r, b)
                    for a in ti.static(range(len(now))):
                        total[a] += ti.static(coefs[j]) * k[a]
        return total
