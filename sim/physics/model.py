"""What a scene is, apart from where its knots are: the Model (topology, rest lengths, pins, compile-time switches and
the run-time constants) and the State (x and v only), in the manner of warp.sim / Newton.

`Model.accel(X, V, i)` is the one acceleration: every explicit stage, the large-net lanes (the same term functions
over lane vectors), the implicit solver's right-hand side and the energy all build on the same term functions
in forces.py. The sphere contact is not a force but a projection after each step (`Model.settle`), and pins
are applied there too.
"""

import numpy as np
import taichi as ti

from .. import runtime
from ..frontend import data_oriented
from ..setup import topology
from ..setup.topology import FIXED, FREE, HELD  # noqa: F401  (the pin values, beside the model that reads them)
from . import forces, terms


@data_oriented
class State:
    """Positions and velocities: all that a step changes."""

    def __init__(self, fs, dim, n):
        real = runtime.real()
        self.x = fs.vector(dim, real, n)  # position (world units)
        self.v = fs.vector(dim, real, n)  # velocity (units/s)


@data_oriented
class Model:
    def __init__(self, cfg, fs):
        real = runtime.real()
        self.dim, self.n, self.active = cfg.dim, cfg.knots, cfg.active
        self.net = cfg.scene == "net"
        self.ni, self.nj = cfg.size if self.net else (1, self.n)
        self.stencil = topology.full_stencil(cfg) if self.net else []  # (di, dj, rest) of every spring a knot has
        self.half = topology.half_stencil(cfg) if self.net else []  # each spring once (energy)
        # compile-time switches: a scene compiles only the terms it models
        self.damped, self.axial, self.gravity = cfg.damped, cfg.damper == "axial", cfg.gravity
        self.knot_terms = tuple(t for t in terms.KNOT_TERMS if t.on(cfg))  # gravity, air drag (sim/physics/terms.py)
        self.contact = bool(cfg.sphere)
        self.friction = self.contact and cfg.friction > 0
        # run-time constants: 0-D fields, so that sliders need no recompile
        self.k = fs.scalar(real)  # stiffness
        self.c = fs.scalar(real)  # damper coefficient
        self.m = fs.scalar(real)  # knot mass
        self.l0 = fs.scalar(real)  # polyline rest length
        for term in terms.KNOT_TERMS:
            term.fields(self, fs, real)  # the knot terms' constants (sim/physics/terms.py): g, drag
        self.ball = fs.vector(5, real, 1)  # sphere centre, radius and friction μ (ball[0])
        self.pin = fs.scalar(ti.i32, self.n)  # FREE, FIXED or HELD
        self._staged = {}  # id(field) -> the value put() asked for, until set_params() writes them all
        self._slots = []  # (field, offset in the values' vector, components; 0: a 0-D field), in put()'s order
        self._written = None  # the values' vector that _write_constants() wrote last

    def set_params(self, cfg, k=None, c=None, m=None, g=None, l0=None):
        self.put(self.k, cfg.k if k is None else k)
        self.put(self.c, cfg.c if c is None else c)
        self.put(self.m, cfg.m if m is None else m)
        self.put(self.l0, cfg.l0 if l0 is None else l0)
        for term in terms.KNOT_TERMS:
            term.set(self, cfg, {} if g is None else {"g": g})
        self.put(self.ball, (list(cfg.sphere) if cfg.sphere else [0.0] * 4) + [cfg.friction], 0)
        self._write_staged()

    def put(self, field, value, at=None):
        """Ask for field[at] = value (at None: a 0-D field, else at 0 of a vector field); set_params() then writes
        every run-time constant in one launch, and none when they all hold their values already. Written from
        Python, each constant (each component of a vector) would be a launch of its own and, in each new scene,
        a kernel of Taichi's own to build and compile."""
        assert at in (None, 0), at  # the constants are 0-D fields or element 0 of a vector field
        value = tuple(float(c) for c in value) if isinstance(value, (list, tuple)) else float(value)
        if not any(s[0] is field for s in self._slots):
            self._slots.append((field, sum(max(s[2], 1) for s in self._slots), len(value) if at is not None else 0))
        self._staged[id(field)] = value

    def _write_staged(self):
        """What put() asked for, in one launch, unless every constant holds it already."""
        values = []
        for field, _, width in self._slots:
            value = self._staged[id(field)]
            values += list(value) if width else [value]
        values = tuple(values)
        if values != self._written:
            self._write_constants(np.asarray(values, runtime.np_real()))
            self._written = values

    @ti.kernel
    def _write_constants(self, values: ti.types.ndarray()):
        for q in ti.static(range(len(self._slots))):
            field, at, width = ti.static(self._slots[q])
            if ti.static(width == 0):
                field[None] = values[at]
            else:
                for a in ti.static(range(width)):
                    field[0][a] = values[at + a]

    # ---- the terms, per knot -----------------------------------------------------------------------------
    @ti.func
    def spring_sum(self, i, X: ti.template(), V: ti.template(), W: ti.template(), what: ti.template(), h=0.0):
        """Σ over knot i's springs of one per-spring term (forces.FORCE, .STIFF, .DAMP, .MATVEC at step h), from its
        neighbours j: d = X_i - X_j, dv = V_i - V_j, dw = W_i - W_j. The one place that knows a knot's springs."""
        total = X[i] * 0
        if ti.static(self.net):
            r, q = i // self.nj, i % self.nj
            for o in ti.static(self.stencil):
                rr, qq = r + o[0], q + o[1]
                if 0 <= rr < self.ni and 0 <= qq < self.nj:
                    j = rr * self.nj + qq
                    total += self._term(X[i] - X[j], V[i] - V[j], W[i] - W[j], o[2], what, h)
        else:
            rest = self.l0[None]
            if i >= 1:
                total += self._term(X[i] - X[i - 1], V[i] - V[i - 1], W[i] - W[i - 1], rest, what, h)
            if i + 1 < self.active:
                total += self._term(X[i] - X[i + 1], V[i] - V[i + 1], W[i] - W[i + 1], rest, what, h)
        return total

    @ti.func
    def _term(self, d, dv, dw, rest, what: ti.template(), h):
        k, c = self.k[None], self.c[None]
        out = d * 0
        if ti.static(what == forces.FORCE):
            out = vec(forces.spring(parts(d), parts(dv), 1, k, rest, c, self.damped, self.axial))
        elif ti.static(what == forces.STIFF):
            out = forces.stiffness_times(d, rest, k, dw)
        elif ti.static(what == forces.DAMP):
            if ti.static(self.damped):
                out = forces.damping_times(d, c, dw, self.axial)
        else:  # MATVEC: (h·c·C + h²·S)·dw, the implicit step's matrix without the mass
            out = h * h * forces.stiffness_times(d, rest, k, dw)
            if ti.static(self.damped):
                out += h * forces.damping_times(d, c, dw, self.axial)
        return out

    @ti.func
    def accel_of(self, f: ti.template(), v: ti.template()):
        """The acceleration from the spring forces f and the velocity v (components: scalars or lane vectors):
        f/m, then each knot term that the scene models (sim/physics/terms.py: gravity, air drag)."""
        acc = [f[a] / self.m[None] for a in ti.static(range(len(f)))]
        for term in ti.static(terms.on(self)):
            part = term.accel(self, v)
            for a in ti.static(range(len(f))):
                acc[a] += part[a]
        return acc

    @ti.func
    def accel(self, X: ti.template(), V: ti.template(), i):
        """The acceleration of knot i at the state (X, V); zero for a pinned knot."""
        a = X[i] * 0
        if self.pin[i] == 0:
            a = vec(self.accel_of(parts(self.spring_sum(i, X, V, X, forces.FORCE)), parts(V[i])))
        return a

    @ti.func
    def settle(self, i, x0, xn, vn):
        """After a step of knot i from x0 to (xn, vn): settle_parts on its vectors."""
        x, v = self.settle_parts(self.pin[i] == 0, parts(x0), parts(xn), parts(vn))
        return vec(x), vec(v)

    @ti.func
    def settle_parts(self, free, x0: ti.template(), xn: ti.template(), vn: ti.template()):
        """The one settle of every step, over component lists (scalars, or lane vectors with a lane mask `free`):
        a free knot inside the sphere goes back to its surface (and loses its inward velocity, with friction); a
        knot that is not free stays at x0 with zero velocity."""
        xs, vs = [xn[a] for a in ti.static(range(len(xn)))], [vn[a] for a in ti.static(range(len(vn)))]
        if ti.static(self.contact):
            xc, vc = forces.sphere_contact(xs, vs, self.ball[0], self.friction)
            for a in ti.static(range(len(xs))):
                xs[a], vs[a] = xc[a], vc[a]
        return (
            [ti.select(free, xs[a], x0[a]) for a in ti.static(range(len(xs)))],
            [ti.select(free, vs[a], 0.0) for a in ti.static(range(len(vs)))],
        )


@ti.func
def parts(u):
    """A vector's components as a list (the form the term functions take, shared with the lanes)."""
    return [u[a] for a in ti.static(range(u.n))]


@ti.func
def vec(p: ti.template()):
    return ti.Vector([p[a] for a in ti.static(range(len(p)))])
