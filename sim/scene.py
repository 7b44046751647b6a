"""A scene: Taichi fields for the knots and the kernels that advance them.

The config's switches (topology, damper, gravity, integrator) are read with ti.static, so a scene compiles
only what it models; the constants k, c, m, g live in 0-D fields so that sliders need no recompile.
Small scenes run a whole frame of substeps in one serial kernel launch (thread wake-up costs more than the
work); large ones launch one parallel kernel per substep.
"""

import math

import numpy as np
import taichi as ti

from . import forces, runtime, stability, topology
from .integrators import STAGES, one_stage, update
from .lanes import Lanes
from .lanes import fits as lanes_fit

FUSE_MAX_KNOTS = 4096  # CPU: below this, serial loops in one launch beat parallel loops per substep
# ... and for the SIMD lanes, whose substep costs ~10 ns a knot on one core. On the 2-core machine serial lanes
# win up to ~300² (the parallel loop gains little there); with many cores the break-even is nearer 128².
LANES_SERIAL_MAX_KNOTS = 32768


@ti.data_oriented
class Scene:
    def __init__(self, cfg, fused=None, lanes=None):
        runtime.init(cfg.arch, cfg.precision)
        self.cfg = cfg
        self.method = cfg.integrator
        self.n, self.active, dim = cfg.knots, cfg.active, cfg.dim
        real = runtime.real()
        fs = self.fields = runtime.FieldSet()  # one SNode tree for the whole scene (see FieldSet)
        self.x = fs.vector(dim, real, self.n)  # position (world units)
        self.v = fs.vector(dim, real, self.n)  # velocity (units/s)
        self.a = fs.vector(dim, real, self.n)  # acceleration at the current stage state
        self.pin = fs.scalar(ti.i32, self.n)  # 1 fixed, 2 held by the mouse: either keeps the knot still
        self._saved_x = fs.vector(dim, real, self.n)  # a copy of the state (the window restores it after
        self._saved_v = fs.vector(dim, real, self.n)  # a divergence)
        later = STAGES[self.method] - 1
        if later:
            self.xs = fs.vector(dim, real, self.n)  # stage state: position
            self.vs = fs.vector(dim, real, self.n)  # stage state: velocity
            self.xa = fs.vector(dim, real, self.n)  # weighted sum of stage slopes of x
            self.va = fs.vector(dim, real, self.n)  # weighted sum of stage slopes of v
        self.pingpong = not later and self.method != "backward-euler"  # see _pingpong
        if self.pingpong:
            self.x2 = fs.vector(dim, real, self.n)  # the other copy of the state, for large scenes
            self.v2 = fs.vector(dim, real, self.n)
        self.X = (self.x,) + (self.xs,) * later if later else (self.x,)  # what stage s reads, by s
        self.V = (self.v,) + (self.vs,) * later if later else (self.v,)
        self.k = fs.scalar(real)  # stiffness
        self.c = fs.scalar(real)  # damper coefficient
        self.m = fs.scalar(real)  # knot mass
        self.l0 = fs.scalar(real)  # polyline rest length
        self.g = fs.vector(dim, real, 1)  # gravity (g[0])
        self.drag = fs.scalar(real)  # air drag rate
        self.ball = fs.vector(5, real, 1)  # sphere centre, radius and friction μ (ball[0])
        self.h_now = fs.scalar(real)  # the step of the running substep (the implicit solver reads it)
        self.sums = fs.scalar(real, 4)  # reductions: kinetic, spring, gravity energy; max stretch
        self.bad = fs.scalar(ti.i32)  # a non-finite coordinate was seen
        self.net = cfg.scene == "net"
        self.ni, self.nj = cfg.size if self.net else (1, self.n)
        self.stencil = topology.full_stencil(cfg) if self.net else []
        self.half = topology.half_stencil(cfg) if self.net else []
        self.damped, self.axial, self.gravity = cfg.damped, cfg.damper == "axial", cfg.gravity
        self.dragged, self.contact = cfg.drag > 0, bool(cfg.sphere)  # compiled only when modelled
        self.friction = self.contact and cfg.friction > 0
        on_cpu = runtime.current()["arch"] == "cpu"
        if lanes is None:  # large nets of one-stage methods on the CPU: L knots per iteration (see lanes.py)
            lanes = on_cpu and self.net and self.pingpong and lanes_fit(self.ni, self.nj)
        self.lanes = Lanes(self, fs) if lanes else None
        if fused is None:  # serial below the size where a parallel loop's start (~0.1-0.2 ms) pays for itself
            fused = on_cpu and self.n <= (LANES_SERIAL_MAX_KNOTS if self.lanes else FUSE_MAX_KNOTS)
        self.fused = fused
        if self.method == "backward-euler":
            from .implicit import Solver

            self.solver = Solver(self, fs)
        fs.finalize()
        self.time = 0.0
        self.frame = 0
        self.retune(cfg)
        self.reset()

    # ---- host-side API -------------------------------------------------------------------------------
    def retune(self, cfg):
        """New constants (k, c, m, g, l0, dt, substeps) for the same compiled structure; no recompile."""
        self.cfg = cfg
        self.substeps = stability.auto_substeps(cfg) if cfg.substeps == "auto" else cfg.substeps
        self.dt = cfg.dt  # time per frame
        self.set_params()

    def set_params(self, k=None, c=None, m=None, g=None, l0=None):
        cfg = self.cfg
        self.k[None] = cfg.k if k is None else k
        self.c[None] = cfg.c if c is None else c
        self.m[None] = cfg.m if m is None else m
        self.l0[None] = cfg.l0 if l0 is None else l0
        self.g[0] = list(cfg.g if g is None else g)
        self.drag[None] = cfg.drag
        self.ball[0] = (list(cfg.sphere) if cfg.sphere else [0.0] * 4) + [cfg.friction]

    def reset(self):
        self.set_state(topology.start_positions(self.cfg), np.zeros((self.n, self.cfg.dim)))
        pin = np.zeros(self.n, np.int32)
        pin[list(self.cfg.fixed_indices)] = 1
        self.pin.from_numpy(pin)
        self.time, self.frame = 0.0, 0

    def set_state(self, x, v):
        dtype = runtime.np_real()
        self.x.from_numpy(np.ascontiguousarray(x, dtype=dtype))
        self.v.from_numpy(np.ascontiguousarray(v, dtype=dtype))

    def state(self):
        return self.x.to_numpy(), self.v.to_numpy()

    def pinned(self):
        return self.pin.to_numpy() != 0

    def set_pin(self, i, value):
        """value: 0 free, 1 fixed, 2 held; a pinned knot's velocity is zeroed."""
        self.pin[i] = value
        if value:
            self.v[i] = [0.0] * self.cfg.dim

    def save(self):
        """Keep a copy of the state on the device (the window restores it after a divergence)."""
        self._copy(self.x, self.v, self._saved_x, self._saved_v)

    def destroy(self):
        """Free the scene's fields (its kernels must not run again)."""
        self.fields.destroy()

    def restore(self):
        self._copy(self._saved_x, self._saved_v, self.x, self.v)

    @ti.kernel
    def _copy(self, sx: ti.template(), sv: ti.template(), dx: ti.template(), dv: ti.template()):
        ti.loop_config(serialize=self.fused)
        for i in range(self.n):
            dx[i] = sx[i]
            dv[i] = sv[i]

    @property
    def h(self):
        return self.dt / self.substeps

    def advance(self, frames=1):
        """Advance whole frames of dt (each `substeps` steps of h)."""
        motion = self.cfg.motion
        for _ in range(frames):
            if motion == "physics" and self.method == "backward-euler":
                self.solver.frame(self.substeps, self.h, self.fused)
            elif motion == "physics":
                if self.lanes:
                    self.lanes.substeps(self.substeps, self.h, serial=self.fused)
                elif self.fused:
                    self._frame_fused(self.substeps, self.h)
                elif self.pingpong:
                    for _ in range(self.substeps // 2):
                        self._pingpong(self.x, self.v, self.x2, self.v2, self.h)
                        self._pingpong(self.x2, self.v2, self.x, self.v, self.h)
                    if self.substeps % 2:
                        self._substep(self.h)
                else:
                    for _ in range(self.substeps):
                        self._substep(self.h)
            elif motion == "rotate":
                angle = 2.0 * math.pi * self.cfg.turns * self.h
                self._rotate(self.substeps, math.cos(angle), math.sin(angle))
            self.frame += 1
            self.time += self.dt

    def accel(self):
        """Acceleration of every active knot at the current state (pinned knots: 0)."""
        self._eval_all()
        return self.a.to_numpy()

    def energy(self):
        """Kinetic + spring + gravity potential energy of the active knots."""
        return self.measure()[2]

    def health(self):
        """(all coordinates finite, largest spring length / rest length)."""
        return self.measure()[:2]

    def measure(self):
        """(all coordinates finite, largest stretch, energy) from one launch."""
        s = self._measure()  # one launch that returns its sums: reading fields back costs a launch each
        return s[4] == 0, float(s[3]), float(s[0] + s[1] + s[2])

    # ---- kernels -------------------------------------------------------------------------------------
    @ti.func
    def _force(self, i, s: ti.template()):
        """Sum of spring forces on knot i at stage s's state, gathered from its own neighbours."""
        X, V = ti.static(self.X[s], self.V[s])
        return self._spring_sum(i, X, V, X, forces.FORCE)

    @ti.func
    def _spring_sum(self, i, X, V, W, what: ti.template()):
        """Σ over knot i's springs of one per-spring term (forces.FORCE, .STIFF, .MATVEC), from its neighbours j:
        d = X_i - X_j, dv = V_i - V_j, dw = W_i - W_j. The one place that knows a knot's springs."""
        total = X[i] * 0
        if ti.static(self.net):
            r, q = i // self.nj, i % self.nj
            for o in ti.static(self.stencil):
                rr, qq = r + o[0], q + o[1]
                if 0 <= rr < self.ni and 0 <= qq < self.nj:
                    j = rr * self.nj + qq
                    total += self._term(X[i] - X[j], V[i] - V[j], W[i] - W[j], o[2], what)
        else:
            rest = self.l0[None]
            if i >= 1:
                total += self._term(X[i] - X[i - 1], V[i] - V[i - 1], W[i] - W[i - 1], rest, what)
            if i + 1 < self.active:
                total += self._term(X[i] - X[i + 1], V[i] - V[i + 1], W[i] - W[i + 1], rest, what)
        return total

    @ti.func
    def _term(self, d, dv, dw, rest, what: ti.template()):
        k, c = self.k[None], self.c[None]
        out = d * 0
        if ti.static(what == forces.FORCE):
            out = forces.spring(d, dv, k, rest, c, self.damped, self.axial)
        elif ti.static(what == forces.STIFF):
            out = forces.stiffness_times(d, rest, k, dw)
        else:  # MATVEC: (h·c·C + h²·S)·dw, the implicit step's matrix without the mass
            h = self.h_now[None]
            out = h * h * forces.stiffness_times(d, rest, k, dw)
            if ti.static(self.damped):
                out += h * forces.damping_times(d, c, dw, self.axial)
        return out

    @ti.func
    def _eval(self, i, s: ti.template()):
        a = self.x[i] * 0
        if self.pin[i] == 0:
            a = self._force(i, s) / self.m[None]
            if ti.static(self.gravity):
                a += self.g[0]
            if ti.static(self.dragged):
                a -= self.drag[None] * ti.static(self.V[s])[i]
        self.a[i] = a

    @ti.func
    def _contact(self, i):
        """A knot inside the sphere goes back to its surface and loses its inward velocity."""
        if ti.static(self.contact):
            if self.pin[i] == 0:
                self.x[i], self.v[i] = forces.sphere_contact(self.x[i], self.v[i], self.ball[0], self.friction)

    @ti.kernel
    def _eval_all(self):
        ti.loop_config(serialize=self.fused)  # small scenes: a parallel loop's thread wake-up costs ~0.1 ms
        for i in range(self.active):
            self._eval(i, 0)

    @ti.kernel
    def _frame_fused(self, nsub: ti.i32, h: float):
        ti.loop_config(serialize=True)
        for _ in range(nsub):
            for s in ti.static(range(STAGES[self.method])):
                for i in range(self.active):
                    self._eval(i, s)
                for i in range(self.active):
                    update(self, i, s, h)
                    if ti.static(s == STAGES[self.method] - 1):
                        self._contact(i)

    @ti.kernel
    def _substep(self, h: float):
        for s in ti.static(range(STAGES[self.method])):
            for i in range(self.active):
                self._eval(i, s)
            for i in range(self.active):
                update(self, i, s, h)
                if ti.static(s == STAGES[self.method] - 1):
                    self._contact(i)

    @ti.kernel
    def _pingpong(self, sx: ti.template(), sv: ti.template(), dx: ti.template(), dv: ti.template(), h: float):
        """One substep of a one-stage method from one copy of the state into the other: a single parallel loop,
        race-free because nothing reads what it writes (large scenes; substeps run in pairs back to x, v)."""
        for i in range(self.n):
            x, v = sx[i], sv[i]
            if i < self.active and self.pin[i] == 0:
                a = self._spring_sum(i, sx, sv, sx, forces.FORCE) / self.m[None]
                if ti.static(self.gravity):
                    a += self.g[0]
                if ti.static(self.dragged):
                    a -= self.drag[None] * v
                x, v = one_stage(self.method, x, v, a, h)
                if ti.static(self.contact):
                    x, v = forces.sphere_contact(x, v, self.ball[0], self.friction)
            elif self.pin[i] != 0:
                v = v * 0
            dx[i] = x
            dv[i] = v

    @ti.kernel
    def _rotate(self, nsub: ti.i32, cs: float, sn: float):
        # The handout's precomputed matrix, applied to the previous state each step (clockwise, y up).
        ti.loop_config(serialize=True)
        for _ in range(nsub):
            for i in range(self.n):
                if self.pin[i] == 0:
                    p = self.x[i]
                    self.x[i] = [cs * p[0] + sn * p[1], -sn * p[0] + cs * p[1]]

    @ti.func
    def _spring_energy(self, i, j, rest):
        d = self.x[i] - self.x[j]
        length = d.norm()
        ti.atomic_add(self.sums[1], 0.5 * self.k[None] * (length - rest) ** 2)
        ti.atomic_max(self.sums[3], length / rest)

    @ti.kernel
    def _measure(self) -> ti.types.vector(5, ti.f64):  # f64 whatever the fields: a sum read back whole
        for q in ti.static(range(4)):  # unrolled: a top-level loop here would be a parallel launch
            self.sums[q] = 0.0
        self.bad[None] = 0
        ti.loop_config(serialize=self.fused)
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                if not (ti.abs(self.x[i][d]) < ti.math.inf and ti.abs(self.v[i][d]) < ti.math.inf):
                    self.bad[None] = 1
            if i < self.active:
                m = self.m[None]
                ti.atomic_add(self.sums[0], 0.5 * m * self.v[i].norm_sqr())
                if ti.static(self.gravity):
                    ti.atomic_add(self.sums[2], -m * self.g[0].dot(self.x[i]))
                if ti.static(self.net):
                    r, q = i // self.nj, i % self.nj
                    for o in ti.static(self.half):
                        rr, qq = r + o[0], q + o[1]
                        if 0 <= rr < self.ni and 0 <= qq < self.nj:
                            self._spring_energy(i, rr * self.nj + qq, o[2])
                else:
                    if i + 1 < self.active:
                        self._spring_energy(i, i + 1, self.l0[None])
        return ti.Vector([self.sums[0], self.sums[1], self.sums[2], self.sums[3], self.bad[None]], ti.f64)
