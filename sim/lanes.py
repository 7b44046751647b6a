"""A large net's one-stage substeps on the CPU, L knots per loop iteration so that they run as SIMD.

Taichi's CPU backend runs one loop iteration per knot as scalar code. Here a net row of nj knots is cut into
L segments of S = ceil(nj / L) columns, and lane l of block b holds column l·S + b: each coordinate is a field
of L-lane vectors. A neighbour dj columns over is then the same lanes of block b + dj, so every neighbour
is one aligned vector load, and one iteration does the same arithmetic on L lanes, which LLVM's SLP
vectoriser turns into AVX instructions (see `biyon bench`). Two halo blocks at each end of a row hold the
neighbouring segments' columns (copies, a lane over), and two pad rows above and below keep row neighbours
inside the field; out-of-range neighbours are masked.

The physics is the per-knot step's, component by component, from the same functions: forces.spring (spring and
damper), Model.accel_of (gravity, drag), integrators.one_stage and forces.sphere_contact. The scene's state stays
the state of record: pack() copies it in before a frame's substeps, unpack() out after. Two copies of the lane
state are ping-ponged, and each block (halo copies included) has one writer, so no iteration reads what another
writes.
"""

import taichi as ti

from . import forces
from .integrators import one_stage

LANES = 8  # f32 × 8 = one AVX register
HALO = 2  # the stencil reaches two knots away (bending springs), along rows and columns


def fits(ni, nj):
    """Whether a net can be laid out in lanes: segments at least HALO columns long."""
    return nj >= HALO * LANES


