"""The period of a scene's motion: the one spring's own, 2π·√(m/k), and the period measured from the motion, the
time between the velocity's zero crossings (the window's panel). Changing dt or the method shifts the measured
one: it is read from the steps as they ran, not from the formula."""

import math

import numpy as np

from ..setup import topology

KEEP = 3  # the measured period is the mean of the last this many periods


def spring_period(k, m):
    """One mass on one spring with its other end fixed: 2π·√(m/k)."""
    return 2.0 * math.pi * math.sqrt(m / k) if k > 0 and m > 0 else math.inf


def one_spring(cfg):
    """Whether the scene is the handout's task 3: two knots, one spring, one end fixed."""
    return cfg.active == 2 and len(cfg.fixed_indices) == 1


class Signal:
    """The velocity whose zero crossings time the period, signal(x, v): the one spring's free end along the
    spring, the spring's direction kept on the side of its start (the handout's start swings p1 through p0, where
    the direction turns over); else the free knots' mean velocity along gravity (or along y without it), the
    lowest mode's bounce. What it needs of the config is worked out once."""

    def __init__(self, cfg):
        self.free = np.setdiff1d(np.arange(cfg.active), cfg.fixed_indices)
        self.one = one_spring(cfg)
        if self.one:
            self.i, self.j = int(self.free[0]), int(cfg.fixed_indices[0])
            start = topology.start_positions(cfg)
            self.d0 = start[self.i] - start[self.j]
        g = np.asarray(cfg.g, float)
        self.axis = g / np.linalg.norm(g) if np.linalg.norm(g) > 0 else np.eye(cfg.dim)[1]

    def __call__(self, x, v):
        if self.one:
            d = x[self.i] - x[self.j]
            e = d / max(float(np.linalg.norm(d)), 1e-30)
            return float(v[self.i] @ (e if e @ self.d0 >= 0 else -e))
        return float(v[self.free].mean(axis=0) @ self.axis) if len(self.free) else 0.0


class Crossings:
    """Upward zero crossings of a signal sampled at times t (linearly placed between samples); the period is the
    mean of the last KEEP intervals between them, None until two have come."""

    def __init__(self):
        self.last, self.times = None, []

    def add(self, t, s):
        if self.last is not None:
            t0, s0 = self.last
            if s0 < 0.0 <= s and s != s0:
                self.times.append(t0 + (t - t0) * (-s0) / (s - s0))
                del self.times[: -(KEEP + 1)]
        self.last = (t, s)

    @property
    def period(self):
        if len(self.times) < 2:
            return None
        return (self.times[-1] - self.times[0]) / (len(self.times) - 1)
