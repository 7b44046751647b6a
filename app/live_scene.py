"""LiveScene: a scene whose frames come from a student's update() in its child (app/live.py), through the
Student's Link (app/student.py)."""

import time

import numpy as np
import taichi as ti

from sim import plan as plans
from sim.scene import Scene


class LiveScene(Scene):
    """A scene whose frames are the student's update() in its child; energy, health and drawing are the app's.

    In the window, the next frame is asked for as soon as this one is in, so the child works while the window
    draws; what the mouse did meanwhile (a knot placed, pinned or freed) wins over the answer for those knots.
    blocking (render): each frame is asked for and waited for in turn."""

    def __init__(self, cfg, student, blocking=False):
        self.student, self.blocking, self._touched = student, blocking, set()
        super().__init__(cfg, plans.Plan(plans.KNOTS, plans.SERIAL, plans.small(cfg.knots), "the student's update()"))

    def retune(self, cfg, replan=True):
        super().retune(cfg, replan)
        self.student.retune(cfg)

    # the state replaced whole: an answer on its way is for a state that is gone
    def reset(self):
        self.student.link.forget()
        super().reset()

    def set_state(self, x, v):
        self.student.link.forget()
        super().set_state(x, v)

    def restore(self):
        self.student.link.forget()
        super().restore()

    # one knot changed by the mouse: it keeps the change when the answer comes
    def place(self, i, p):
        super().place(i, p)
        self._touched.add(i)

    def set_pin(self, i, value):
        super().set_pin(i, value)
        self._touched.add(i)

    def state_out(self):
        """x, v (f64) and fixed as the window holds them now, in one launch."""
        n, dim = self.n, self.cfg.dim
        x, v, pin = np.empty((n, dim)), np.empty((n, dim)), np.empty(n, np.int32)
        self._export(x, v, pin)
        return x, v, pin

    def _ask(self, state=None):
        """Ask for the next frame: "one frame more" when the child holds this state, else the state whole
        (`state`, when the caller has it already)."""
        if not self._touched and self.student.link.send_next():
            return  # the child goes on from its own copy: nothing to send
        state = state or self.state_out()
        self._touched.clear()
        self.student.link.send(*state)

    def advance(self, frames=1):
        start = time.perf_counter()
        for _ in range(frames):
            if not self.student.link.in_flight():
                self._ask()
            out = self.student.link.answer(self.blocking)
            if out is None:
                break  # the answer is late: the window draws the last state
            x, v = out
            merged = None
            if self._touched:  # the mouse's knots as they are now
                keep = sorted(self._touched)
                now_x, now_v, pin = self.state_out()
                x, v = x.copy(), v.copy()
                x[keep], v[keep] = now_x[keep], now_v[keep]
                merged = x, v, pin
            self._import(x, v)
            self.frame += 1
            self.time += self.dt
            if not self.blocking:
                self._ask(merged)  # the next frame, worked out while the window draws this one
        self.student.link.times["exchange"].append(time.perf_counter() - start)

    # the state out and in, in one launch each (to_numpy and from_numpy cost one per field)
    @ti.kernel
    def _export(self, xa: ti.types.ndarray(), va: ti.types.ndarray(), pa: ti.types.ndarray()):
        ti.loop_config(serialize=True)  # a few hundred knots: waking the thread pool costs more than the copy
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                xa[i, d] = ti.cast(self.x[i][d], ti.f64)
                va[i, d] = ti.cast(self.v[i][d], ti.f64)
            pa[i] = self.pin[i]

    @ti.kernel
    def _import(self, xa: ti.types.ndarray(), va: ti.types.ndarray()):
        ti.loop_config(serialize=True)
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                self.x[i][d] = ti.cast(xa[i, d], self.x.dtype)
                self.v[i][d] = ti.cast(va[i, d], self.v.dtype)
