"""Backward Euler, linearised once per step (Baraff & Witkin 1998), solved matrix-free by conjugate gradient.

    (M + h·C + h²·S) Δv = h·f(x, v) − h²·S·v,   v += Δv,   x += h·v

S = −∂f/∂x (an axial dashpot's dependence on x left out, as Baraff and Witkin do; a compressed spring's
transverse stiffness clamped at zero, so the matrix stays positive definite) and C = −∂f/∂v are never
assembled: each CG iteration applies them spring by spring through the scene's own neighbour gather.
Fixed and held knots are filtered out of the solve (their rows and search directions are zero), so they keep
zero velocity. Stable at any step; its numerical damping is the price.
"""

import taichi as ti

from . import forces, runtime

MAX_ITERATIONS = 500
TOLERANCE = {"f64": 1e-10, "f32": 1e-5}  # relative residual of the linear solve


@ti.data_oriented
class Solver:
    def __init__(self, scene, fs):
        """Declares its fields in the scene's FieldSet `fs`."""
        self.sc = scene
        n, dim, real = scene.n, scene.cfg.dim, runtime.real()
        self.b = fs.vector(dim, real, n)  # right-hand side
        self.r = fs.vector(dim, real, n)  # residual
        self.p = fs.vector(dim, real, n)  # search direction
        self.Ap = fs.vector(dim, real, n)  # A·p
        self.dv = fs.vector(dim, real, n)  # the velocity change being solved for
        self.dots = fs.scalar(real, 3)  # reductions: r·r, p·Ap, b·b
        self.iterations = fs.scalar(ti.i32)  # CG iterations so far (a force-evaluation count for charts)
        self.tol = TOLERANCE[runtime.current()["precision"]]

    def frame(self, substeps, h, fused):
        self.sc.h_now[None] = h
        if fused:
            self._frame_fused(substeps, h, MAX_ITERATIONS, self.tol)
            return
        for _ in range(substeps):
            self._start(h)
            rr, bb = float(self.dots[0]), float(self.dots[2])
            it = 0
            while it < MAX_ITERATIONS and rr > self.tol * self.tol * bb:
                self._matvec_all()
                alpha = rr / float(self.dots[1])
                self._descend(alpha)
                rr_new = float(self.dots[0])
                self._direction(rr_new / rr)
                rr, it = rr_new, it + 1
            self.iterations[None] += it
            self._finish(h)

    # ---- per-knot pieces ---------------------------------------------------------------------------------
    @ti.func
    def _rhs(self, i, h):
        sc = self.sc
        b = sc.x[i] * 0
        if sc.pin[i] == 0:
            f = sc._spring_sum(i, sc.x, sc.v, sc.x, forces.FORCE)
            if ti.static(sc.gravity):
                f += sc.m[None] * sc.g[0]
            if ti.static(sc.dragged):
                f -= sc.m[None] * sc.drag[None] * sc.v[i]
            b = h * f - h * h * sc._spring_sum(i, sc.x, sc.v, sc.v, forces.STIFF)
        self.b[i] = b
        self.r[i] = b
        self.p[i] = b
        self.dv[i] = b * 0

    @ti.func
    def _matvec(self, i):
        sc = self.sc
        out = self.p[i] * 0
        if sc.pin[i] == 0:  # the filter: pinned rows stay zero
            out = sc.m[None] * self.p[i] + sc._spring_sum(i, sc.x, sc.v, self.p, forces.MATVEC)
            if ti.static(sc.dragged):
                out += sc.h_now[None] * sc.m[None] * sc.drag[None] * self.p[i]
        self.Ap[i] = out

    @ti.func
    def _apply(self, i, h):
        sc = self.sc
        if sc.pin[i] == 0:
            sc.v[i] += self.dv[i]
            sc.x[i] += h * sc.v[i]
            sc._contact(i)
        else:
            sc.v[i] = sc.v[i] * 0

    # ---- small scenes: a whole frame, CG included, in one serial launch -----------------------------------
    @ti.kernel
    def _frame_fused(self, nsub: ti.i32, h: float, maxit: ti.i32, tol: float):
        n = self.sc.active
        ti.loop_config(serialize=True)
        for _ in range(nsub):
            rr = 0.0
            for i in range(n):
                self._rhs(i, h)
                rr += self.b[i].dot(self.b[i])
            bb = rr
            it = 0
            while it < maxit and rr > tol * tol * bb:
                pap = 0.0
                for i in range(n):
                    self._matvec(i)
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
                self._apply(i, h)

    # ---- large scenes: parallel kernels, CG driven from Python ---------------------------------------------
    @ti.kernel
    def _start(self, h: float):
        self.dots[0] = 0.0
        self.dots[2] = 0.0
        for i in range(self.sc.active):
            self._rhs(i, h)
            bb = self.b[i].dot(self.b[i])
            self.dots[0] += bb
            self.dots[2] += bb

    @ti.kernel
    def _matvec_all(self):
        self.dots[1] = 0.0
        for i in range(self.sc.active):
            self._matvec(i)
            self.dots[1] += self.p[i].dot(self.Ap[i])

    @ti.kernel
    def _descend(self, alpha: float):
        self.dots[0] = 0.0
        for i in range(self.sc.active):
            self.dv[i] += alpha * self.p[i]
            self.r[i] -= alpha * self.Ap[i]
            self.dots[0] += self.r[i].dot(self.r[i])

    @ti.kernel
    def _direction(self, beta: float):
        for i in range(self.sc.active):
            self.p[i] = self.r[i] + beta * self.p[i]

    @ti.kernel
    def _finish(self, h: float):
        for i in range(self.sc.active):
            self._apply(i, h)
