"""The energy chart's data: each scene's energy by part (kinetic, spring, gravity), the energy its dampers and drag
have taken out, and the total, one sample a frame of the scene, since its last reset. The parts come from the
launch that the window's health check makes each frame (sim/facade/sums.py, Scene.parts); the chart draws them
(app/draw/chart.py)."""

import numpy as np

from ..draw.chart import COLUMNS

SAMPLES = 300  # the chart shows this many frames of the scenes, the newest at its right edge


class Series:
    """One scene's samples since its reset, as rows of COLUMNS (the last 2 × SAMPLES in a NumPy array), and the
    chart's fixed scale for them."""

    def __init__(self, scene):
        self.scene, self.frame = scene, None
        self.rows, self.n = np.empty((2 * SAMPLES, len(COLUMNS))), 0
        self.taken, self.power, self.scale = 0.0, 0.0, None

    def add(self, sc):
        """The scene's sample of this frame (once a frame; a frame counted back is a reset: start afresh)."""
        if sc.frame == self.frame:
            return
        if self.frame is not None and sc.frame < self.frame:
            self.__init__(sc)
        p = sc.parts()
        if self.n:  # what the dampers took since the last sample: their power, averaged over its ends
            self.taken += 0.5 * (self.power + p.damper_power) * (sc.time - self.rows[self.n - 1, 0])
        self.power, self.frame = p.damper_power, sc.frame
        total = p.kinetic + p.spring + p.gravity + self.taken
        if self.n == len(self.rows):  # full: keep the last SAMPLES
            self.rows[:SAMPLES] = self.rows[SAMPLES:]
            self.n = SAMPLES
        self.rows[self.n] = (sc.time, p.kinetic, p.spring, p.gravity, self.taken, total)
        self.n += 1
        if self.scale is None:  # fixed at the start: a total that climbs or falls leaves it visibly
            self.scale = 1.5 * max(float(np.max(np.abs(self.rows[0, 1:]))), 1e-12)

    def window(self):
        """The last SAMPLES rows, oldest first (a view: valid until the next add)."""
        return self.rows[max(0, self.n - SAMPLES) : self.n]

    def column(self, name):
        """The last SAMPLES values of one column, oldest first."""
        return self.window()[:, COLUMNS.index(name)].copy()


class EnergyLog:
    """The chart's data for the scenes on stage: a Series each, afresh when the scenes change or reset."""

    def __init__(self):
        self.shown = False  # the chart is drawn (the `e` key); the samples are kept either way
        self.series = []

    def record(self, scenes, fresh=False):
        """A sample of each scene's frame; fresh: after a reset or rebuild, measured anew (one launch each)
        rather than read from this frame's health check."""
        if fresh:
            for sc in scenes:
                sc.measure()
        same = [s.scene for s in self.series]
        same = len(same) == len(scenes) and all(a is b for a, b in zip(same, scenes, strict=True))
        if not same:  # another task, method or duel: a new chart
            self.series = [Series(sc) for sc in scenes]
        for s, sc in zip(self.series, scenes, strict=True):
            s.add(sc)

    def scale(self):
        """The energy at the chart's top (its zero a third of the way up): the main scene's, fixed at its reset."""
        return self.series[0].scale if self.series and self.series[0].scale else 1.0
