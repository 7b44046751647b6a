"""The scene's state in and out of NumPy, and kept for a restore: each a launch of its own (Taichi's from_numpy and
to_numpy cost a kernel per field, each built by the front end, and compiled or read from the cache, in every
scene). Scene derives from Exchange; its fields x, v, pin and the copy _saved are the scene's (scene.py)."""

import numpy as np
import taichi as ti

from .. import runtime
from ..frontend import data_oriented


@data_oriented
class Exchange:
    def set_state(self, x, v, pin=None):
        """The positions and velocities (and with `pin`, each knot's pin), in one launch."""
        dtype = runtime.np_real()
        xa, va = (np.ascontiguousarray(a, dtype=dtype) for a in (x, v))
        pins = pin is not None
        self._put(xa, va, np.ascontiguousarray(pin, dtype=np.int32) if pins else self._no_pins, pins)
        self.primed = False

    def place(self, i, p):
        """Put knot i at p (the mouse holding it)."""
        self.x[i] = p
        self.primed = False

    def state(self):
        x, v, _ = self.state_and_pins()
        return x, v

    def pinned(self):
        return self.state_and_pins()[2] != 0

    def state_and_pins(self, dtype=None):
        """x, v (in `dtype`, else the scene's precision) and each knot's pin, in one launch."""
        dtype = dtype or runtime.np_real()
        x, v = np.empty((self.n, self.cfg.dim), dtype), np.empty((self.n, self.cfg.dim), dtype)
        pin = np.empty(self.n, np.int32)
        self._get(x, v, pin)
        return x, v, pin

    def set_pin(self, i, value):
        """value: FREE, FIXED or HELD (model.py); a pinned knot's velocity is zeroed."""
        self.pin[i] = value
        if value:
            self.v[i] = [0.0] * self.cfg.dim
        self.primed = False

    def save(self):
        """Keep a copy of the state on the device (the window restores it after a divergence)."""
        self._copy(self.states[0], self._saved)

    def restore(self):
        self._copy(self._saved, self.states[0])
        self.primed = False

    @ti.kernel
    def _put(self, xa: ti.types.ndarray(), va: ti.types.ndarray(), pa: ti.types.ndarray(), pins: ti.i32):
        ti.loop_config(serialize=True)  # a copy: waking the thread pool costs more
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                self.x[i][d] = ti.cast(xa[i, d], self.x.dtype)
                self.v[i][d] = ti.cast(va[i, d], self.v.dtype)
            if pins:
                self.pin[i] = pa[i]

    def take(self, x, v, keep):
        """A frame worked out elsewhere (a student's child): with `keep`, the state as it is now kept for
        restore(); then x and v (f64, as they came) taken in, and the new state measured, in one launch.
        Returns what measure() would."""
        return self.measured(self._take(x, v, int(keep)))

    @ti.kernel
    def _take(self, xa: ti.types.ndarray(), va: ti.types.ndarray(), keep: ti.i32) -> ti.types.vector(8, ti.f64):
        ti.loop_config(serialize=True)  # a copy: waking the thread pool costs more
        for i in range(self.n):
            if keep:
                self._saved.x[i], self._saved.v[i] = self.x[i], self.v[i]
            for d in ti.static(range(self.cfg.dim)):
                self.x[i][d] = ti.cast(xa[i, d], self.x.dtype)
                self.v[i][d] = ti.cast(va[i, d], self.v.dtype)
        return self._sums()

    @ti.kernel
    def _get(self, xa: ti.types.ndarray(), va: ti.types.ndarray(), pa: ti.types.ndarray()):
        ti.loop_config(serialize=True)
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                xa[i, d] = self.x[i][d]
                va[i, d] = self.v[i][d]
            pa[i] = self.pin[i]

    @ti.kernel
    def _copy(self, src: ti.template(), dst: ti.template()):
        ti.loop_config(serialize=self.serial)
        for i in range(self.n):
            dst.x[i] = src.x[i]
            dst.v[i] = src.v[i]
