"""A large net's explicit substeps on the CPU, L knots per loop iteration so that they run as SIMD.

Taichi's CPU backend runs one loop iteration per knot as scalar code. Here a net row of nj knots is cut into
L segments of S = ceil(nj / L) columns, and lane l of block b holds column l·S + b: each coordinate is a field
of L-lane vectors, L = one AVX register (8 in f32, 4 in f64; 16 f32 lanes, AVX-512, measured slower). A neighbour
dj columns over is then the same lanes of block b + dj, so every neighbour is one aligned vector load, and one
iteration does the same arithmetic on L lanes, which LLVM's SLP vectoriser turns into AVX instructions (see
`biyon bench`). Two halo blocks at each end of a row hold the neighbouring segments' columns (copies, a lane
over), and two pad rows above and below keep row neighbours inside the field; out-of-range neighbours are masked.

The physics is the per-knot step's: the same passes (passes.py, from the same registry records) over blocks of
lanes instead of knots, and the same terms (forces.spring, Model.accel_of, forces.sphere_contact); the tests hold
the two to 1e-11 in f64. Each block (halo copies included) has one writer, so no iteration reads what another
writes. The scene's state stays the state of
record: pack() copies it in before a frame's substeps, unpack() out after.

A frame's substeps run in one launch: serially on one thread for small nets, or as the flow for large ones
(flow.py: every thread of Taichi's pool claims bands of rows in order). Which of the two a scene takes: its Plan
(plan.py).

Springs are evaluated from both ends. Evaluating each spring once, by the knot that owns it, into a buffer that a
second pass gathers with both signs, halves the spring arithmetic but measured slower (the buffer's stores and
loads cost more than the arithmetic saved): that variant lives in scripts/spring_once.py, outside the product.
"""

import taichi as ti

from .. import methods, runtime
from ..frontend import data_oriented
from ..physics import forces
from .flow import Flow
from .passes import Passes

AVX_BYTES = 32  # one AVX register: 8 lanes of f32, 4 of f64 (16 f32 lanes, AVX-512, measured slower)
HALO = 2  # the stencil reaches two knots away (bending springs), along rows and columns


def lanes_for(real=None):
    """Lanes per block: one AVX register of the precision."""
    real = runtime.real() if real is None else real
    return AVX_BYTES // (8 if real == ti.f64 else 4)


