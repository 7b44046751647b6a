"""The arrows' state: none, each knot's velocity, or the net force on it (the `a` key), and their scale: the
longest arrow a fifth of the scene's size, against the largest magnitude of the last second or so (it forgets
slowly), so that the arrows of one frame compare with each other and a motion that slows down shows shorter
arrows for a while. The drawing is app/draw/arrows.py."""

import numpy as np

MODES = (None, "velocity", "force")
MOST_KNOTS = 1000  # a larger scene (the drape) shows the arrows of every STRIDE-th knot a side
STRIDE = 8
FORGET = 0.97  # a frame: the scale's largest magnitude decays by this factor unless a larger one comes


class ArrowMode:
    def __init__(self):
        self.mode, self.scene, self.frame, self.peak = None, None, None, 0.0

    def next(self):
        self.mode = MODES[(MODES.index(self.mode) + 1) % len(MODES)]
        self.peak = 0.0

    def knots(self, sc):
        """The indices of the knots that get an arrow."""
        if sc.n <= MOST_KNOTS:
            return np.arange(sc.active)
        ni, nj = sc.cfg.size
        return (np.arange(0, ni, STRIDE)[:, None] * nj + np.arange(0, nj, STRIDE)[None, :]).ravel()

    def vectors(self, scenes):
        """[(starts, world vectors)] a scene, scaled to world lengths; [] when off or nothing moves yet."""
        if self.mode is None:
            return []
        main = scenes[0]
        if main is not self.scene or main.frame < (self.frame or 0):
            self.scene, self.peak = main, 0.0  # another scene, or a reset: a new scale
        moved, self.frame = main.frame != self.frame, main.frame
        out = []
        for sc in scenes:
            keep = self.knots(sc)
            x, v = sc.state()
            vec = v if self.mode == "velocity" else sc.forces()
            out.append((x[keep], vec[keep]))
        longest = float(np.max(np.linalg.norm(out[0][1], axis=1), initial=0.0))
        self.peak = max(longest, FORGET * self.peak if moved else self.peak)
        if not self.peak > 0:
            return []
        scale = 0.2 * max(float(np.max(np.ptp(out[0][0], axis=0))), 1e-9) / self.peak
        return [(x, scale * vec) for x, vec in out]