@ti.data_oriented
class Lanes:
    def __init__(self, method, model, state, fs, once=False):
        self.method, self.md, self.st = method, model, state
        # once: each spring evaluated once a substep, by the knot that owns it (towards +i/+j), into a buffer that
        # a second pass gathers with both signs; else from both ends (twice the spring arithmetic, one pass)
        self.once = once
        self.ni, self.nj = model.ni, model.nj
        self.seg = -(-self.nj // LANES)  # S: columns per segment = data blocks per row
        shape = (self.ni + 2 * HALO, self.seg + 2 * HALO)
        real = state.x.dtype

        def coords():
            return [fs.vector(LANES, real, shape) for _ in range(3)]

        # copy s: X[s][c][r + HALO, b + HALO][l] is coordinate c of knot (r, l·S + b), b in -HALO .. S + HALO - 1
        self.X = (coords(), coords())
        self.V = (coords(), coords())
        self.P = fs.vector(LANES, ti.i32, shape)  # pin; 1 for lanes past the row's end (they never move)
        # 1 where a lane holds a knot (0 in pad rows, past the row's end and beyond the net's sides): a
        # neighbour's mask is a load, like its position, so LLVM cannot fold it differently lane by lane
        self.E = fs.vector(LANES, ti.i32, shape)
        # S[q][c][R, B]: component c of the force on knot (R, B) from its owned spring q (md.half[q]); the
        # other end gets minus it. Pad rows stay 0, and halo copies a lane over, like X
        self.S = [coords() for _ in model.half] if once else []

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
                    [values[a][(l - 1) % LANES] * ti.static(wrap if l == 0 else 1) for l in ti.static(range(LANES))]
                )
        if b < HALO:  # ... and the right halo of segment l - 1
            for a in ti.static(range(len(F))):
                F[a][R, b + self.seg + HALO] = ti.Vector(
                    [
                        values[a][(l + 1) % LANES] * ti.static(wrap if l == LANES - 1 else 1)
                        for l in ti.static(range(LANES))
                    ]
                )

    @ti.kernel
    def pack(self):
        """Scene x, v, pin → copy 0; which lanes hold knots → E."""
        for r, b in ti.ndrange(self.ni, self.seg):
            pin = ti.Vector([1] * LANES)
            there = ti.Vector([0] * LANES)
            x = [ti.Vector.zero(self.st.x.dtype, LANES) for _ in ti.static(range(3))]
            v = [ti.Vector.zero(self.st.x.dtype, LANES) for _ in ti.static(range(3))]
            for l in ti.static(range(LANES)):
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
        for r, b in ti.ndrange(self.ni, self.seg):
            for l in ti.static(range(LANES)):
                q = l * self.seg + b
                if q < self.nj:
                    i = r * self.nj + q
                    for c in ti.static(range(3)):
                        self.st.x[i][c] = self.X[s][c][r + HALO, b + HALO][l]
                        self.st.v[i][c] = self.V[s][c][r + HALO, b + HALO][l]

    def substeps(self, count, h, serial=False):
        """count substeps of h from the scene's state back into it: one parallel launch per substep, or
        (serial, for mid-sized nets) all of them in one launch, since a parallel loop's start costs ~0.1 ms."""
        self.pack()
        if serial:
            self._frame(count, h)
        else:
            for n in range(count):
                self._step(n % 2, h)
        self.unpack(count % 2)

    @ti.kernel
    def _step(self, s: ti.template(), h: float):
        """One substep from copy s into the other, in parallel over blocks (a pass for the owned springs
        first, when once)."""
        if ti.static(self.once):
            for r, b in ti.ndrange(self.ni, self.seg):
                self._own(s, r, b)
        for r, b in ti.ndrange(self.ni, self.seg):
            self._block(s, r, b, h)

    @ti.kernel
    def _frame(self, count: ti.i32, h: float):
        """count substeps in one serial launch, alternating between the copies."""
        ti.loop_config(serialize=True)
        for n in range(count):
            if n % 2 == 0:
                self._sweep(0, h)
            else:
                self._sweep(1, h)

    @ti.func
    def _sweep(self, s: ti.template(), h):
        """One serial substep, row by row. Row r's owned springs reach rows r .. r + 2, so once they are done
        row r has all its forces: it advances at once, while the rows it needs are still in cache."""
        for r in range(self.ni):
            if ti.static(self.once):
                for b in range(self.seg):
                    self._own(s, r, b)
            for b in range(self.seg):
                self._block(s, r, b, h)

    @ti.func
    def _own(self, s: ti.template(), r, b):
        """The forces of the springs that block b of row r owns (md.half, towards +i/+j), into S."""
        X, V = ti.static(self.X[s], self.V[s])
        md = self.md
        R, B = r + HALO, b + HALO
        x = [X[a][R, B] for a in ti.static(range(3))]
        v = [V[a][R, B] for a in ti.static(range(3))]
        here = self.E[R, B] != 0  # lanes past the row's end own no spring
        for q, o in ti.static(enumerate(md.half)):
            ok = here & (self.E[R + o[0], B + o[1]] != 0)
            d = [x[a] - X[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
            w = [v[a] - V[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
            fs = forces.spring(d, w, ok, md.k[None], o[2], md.c[None], md.damped, md.axial)
            self._store(self.S[q], R, b, fs, 0)

    @ti.func
    def _forces(self, s: ti.template(), R, B, x, v):
        """The sum of the spring forces on block (R, B) at copy s."""
        X, V = ti.static(self.X[s], self.V[s])
        md = self.md
        f = [x[0] * 0, x[0] * 0, x[0] * 0]
        if ti.static(self.once):
            for q, o in ti.static(enumerate(md.half)):  # its own springs, and its neighbours' towards it
                for a in ti.static(range(3)):
                    f[a] += self.S[q][a][R, B] - self.S[q][a][R - o[0], B - o[1]]
        else:
            for o in ti.static(md.stencil):  # the order of Model.spring_sum, so sums round alike
                ok = self.E[R + o[0], B + o[1]] != 0  # a mask, not a branch: one basic block to vectorise
                d = [x[a] - X[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
                w = [v[a] - V[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
                fs = forces.spring(d, w, ok, md.k[None], o[2], md.c[None], md.damped, md.axial)
                for a in ti.static(range(3)):
                    f[a] += fs[a]
        return f

    @ti.func
    def _block(self, s: ti.template(), r, b, h):
        """Advance the L knots of block b of row r from copy s into the other."""
        X, V, DX, DV = ti.static(self.X[s], self.V[s], self.X[1 - s], self.V[1 - s])
        md = self.md
        R, B = r + HALO, b + HALO
        x = [X[a][R, B] for a in ti.static(range(3))]
        v = [V[a][R, B] for a in ti.static(range(3))]
        f = self._forces(s, R, B, x, v)
        free = self.P[R, B] == 0
        acc = md.accel_of(f, v)
        xn, vn = [x[0], x[1], x[2]], [v[0], v[1], v[2]]
        for a in ti.static(range(3)):
            xn[a], vn[a] = one_stage(self.method, x[a], v[a], acc[a], h)
        if ti.static(md.contact):
            xc, vc = forces.sphere_contact(xn, vn, md.ball[0], md.friction)
            for a in ti.static(range(3)):
                xn[a], vn[a] = xc[a], vc[a]
        still = [ti.select(free, xn[a], x[a]) for a in ti.static(range(3))]  # pinned: still, zero velocity
        self._store(DX + DV, R, b, still + [ti.select(free, vn[a], 0.0) for a in ti.static(range(3))], 1)
