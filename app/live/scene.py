"""LiveScene: a scene whose frames come from a student's update() in its child (app/live/child.py), through the
Student's Link (app/live/student.py)."""

import time

import numpy as np

from sim.facade.scene import Scene
from sim.step import plan as plans


class LiveScene(Scene):
    """A scene whose frames are the student's update() in its child; energy, health and drawing are the app's.

    In the window, the next frame is asked for as soon as this one is in, so the child works while the window
    draws; what the mouse did meanwhile (a knot placed, pinned or freed) wins over the answer for those knots.
    blocking (render): each frame is asked for and waited for in turn."""

    def __init__(self, cfg, student, blocking=False):
        self.student, self.blocking, self._touched = student, blocking, set()
        self._keep, self._measured = False, None  # save() asked for; measure() of the state as it is
        super().__init__(cfg, plans.Plan(plans.KNOTS, plans.SERIAL, plans.small(cfg.knots), "the student's update()"))

    # a frame's answer comes in one launch (Scene.take): the copy that save() asks for, x and v, and the sums that
    # health() and energy() read until the state changes (each change below forgets them)
    def save(self):
        self._keep = True  # until the next frame is taken, the state is the one kept

    def measure(self):
        if self._measured is None:
            self._measured = super().measure()
        return self._measured

    def retune(self, cfg, replan=True):
        self._measured = None
        super().retune(cfg, replan)
        self.student.retune(cfg)

    def set_params(self, k=None, c=None, m=None, g=None, l0=None):
        self._measured = None
        super().set_params(k, c, m, g, l0)

    def energies(self, frames):
        out = super().energies(frames)
        self._measured = None
        return out

    # the state replaced whole: an answer on its way is for a state that is gone
    def reset(self):
        self.student.link.forget()
        self._measured = None
        super().reset()

    def set_state(self, x, v, pin=None):
        self.student.link.forget()
        self._measured = None
        super().set_state(x, v, pin)

    def restore(self):
        self.student.link.forget()
        self._measured = None
        if not self._keep:  # a frame was taken since save(): back to the copy it kept
            super().restore()

    # one knot changed by the mouse: it keeps the change when the answer comes
    def place(self, i, p):
        self._measured = None
        super().place(i, p)
        self._touched.add(i)

    def set_pin(self, i, value):
        self._measured = None
        super().set_pin(i, value)
        self._touched.add(i)

    def state_out(self):
        """x, v (f64) and fixed as the window holds them now, in one launch."""
        return self.state_and_pins(np.float64)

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
            self._measured, self._keep = self.take(x, v, self._keep), False
            self.frame += 1
            self.time += self.dt
            if not self.blocking:
                self._ask(merged)  # the next frame, worked out while the window draws this one
        self.student.link.times["exchange"].append(time.perf_counter() - start)
