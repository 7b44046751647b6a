"""A scene's sums, from one launch: its energy (kinetic, spring, gravity), the power its dampers and drag take out,
its largest stretch and whether every coordinate is finite (the window's read-outs and energy chart, the health
check, the studies' energy records). Scene derives from Sums; its fields sums, bad, record and peak are the
scene's (scene.py)."""

from collections import namedtuple

import taichi as ti

from ..frontend import data_oriented
from ..physics import forces, terms
from ..setup.topology import FREE

# the last launch's energy by part, and the rate at which the dampers and air drag take energy out (W, ≥ 0);
# the sphere's friction is not in it (a velocity-level change at the contact, not a force)
# signal: the free knots' mean velocity along the period's axis, whose zero crossings time the period
Parts = namedtuple("Parts", "kinetic spring gravity damper_power signal")


@data_oriented
class Sums:
    def energy(self):
        """Kinetic + spring + gravity potential energy of the active knots."""
        return self.measure()[2]

    def forces(self):
        """The net force on each knot, m·a at the state as it is (fixed and held knots: 0): the window's arrows."""
        return self.m[None] * self.accel()

    def health(self):
        """(all coordinates finite, largest spring length / rest length)."""
        return self.measure()[:2]

    def measure(self):
        """(all coordinates finite, largest stretch, energy) from one launch."""
        return self.measured(self._measure())  # one launch that returns its sums: a field read costs a launch each

    def measured(self, s):
        """measure()'s answer from a launch's returned sums (_measure, Scene._take); its parts are kept for
        parts()."""
        # summed as Python floats: a diverged scene's terms overflow NumPy's f32 with a RuntimeWarning
        signal = float(s[6]) / float(s[7]) if s[7] > 0 else 0.0
        self.last_parts = Parts(float(s[0]), float(s[1]), float(s[2]), float(s[5]), signal)
        return s[4] == 0, float(s[3]), float(s[0]) + float(s[1]) + float(s[2])

    def parts(self):
        """The energy by part, the dampers' power and the period's signal (Parts) of the last measure(): the
        launch the window's health check made this frame, or a new one when none was made yet."""
        if getattr(self, "last_parts", None) is None:
            self.measure()
        return self.last_parts

    @ti.func
    def _spring_energy(self, i, j, rest):
        d = self.x[i] - self.x[j]
        length = d.norm()
        ti.atomic_add(self.sums[1], 0.5 * self.model.k[None] * (length - rest) ** 2)
        ti.atomic_max(self.sums[3], length / rest)
        if ti.static(self.model.damped):  # the damper's power: its force against the relative velocity
            dv = self.v[i] - self.v[j]
            ti.atomic_add(self.sums[4], dv.dot(forces.damping_times(d, self.model.c[None], dv, self.model.axial)))

    @ti.kernel
    def _measure(self) -> ti.types.vector(8, ti.f64):  # f64 whatever the fields: a sum read back whole
        return self._sums()

    @ti.func
    def _sums(self):
        """The state's sums and whether a coordinate is not finite, as one f64 vector (measured())."""
        self.bad[None] = 0
        self._sum()
        s = [self.sums[q] for q in ti.static(range(7))]
        return ti.Vector([s[0], s[1], s[2], s[3], self.bad[None], s[4], s[5], s[6]], ti.f64)

    @ti.kernel
    def _measure_into(self, q: ti.i32):
        self._record(q)

    @ti.kernel
    def _health(self, out: ti.types.ndarray(), start: ti.i32, n: ti.i32, reset: ti.i32) -> ti.types.vector(2, ti.f64):
        """energies(): record[:n] into out[start:], and (bad, peak) as they are; with `reset`, both cleared after.
        One launch: read from Python, each field (and to_numpy) would be a launch, and a kernel to compile, each."""
        ti.loop_config(serialize=True)
        for q in range(n):
            out[start + q] = self.record[q]
        seen = ti.Vector([ti.cast(self.bad[None], ti.f64), ti.cast(self.peak[None], ti.f64)])
        if reset:
            self.bad[None] = 0
            self.peak[None] = 0.0
        return seen

    @ti.func
    def _record(self, q):
        """energies(): the energy into record[q]; `bad` and `peak` keep what any frame of the run saw."""
        self._sum()
        self.record[q] = self.sums[0] + self.sums[1] + self.sums[2]
        ti.atomic_max(self.peak[None], self.sums[3])

    @ti.func
    def _sum(self):
        for q in ti.static(range(7)):  # unrolled: a top-level loop here would be a parallel launch
            self.sums[q] = 0.0
        # serial on the CPU at any size: two threads' atomic adds to the same sums cost more than the loop (measured
        # on the 128² drape: docs/performance.md)
        ti.loop_config(serialize=self.on_cpu)
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                if not (ti.abs(self.x[i][d]) < ti.math.inf and ti.abs(self.v[i][d]) < ti.math.inf):
                    self.bad[None] = 1
            if i < self.active:
                m = self.m[None]
                ti.atomic_add(self.sums[0], 0.5 * m * self.v[i].norm_sqr())
                if self.pin[i] == FREE:  # the period's signal: the free knots' velocity along the axis
                    ti.atomic_add(self.sums[5], self.v[i].dot(self.axis[0]))
                    ti.atomic_add(self.sums[6], 1.0)
                for term in ti.static(terms.on(self.model, "energy")):
                    ti.atomic_add(self.sums[2], term.energy(self.model, self.x[i], m))
                for term in ti.static(terms.on(self.model, "damping")):  # air drag's power: m v·(-∂a/∂v v)
                    ti.atomic_add(self.sums[4], m * self.v[i].dot(term.damping(self.model, self.v[i])))
                if ti.static(self.net):
                    r, q = i // self.model.nj, i % self.model.nj
                    for o in ti.static(self.model.half):
                        rr, qq = r + o[0], q + o[1]
                        if 0 <= rr < self.model.ni and 0 <= qq < self.model.nj:
                            self._spring_energy(i, rr * self.model.nj + qq, o[2])
                else:
                    if i + 1 < self.active:
                        self._spring_energy(i, i + 1, self.model.l0[None])
