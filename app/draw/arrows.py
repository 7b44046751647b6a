"""Arrows on the knots (app/window/arrows.py gives them): a shaft and a two-stroke head each, projected by the
view and drawn on the canvas over the scene, in 2D and 3D alike, in the colour of the scene they belong to."""

import numpy as np
import taichi as ti

from sim import runtime

HEAD_PX, HEAD_ANGLE = 7.0, np.radians(25.0)
MOST_PX = 160.0  # an arrow is cut at this length on screen


class Arrows:
    def __init__(self, most):
        self.most = 6 * most  # three segments an arrow
        self.fields = runtime.FieldSet()
        self.verts = self.fields.vector(2, ti.f32, self.most)
        self.fields.finalize()

    def add(self, canvas, view, starts, vectors, colour):
        """Queue one scene's arrows; the tips' pixels (x right, y up), for --stats."""
        a = view.project(starts)
        b = view.project(starts + vectors)
        d = b - a
        length = np.linalg.norm(d, axis=1, keepdims=True)
        ok = np.isfinite(length[:, 0]) & (length[:, 0] > 1.0)
        a, d, length = a[ok], d[ok], length[ok]
        d = d * np.minimum(1.0, MOST_PX / length)
        tip = a + d
        unit = d / np.linalg.norm(d, axis=1, keepdims=True)
        c, s = np.cos(HEAD_ANGLE), np.sin(HEAD_ANGLE)
        back = -unit * HEAD_PX
        left = np.stack([c * back[:, 0] - s * back[:, 1], s * back[:, 0] + c * back[:, 1]], axis=1)
        right = np.stack([c * back[:, 0] + s * back[:, 1], -s * back[:, 0] + c * back[:, 1]], axis=1)
        segs = np.stack([a, tip, tip, tip + left, tip, tip + right], axis=1).reshape(-1, 2)
        out = np.full((self.most, 2), -1.0, np.float32)  # unused ends: off the canvas
        segs = segs[: self.most] / [view.width, view.height]
        out[: len(segs)] = segs
        self.verts.from_numpy(out)
        canvas.lines(self.verts, width=2.0 / view.height, color=tuple(colour))
        return tip

    def destroy(self):
        self.fields.destroy()
