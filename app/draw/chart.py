"""The energy chart on the canvas (app/window/energy.py holds its data): a strip of the last frames at the bottom
right of the free area, the main scene's kinetic, spring and gravitational energy, the energy its dampers took
out and its total, and in a duel the second scene's total in its own colour. Drawn on the canvas, so that a
screenshot (--screenshot) and a recording have it; the legend is imgui's, beside it (app/window/panel.py).

Kept cheap, for the window's frame rate with the chart on (docs/window.md): each curve is drawn through at most
POINTS of its samples, all lines are one lines call on one buffer of segment ends (GGUI's indexed lines cost
several times as much on lavapipe), its colours are uploaded again only while the chart fills, and there is no
filled background (a triangles call of its own)."""

import numpy as np

from .colours import BLACK
from .colours import DUEL as ORANGE

PARTS = (  # (column, colour, the legend's words)
    ("kinetic", (0.85, 0.1, 0.1), "kinetic"),
    ("spring", (0.1, 0.6, 0.2), "spring"),
    ("gravity", (0.15, 0.35, 0.9), "gravity"),
    ("taken", (0.55, 0.35, 0.2), "taken by dampers"),
)
COLUMNS = ("t", "kinetic", "spring", "gravity", "taken", "total")  # a sample's values (app/window/energy.py)
GREY = (0.6, 0.6, 0.6)
BOX = (0.02, 0.02, 0.72, 0.30)  # x0, y0, x1, y1 of the chart: x in the free area's width, y in the window's
ZERO = 1.0 / 3.0  # energy 0 a third of the way up: energies are mostly positive, gravity's may not be
LEGEND_X = (0.73, 0.99)  # the legend's window at the chart's right, in the free area's width
POINTS = 100  # a curve's points at most (the chart is a few hundred pixels wide)
EVERY = 3  # window frames between two uploads of the curves at most, while samples come (Chart.add)
CURVES = 6  # four parts and two totals
# segment ends of the frame (as fractions of the box), then the zero line's two (placed in add())
FRAME = ((0, 0), (1, 0), (1, 0), (1, 1), (1, 1), (0, 1), (0, 1), (0, 0), (0, 0), (1, 0))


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
    """The chart's buffer of segment ends: the frame, the zero line and the curves (POINTS each)."""

    def __init__(self, samples):
        import taichi as ti  # here, not at the top: the window's controls read COLUMNS, and doctor imports them

        from sim import runtime

        self.samples = samples
        self.most = len(FRAME) + 2 * CURVES * (POINTS - 1)
        self.fields = runtime.FieldSet()
        self.verts = self.fields.vector(2, ti.f32, self.most)
        self.colors = self.fields.vector(3, ti.f32, self.most)
        self.fields.finalize()
        self._counts = None  # the segments of each line the colours were uploaded for
        self._calls, self._uploaded, self._drawn = 0, 0, None  # add()'s calls; the last upload's, and what it drew

    def add(self, canvas, log, left_frac, height_px):
        """Queue the chart of `log` (an EnergyLog) on the canvas. Its curves are worked out and uploaded again at
        most every EVERY calls while the samples only grow (each point stands for a few samples anyway: POINTS of
        SAMPLES); at once when the chart's scenes, scale or place change, or the scene resets."""
        first = log.series[0] if log.series else None
        if first is None or not first.n:
            return
        self._calls += 1
        what = (tuple(id(s) for s in log.series), log.scale(), left_frac)
        same = self._drawn is not None and self._drawn[0] == what and first.frame >= self._drawn[1]  # no reset
        if not (same and (first.frame == self._drawn[1] or self._calls - self._uploaded < EVERY)):
            self._upload(log, first, left_frac)
            self._drawn, self._uploaded = (what, first.frame), self._calls
        canvas.lines(self.verts, width=2.0 / height_px, per_vertex_color=self.colors)

    def _upload(self, log, first, left_frac):
        """The frame, the zero line and each curve's segment ends into the buffer (colours while the chart fills)."""
        x0, y0, x1, y1 = box(left_frac)
        zero, span = y0 + ZERO * (y1 - y0), (1.0 - ZERO) * (y1 - y0)  # energy 0, and the scale's height
        parts = first.window()[:, [COLUMNS.index(name) for name, _, _ in PARTS] + [COLUMNS.index("total")]]
        totals = [s.window()[:, COLUMNS.index("total")] for s in log.series[1:2]]
        ys = np.column_stack([parts, *totals]) if totals and len(totals[0]) == len(parts) else parts
        at = np.unique(np.linspace(0, len(ys) - 1, min(len(ys), POINTS)).astype(int))
        xs = x0 + (x1 - x0) * at / (self.samples - 1)
        ys = zero + span * np.clip(ys[at] / log.scale(), -ZERO / (1.0 - ZERO), 1.0)  # (points, curves)
        curves = np.stack([np.broadcast_to(xs[:, None], ys.shape), ys], axis=2)  # (points, curves, 2)
        ends = np.stack([curves[:-1], curves[1:]], axis=2).transpose(1, 0, 2, 3).reshape(-1, 2)
        v = np.full((self.most, 2), -1.0, np.float32)  # unused ends: off the canvas
        v[: len(FRAME)] = [(x0 + f * (x1 - x0), y0 + g * (y1 - y0)) for f, g in FRAME]
        v[len(FRAME) - 2 : len(FRAME)] = [(x0, zero), (x1, zero)]
        v[len(FRAME) : len(FRAME) + len(ends)] = ends
        self.verts.from_numpy(v)
        if self._counts != ys.shape:  # the colours change only while the chart fills
            c = np.zeros((self.most, 3), np.float32)
            c[: len(FRAME)] = GREY
            each = [colour for _, colour, _ in PARTS] + [BLACK, ORANGE][: ys.shape[1] - len(PARTS)]
            c[len(FRAME) : len(FRAME) + len(ends)] = np.repeat(each, 2 * (ys.shape[0] - 1), axis=0)
            self.colors.from_numpy(c)
            self._counts = ys.shape

    def destroy(self):
        self.fields.destroy()
