"""The explicit methods per knot: the passes of sim/step/passes.py (from each method's registry record) run as loops
over the knots, one loop a pass, reading and writing the scene's two States. `step(s, h)` goes from state s to
state `to(s)` (s itself for a Runge-Kutta method of several stages: passes.py); verlet reuses the a that its
previous step left (`prime` sets it after the host changes the state). NumPy twins: reference.py.
"""

import taichi as ti

from .. import runtime
from ..frontend import data_oriented
from ..physics.model import parts, vec
from .passes import Passes


@data_oriented
class Explicit(Passes):
    """An explicit method's step on the per-knot layout: a field handle is a vector field over the knots, and the
    state's two copies are the scene's two States."""

    def __init__(self, method, model, states, fs):
        self.md, self.n, self.active = model, model.n, model.active

        def make():
            return fs.vector(model.dim, runtime.real(), model.n)

        self.fields(method, make, copies=[(st.x, st.v) for st in states])

    @ti.func
    def step(self, s: ti.template(), h):
        """One step of h from state s into state to(s): the passes in order, each one loop over the knots (the
        last copies the knots that take no part in the physics)."""
        for p in ti.static(range(self.passes)):
            if ti.static(p < self.passes - 1):
                for i in range(self.active):
                    self.run_pass(p, s, i, 0, h)
            else:
                for i in range(self.n):
                    if i < self.active:
                        self.run_pass(p, s, i, 0, h)
                    elif ti.static(not self.in_place):
                        self.X[1 - s][i], self.V[1 - s][i] = self.X[s][i], self.V[s][i]

    @ti.func
    def prime(self):
        for i in range(self.active):
            self.prime_at(i, 0)

    # ---- the layout: a knot's components ---------------------------------------------------------------
    @ti.func
    def comps(self, F: ti.template(), i, b):
        return parts(F[i])

    @ti.func
    def put(self, F: ti.template(), i, b, values: ti.template()):
        F[i] = vec(values)

    @ti.func
    def keep(self, F: ti.template(), i, b, values: ti.template()):
        F[i] = vec(values)

    @ti.func
    def accel_at(self, X: ti.template(), V: ti.template(), i, b):
        return parts(self.md.accel(X, V, i))

    @ti.func
    def finish(self, s: ti.template(), i, b, x0: ti.template(), xn: ti.template(), vn: ti.template()):
        x, v = self.md.settle_parts(self.md.pin[i] == 0, x0, xn, vn)
        self.X[ti.static(self.to(s))][i], self.V[ti.static(self.to(s))][i] = vec(x), vec(v)