def fits(ni, nj, lanes=None):
    """Whether a net can be laid out in lanes: segments at least HALO columns long (the stencil's reach)."""
    return -(-nj // (lanes or lanes_for())) >= HALO


@data_oriented
class Lanes(Passes):
    """The passes of a method (passes.py) on the lanes: a field handle is a list of three fields of L-lane
    vectors, one a coordinate, over the rows and blocks with their halos."""

    def __init__(self, method, model, state, fs, small=False):
        self.md, self.st = model, state
        real = state.x.dtype
        # small (the Plan's): pack and unpack run serially, since a parallel loop's start costs more than the copy
        self.small = small
        self.L = lanes_for(real)
        self.ni, self.nj = model.ni, model.nj
        self.seg = -(-self.nj // self.L)  # S: columns per segment = data blocks per row
        shape = (self.ni + 2 * HALO, self.seg + 2 * HALO)

        self.shape = shape

        def coords():
            return [fs.vector(self.L, real, shape) for _ in range(3)]

        # copy s: X[s][c][r + HALO, b + HALO][l] is coordinate c of knot (r, l·S + b), b in -HALO .. S + HALO - 1;
        # and the stage states, verlet's kept a, the stored RK slopes alike (passes.py)
        self.fields(method, coords)
        self.P = fs.vector(self.L, ti.i32, shape)  # pin; 1 for lanes past the row's end (they never move)
        # 1 where a lane holds a knot (0 in pad rows, past the row's end and beyond the net's sides): a
        # neighbour's mask is a load, like its position, so LLVM cannot fold it differently lane by lane
        self.E = fs.vector(self.L, ti.i32, shape)
        self.flow = Flow(self.ni, HALO, fs)  # bands of rows, each at least the stencil's reach

    @ti.func
    def _store(self, F: ti.template(), R, b, values: ti.template(), wrap: ti.template()):
        """Write block b of each field in F, and its copy into the halo of the segment boundary it touches.
        The copy moves a lane over; the lane that wraps round lies outside the net. Positions and velocities
        keep the wrapped value there (wrap=1: E masks it, and every lane's arithmetic stays alike, see
        _block); the mask E itself gets 0 (wrap=0)."""
        for a in ti.static(range(len(F))):
            F[a][R, b + HALO] = values[a]
        if b >= self.seg - HALO:  # columns l·S + b are the left halo of segment l + 1
            for a in ti.static(range(len(F))):
                F[a][R, b - self.seg + HALO] = ti.Vector(
                    [values[a][(l - 1) % self.L] * ti.static(wrap if l == 0 else 1) for l in ti.static(range(self.L))]
                )
        if b < HALO:  # ... and the right halo of segment l - 1
            for a in ti.static(range(len(F))):
                F[a][R, b + self.seg + HALO] = ti.Vector(
                    [
                        values[a][(l + 1) % self.L] * ti.static(wrap if l == self.L - 1 else 1)
                        for l in ti.static(range(self.L))
                    ]
                )

    @ti.kernel
    def pack(self):
        """Scene x, v, pin → copy 0; which lanes hold knots → E."""
        ti.loop_config(serialize=self.small)
        for r, b in ti.ndrange(self.ni, self.seg):
            pin = ti.Vector([1] * self.L)
            there = ti.Vector([0] * self.L)
            x = [ti.Vector.zero(self.st.x.dtype, self.L) for _ in ti.static(range(3))]
            v = [ti.Vector.zero(self.st.x.dtype, self.L) for _ in ti.static(range(3))]
            for l in ti.static(range(self.L)):
                q = l * self.seg + b
                if q < self.nj:
                    i = r * self.nj + q
                    pin[l] = self.md.pin[i]
                    there[l] = 1
                    for c in ti.static(range(3)):
                        x[c][l] = self.st.x[i][c]
                        v[c][l] = self.st.v[i][c]
            self.P[r + HALO, b + HALO] = pin
            self._store(self.X[0] + self.V[0], r + HALO, b, x + v, 1)
            self._store([self.E], r + HALO, b, [there], 0)

    @ti.kernel
    def unpack(self, s: ti.template()):
        """Copy s → scene x, v."""
        ti.loop_config(serialize=self.small)
        for r, b in ti.ndrange(self.ni, self.seg):
            for l in ti.static(range(self.L)):
                q = l * self.seg + b
                if q < self.nj:
                    i = r * self.nj + q
                    for c in ti.static(range(3)):
                        self.st.x[i][c] = self.X[s][c][r + HALO, b + HALO][l]
                        self.st.v[i][c] = self.V[s][c][r + HALO, b + HALO][l]

    def substeps(self, count, h, serial=False, prime=False):
        """count substeps of h from the scene's state back into it, in one launch: serial (one thread), or the
        flow (flow.py: every thread of Taichi's pool, bands of rows claimed in order).
        prime (verlet): first take the acceleration its next step reuses, at the state as it now is."""
        self.pack()
        if prime and self.kind == methods.VERLET:
            self._prime()
        if serial:
            self._frame(count, h)
        else:
            self.flow.run(self, count * self.passes, h)
        self.unpack(0 if self.in_place else count % 2)

    @ti.kernel
    def _prime(self):
        ti.loop_config(serialize=self.small)
        for r, b in ti.ndrange(self.ni, self.seg):
            self.prime_at(r, b)

    @ti.kernel
    def _frame(self, count: ti.i32, h: float):
        """count substeps in one serial launch, alternating between the copies."""
        ti.loop_config(serialize=True)
        for n in range(count):
            if ti.static(self.in_place):
                self._sweep(0, h)
            elif n % 2 == 0:
                self._sweep(0, h)
            else:
                self._sweep(1, h)

    @ti.func
    def band_pass(self, g, r, h):
        """Pass g of a frame (flow.py) over row r: pass g % passes of substep g // passes, from its copy."""
        n, p = g // self.passes, g % self.passes
        for b in range(self.seg):
            for pp in ti.static(range(self.passes)):
                if p == pp:
                    if ti.static(self.in_place):
                        self.run_pass(pp, 0, r, b, h)
                    elif n % 2 == 0:
                        self.run_pass(pp, 0, r, b, h)
                    else:
                        self.run_pass(pp, 1, r, b, h)

    @ti.func
    def _sweep(self, s: ti.template(), h):
        """One serial substep. A pass reads its neighbours' results of the pass before, so each pass sweeps the
        whole net."""
        for p in ti.static(range(self.passes)):
            for r, b in ti.ndrange(self.ni, self.seg):
                self.run_pass(p, s, r, b, h)

    # ---- the layout (passes.py): a block's components --------------------------------------------------
    @ti.func
    def comps(self, F: ti.template(), r, b):
        return [F[a][r + HALO, b + HALO] for a in ti.static(range(3))]

    @ti.func
    def put(self, F: ti.template(), r, b, values: ti.template()):
        self._store(F, r + HALO, b, values, 1)

    @ti.func
    def keep(self, F: ti.template(), r, b, values: ti.template()):
        for a in ti.static(range(3)):
            F[a][r + HALO, b + HALO] = values[a]

    @ti.func
    def accel_at(self, X: ti.template(), V: ti.template(), r, b):
        return self._accel(X, V, r + HALO, b + HALO)

    @ti.func
    def _accel(self, X: ti.template(), V: ti.template(), R, B):
        """The acceleration of block (R, B) at the state (X, V): the springs' sum, then Model.accel_of; zero for
        pinned knots, as Model.accel."""
        md = self.md
        x = [X[a][R, B] for a in ti.static(range(3))]
        v = [V[a][R, B] for a in ti.static(range(3))]
        f = self._springs(X, V, R, B, x, v)
        acc = md.accel_of(f, v)
        free = self.P[R, B] == 0
        return [ti.select(free, acc[a], 0.0) for a in ti.static(range(3))]

    @ti.func
    def _springs(self, X: ti.template(), V: ti.template(), R, B, x, v):
        """The springs' force on block (R, B), each from both ends."""
        md = self.md
        f = [x[0] * 0, x[0] * 0, x[0] * 0]
        for o in ti.static(md.stencil):  # the order of Model.spring_sum, so sums round alike
            ok = self.E[R + o[0], B + o[1]] != 0  # a mask, not a branch: one basic block to vectorise
            d = [x[a] - X[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
            w = [v[a] - V[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
            fs = forces.spring(d, w, ok, md.k[None], o[2], md.c[None], md.damped, md.axial)
            for a in ti.static(range(3)):
                f[a] += fs[a]
        return f

    @ti.func
    def finish(self, s: ti.template(), r, b, x0: ti.template(), xn: ti.template(), vn: ti.template()):
        """Model.settle_parts on a block (its lanes' pins as the mask), into copy to(s)."""
        x, v = self.md.settle_parts(self.P[r + HALO, b + HALO] == 0, x0, xn, vn)
        t = ti.static(self.to(s))
        self._store(self.X[t] + self.V[t], r + HALO, b, x + v, 1)
