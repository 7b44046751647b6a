"""Backward Euler, linearised once per step (Baraff & Witkin 1998), solved matrix-free by conjugate gradient.

    (M + h·C + h²·S) Δv = h·f(x, v) − h²·S·v,   v += Δv,   x += h·v

S = −∂f/∂x (an axial dashpot's dependence on x left out, as Baraff and Witkin do; a compressed spring's
transverse stiffness clamped at zero, so the matrix stays positive definite) and C = −∂f/∂v are never
assembled: each CG iteration applies them spring by spring through the model's own neighbour gather
(Model.spring_sum), and the right-hand side is the model's one acceleration (Model.accel).
Fixed and held knots are filtered out of the solve (their rows and search directions are zero), so they keep
zero velocity. Stable at any step; its numerical damping is the price.
"""

import taichi as ti

from .. import runtime
from ..frontend import data_oriented
from ..physics import forces, terms

MAX_ITERATIONS = 500
TOLERANCE = {"f64": 1e-10, "f32": 1e-5}  # relative residual of the linear solve


@data_oriented
class Solver:
    def __init__(self, model, fs):
        """Declares its fields in the scene's FieldSet `fs`."""
        self.model = model
        n, dim, real = model.n, model.dim, runtime.real()
        self.b = fs.vector(dim, real, n)  # right-hand side
        self.r = fs.vector(dim, real, n)  # residual
        self.p = fs.vector(dim, real, n)  # search direction
        self.Ap = fs.vector(dim, real, n)  # A·p
        self.dv = fs.vector(dim, real, n)  # the velocity change being solved for
        self.dots = fs.scalar(real, 3)  # reductions: r·r, p·Ap, b·b
        self.iterations = fs.scalar(ti.i32)  # CG iterations so far (a force-evaluation count for charts)
        self.h_now = fs.scalar(real)  # the step being solved
        self.tol = TOLERANCE[runtime.current()["precision"]]

    def frame(self, s, substeps, h, serial):
        """substeps steps of h on the state s, in place: in one serial launch (serial) or kernel by kernel."""
        self.h_now[None] = h
        if serial:
            self._frame_serial(s, substeps, h, MAX_ITERATIONS, self.tol)
            return
        for _ in range(substeps):
            self._start(s, h)
            rr, bb = float(self.dots[0]), float(self.dots[2])
            it = 0
            while it < MAX_ITERATIONS and rr > self.tol * self.tol * bb:
                self._matvec_all(s)
                alpha = rr / float(self.dots[1])
                self._descend(alpha)
                rr_new = float(self.dots[0])
                self._direction(rr_new / rr)
                rr, it = rr_new, it + 1
            self.iterations[None] += it
            self._finish(s, h)

    @ti.kernel
    def _copy(self, src: ti.template(), dst: ti.template()):
        for i in range(self.model.n):
            dst.x[i], dst.v[i] = src.x[i], src.v[i]

    # ---- per-knot pieces ---------------------------------------------------------------------------------
    @ti.func
    def _rhs(self, s: ti.template(), i, h):
        md = self.model
        b = s.x[i] * 0
        if md.pin[i] == 0:
            b = h * md.m[None] * md.accel(s.x, s.v, i) - h * h * md.spring_sum(i, s.x, s.v, s.v, forces.STIFF)
        self.b[i] = b
        self.r[i] = b
        self.p[i] = b
        self.dv[i] = b * 0

    @ti.func
    def _matvec(self, s: ti.template(), i):
        md = self.model
        out = self.p[i] * 0
        if md.pin[i] == 0:  # the filter: pinned rows stay zero
            h = self.h_now[None]
            out = md.m[None] * self.p[i] + md.spring_sum(i, s.x, s.v, self.p, forces.MATVEC, h)
            for term in ti.static(terms.on(md, "damping")):
                out += h * md.m[None] * term.damping(md, self.p[i])  # h·M·(-∂a/∂v)·p
        self.Ap[i] = out

    @ti.func
    def _apply(self, s: ti.template(), i, h):
        vn = s.v[i] + self.dv[i]
        s.x[i], s.v[i] = self.model.settle(i, s.x[i], s.x[i] + h * vn, vn)

    # ---- small scenes: a whole frame, CG included, in one serial launch -----------------------------------
    @ti.kernel
    def _frame_serial(self, s: ti.template(), nsub: ti.i32, h: float, maxit: ti.i32, tol: float):
        n = self.model.active
        ti.loop_config(serialize=True)
        for _ in range(nsub):
            rr = 0.0
            for i in range(n):
                self._rhs(s, i, h)
                rr += self.b[i].dot(self.b[i])
            bb = rr
            it = 0
            while it < maxit and rr > tol * tol * bb:
                pap = 0.0
                for i in range(n):
                    self._matvec(s, i)
                    pap += self.p[i].dot(self.Ap[i])
                alpha = rr / pap
                rr_new = 0.0
                for i in range(n):
                    self.dv[i] += alpha * self.p[i]
                    self.r[i] -= alpha * self.Ap[i]
                    rr_new += self.r[i].dot(self.r[i])
                beta = rr_new / rr
                for i in range(n):
                    self.p[i] = self.r[i] + beta * self.p[i]
                rr = rr_new
                it += 1
            self.iterations[None] += it
            for i in range(n):
                self._apply(s, i, h)

    # ---- large scenes: parallel kernels, CG driven from Python ---------------------------------------------
    @ti.kernel
    def _start(self, s: ti.template(), h: float):
        self.dots[0] = 0.0
        self.dots[2] = 0.0
        for i in range(self.model.active):
            self._rhs(s, i, h)
            bb = self.b[i].dot(self.b[i])
            self.dots[0] += bb
            self.dots[2] += bb

    @ti.kernel
    def _matvec_all(self, s: ti.template()):
        self.dots[1] = 0.0
        for i in range(self.model.active):
            self._matvec(s, i)
            self.dots[1] += self.p[i].dot(self.Ap[i])

    @ti.kernel
    def _descend(self, alpha: float):
        self.dots[0] = 0.0
        for i in range(self.model.active):
            self.dv[i] += alpha * self.p[i]
            self.r[i] -= alpha * self.Ap[i]
            self.dots[0] += self.r[i].dot(self.r[i])

    @ti.kernel
    def _direction(self, beta: float):
        for i in range(self.model.active):
            self.p[i] = self.r[i] + beta * self.p[i]

    @ti.kernel
    def _finish(self, s: ti.template(), h: float):
        for i in range(self.model.active):
            self._apply(s, i, h)
