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


def axis(cfg):
    """The direction along which the free knots' mean velocity times the period (the scene's sums add it up each
    launch, sim/facade/sums.py): for the one spring, its start direction, along which the handout's start swings
    p1 (through p0 and back); else gravity's (the lowest mode's bounce), or y without gravity."""
    if one_spring(cfg):
        free = int(np.setdiff1d(np.arange(cfg.active), cfg.fixed_indices)[0])
        start = topology.start_positions(cfg)
        d = start[free] - start[int(cfg.fixed_indices[0])]
    else:
        d = np.asarray(cfg.g, float)
    norm = float(np.linalg.norm(d))
    return d / norm if norm > 0 else np.eye(cfg.dim)[1]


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
