"""The energy chart on the canvas (app/window/energy.py holds its data): a strip of the last frames at the bottom
right of the free area, the main scene's kinetic, spring and gravitational energy, the energy its dampers took
out and its total, and in a duel the second scene's total in its own colour. One lines call for all curves;
drawn on the canvas, so a screenshot (--screenshot) has it."""

import numpy as np
import taichi as ti

from sim import runtime

from .drawing import BLACK
from .drawing import DUEL as ORANGE

PARTS = (  # (column, colour, the legend's words)
    ("kinetic", (0.85, 0.1, 0.1), "kinetic"),
    ("spring", (0.1, 0.6, 0.2), "spring"),
    ("gravity", (0.15, 0.35, 0.9), "gravity"),
    ("taken", (0.55, 0.35, 0.2), "taken by dampers"),
)
GREY = (0.6, 0.6, 0.6)
BOX = (0.02, 0.02, 0.72, 0.30)  # x0, y0, x1, y1 of the chart: x in the free area's width, y in the window's
ZERO = 1.0 / 3.0  # energy 0 a third of the way up: energies are mostly positive, gravity's may not be
LEGEND_X = (0.73, 0.99)  # the legend's window at the chart's right, in the free area's width


def box(left_frac):
    """The chart's rectangle in canvas coordinates (y up), right of a panel `left_frac` of the window wide."""
    width = 1.0 - left_frac
    return left_frac + BOX[0] * width, BOX[1], left_frac + BOX[2] * width, BOX[3]


def legend_box(left_frac):
    """The legend's sub-window (x, y, width, height; GGUI's: top-left origin) beside the chart."""
    width = 1.0 - left_frac
    x0, x1 = (left_frac + f * width for f in LEGEND_X)
    return x0, 1.0 - BOX[3], x1 - x0, BOX[3] - BOX[1]


class Chart:
    """The chart's vertex buffers (fixed size: the curves of SAMPLES points, the frame and the zero line)."""

    def __init__(self, samples):
        self.samples = samples
        self.most = 2 * (6 * (samples - 1) + 5)  # segment ends: six curves, a frame of four and the zero line
        self.fields = runtime.FieldSet()
        self.verts = self.fields.vector(2, ti.f32, self.most)
        self.colors = self.fields.vector(3, ti.f32, self.most)
        self.back = self.fields.vector(2, ti.f32, 6)
        self.fields.finalize()
        self._box = None

    def add(self, canvas, log, left_frac, height_px):
        """Queue the chart of `log` (an EnergyLog) on the canvas."""
        if not log.series or not log.series[0].rows:
            return
        x0, y0, x1, y1 = b = box(left_frac)
        if self._box != b:  # a light background behind the curves: two triangles
            self.back.from_numpy(np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y0], [x1, y1], [x0, y1]], np.float32))
            self._box = b
        canvas.triangles(self.back, color=(0.96, 0.96, 0.96))
        zero, span = y0 + ZERO * (y1 - y0), (1.0 - ZERO) * (y1 - y0)  # energy 0, and the scale's height
        segs, cols = [], []

        def line(xs, ys, colour):
            pts = np.stack([xs, ys], axis=1)
            segs.append(np.stack([pts[:-1], pts[1:]], axis=1).reshape(-1, 2))
            cols.append(np.broadcast_to(colour, (2 * (len(pts) - 1), 3)))

        line(np.array([x0, x1, x1, x0, x0]), np.array([y0, y0, y1, y1, y0]), GREY)
        line(np.array([x0, x1]), np.array([zero, zero]), GREY)  # zero
        scale = log.scale()
        curves = [(log.series[0], name, colour) for name, colour, _ in PARTS]
        curves += [(s, "total", c) for s, c in zip(log.series, (BLACK, ORANGE), strict=False)]
        for series, name, colour in curves:
            ys = series.column(name)
            if len(ys) < 2:
                continue
            xs = x0 + (x1 - x0) * np.arange(len(ys)) / (self.samples - 1)
            line(xs, zero + span * np.clip(ys / scale, -ZERO / (1.0 - ZERO), 1.0), colour)
        v, c = np.concatenate(segs), np.concatenate(cols)
        out_v = np.full((self.most, 2), -1.0, np.float32)  # unused ends: off the canvas
        out_c = np.zeros((self.most, 3), np.float32)
        out_v[: len(v)], out_c[: len(c)] = v, c
        self.verts.from_numpy(out_v)
        self.colors.from_numpy(out_c)
        canvas.lines(self.verts, width=2.0 / height_px, per_vertex_color=self.colors)

    def destroy(self):
        self.fields.destroy()
