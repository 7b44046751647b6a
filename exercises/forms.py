"""Known forms of one step: the handout's answer and the mistakes students make, all from the NumPy answer key
in sim/reference.py. The checker runs one step of the submission from a random state and asks which form it is.
"""

import math
from dataclasses import dataclass

import numpy as np

from sim.reference import SpringModel, step

METHODS = ("semi-implicit-euler", "explicit-euler", "heun-seed", "heun", "midpoint", "rk4")


@dataclass(frozen=True)
class Form:
    force: str  # "handout" or the name of a mistake in the forces
    method: str  # an integrator name, or "moved-in-loop"


class Forces:
    """The handout's forces for a scene, with named mistakes."""

    def __init__(self, springs, n, k, c, m, g, damper):
        self.springs, self.n = springs, n
        self.k, self.c, self.m, self.g, self.damper = k, c, m, np.asarray(g, float), damper

    def model(self, variant="handout"):
        """(accel function (x, v, pinned) -> a) for a force variant."""
        springs, k, c, g, damper = self.springs, self.k, self.c, self.g, self.damper
        if variant == "wrong-sign":
            k = -k
        elif variant == "no-gravity":
            g = 0 * g
        elif variant == "gravity-up":
            g = -g
        elif variant == "no-damper":
            damper = None
        elif variant == "axial-damper":
            damper = "axial"
        elif variant == "shear-rest-h":
            springs = springs.copy()
            springs[:, 2] = np.where(np.isclose(springs[:, 2], math.sqrt(2) * self._h()), self._h(), springs[:, 2])
        elif variant in ("no-bending", "no-shear", "structural-only"):
            drop = {"no-bending": (2.0,), "no-shear": (math.sqrt(2),), "structural-only": (2.0, math.sqrt(2))}
            keep = ~np.any([np.isclose(springs[:, 2], f * self._h()) for f in drop[variant]], axis=0)
            springs = springs[keep]
        base = SpringModel(
            springs,
            k,
            c if variant != "absolute-damper" else 0.0,
            self.m,
            g,
            damper if variant != "absolute-damper" else None,
        )
        degree = np.bincount(springs[:, :2].astype(int).ravel(), minlength=self.n).astype(float)
        ends = np.flatnonzero(degree == 1)

        def accel(x, v, pinned):
            a = base.accel(x, v, pinned)
            if variant == "absolute-damper":  # -c·v_i once per spring at i, instead of -c(v_i - v_j)
                a -= (c * degree / self.m)[:, None] * v
            elif variant == "ends-no-force":
                a[ends] = 0.0
            elif variant == "ends-gravity-only":
                a[ends] = g
            if pinned is not None:
                a[pinned] = 0.0
            return a

        return accel

    def _h(self):
        return float(np.min(self.springs[:, 2]))


def one_step(forces, form, x, v, h, pinned):
    accel = forces.model(form.force)
    if form.method == "moved-in-loop":
        return _moved_in_loop(accel, x, v, h, pinned)
    return step(form.method, x, v, lambda xx, vv: accel(xx, vv, pinned), h, pinned)


def _moved_in_loop(accel, x, v, h, pinned):
    """Each point moved right after its own force, before the next point's force (one loop, in index order)."""
    x, v = x.copy(), v.copy()
    for i in range(len(x)):
        if pinned[i]:
            continue
        a = accel(x, v, pinned)[i]
        v[i] = v[i] + h * a
        x[i] = x[i] + h * v[i]
    return x, v


def identify(forces, forms, x0, v0, x1, v1, h, pinned):
    """The form whose one step is nearest the submission's, and that distance relative to the motion."""
    scale = max(np.abs(x0).max(), 1.0)
    best, best_err = None, math.inf
    for form in forms:
        xn, vn = one_step(forces, form, x0, v0, h, pinned)
        err = max(np.abs(xn - x1).max() / scale, np.abs(vn - v1).max() / max(np.abs(vn).max(), 1.0))
        if err < best_err:
            best, best_err = form, err
    return best, best_err
