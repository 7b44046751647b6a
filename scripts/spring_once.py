"""Each spring once (docs/performance.md, "What limits it"): the lanes with every spring evaluated by the knot that
owns it (towards +i/+j) into a buffer, which a second pass gathers with both signs. Half the spring arithmetic,
measured slower than evaluating from both ends, so it lives here and not in sim/.

The script first checks that the variant is the product's physics to rounding (f64, serial and the flow, against
the per-knot step), then times both evaluations on the 128² drape and a 256² net, serial lanes, in f32 (or f64
with `f64`): best of 5 frames after a warm-up, in knot-substeps per second.

    .venv/bin/python scripts/spring_once.py [f64]
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

import numpy as np  # noqa: E402

from sim import build, methods, runtime  # noqa: E402

if __name__ == "__main__":
    from script_args import words

    words(__doc__, "f64", "f64", most=1)
PRECISION = "f64" if "f64" in sys.argv[1:] else "f32"
runtime.init("cpu", PRECISION)
import taichi as ti  # noqa: E402

from sim.facade import scene as scene_module  # noqa: E402
from sim.physics import forces  # noqa: E402
from sim.step import plan as plans  # noqa: E402
from sim.step.lanes import HALO, Lanes  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lanes_speed import rate  # noqa: E402  (best of 5 frames after a warm-up, as the lanes' figures are timed)


@ti.data_oriented
class LanesOnce(Lanes):
    """The one-stage methods only: pass 0 fills the buffer S, pass 1 gathers it and advances."""

    def __init__(self, method, model, state, fs, small=False):
        super().__init__(method, model, state, fs, small=small)
        assert self.kind == methods.ONE_STAGE, "each spring once: the one-stage methods"
        self.passes = 2
        real = state.x.dtype
        # S[q][c][R, B]: component c of the force on knot (R, B) from its owned spring q (md.half[q]); the other
        # end gets minus it. Pad rows stay 0, and halo copies a lane over, like X
        self.S = [[fs.vector(self.L, real, self.shape) for _ in range(3)] for _ in model.half]

    @ti.func
    def _sweep(self, s: ti.template(), h):
        """Row r's owned springs reach rows r .. r + 2, so once they are done row r has all its forces and
        advances at once, while the rows it needs are in cache."""
        for r in range(self.ni):
            for b in range(self.seg):
                self._own(s, r, b)
            for b in range(self.seg):
                self._one_stage(s, r, b, h)

    @ti.func
    def run_pass(self, p: ti.template(), s: ti.template(), r, b, h):
        if ti.static(p == 0):
            self._own(s, r, b)
        else:
            self._one_stage(s, r, b, h)

    @ti.func
    def _own(self, s: ti.template(), r, b):
        """The forces of the springs that block b of row r owns, into S."""
        X, V = ti.static(self.X[s], self.V[s])
        md = self.md
        R, B = r + HALO, b + HALO
        x = [X[a][R, B] for a in ti.static(range(3))]
        v = [V[a][R, B] for a in ti.static(range(3))]
        here = self.E[R, B] != 0  # lanes past the row's end own no spring
        for q, o in ti.static(enumerate(md.half)):
            ok = here & (self.E[R + o[0], B + o[1]] != 0)
            d = [x[a] - X[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
            w = [v[a] - V[a][R + o[0], B + o[1]] for a in ti.static(range(3))]
            fs = forces.spring(d, w, ok, md.k[None], o[2], md.c[None], md.damped, md.axial)
            self._store(self.S[q], R, b, fs, 0)

    @ti.func
    def _springs(self, X: ti.template(), V: ti.template(), R, B, x, v):
        """Its own springs, and its neighbours' towards it, from the buffer."""
        f = [x[0] * 0, x[0] * 0, x[0] * 0]
        for q, o in ti.static(enumerate(self.md.half)):
            for a in ti.static(range(3)):
                f[a] += self.S[q][a][R, B] - self.S[q][a][R - o[0], B - o[1]]
        return f


def scene(cfg, layout, schedule, once=False):
    """A scene on a forced plan; with `once`, its lanes are LanesOnce."""
    product = scene_module.Lanes
    scene_module.Lanes = LanesOnce if once else product
    try:
        return scene_module.Scene(cfg, plans.forced(cfg, layout, schedule))
    finally:
        scene_module.Lanes = product


def agree():
    """The largest difference from the per-knot step after a frame, serial and the flow (relative to the largest
    coordinate, or 1)."""
    # the drape started inside its sphere, 19 columns (lanes past the row's end): contact with friction at once
    settings = dict(size="13,19", spacing=1 / 19, k=3e4 * 19, c=1e4 / 19, substeps="auto", height=0.29)
    cfg = build("drape", settings=dict(settings, precision=PRECISION, arch="cpu"))
    rng = np.random.default_rng(5)
    knots = scene(cfg, plans.KNOTS, plans.PARALLEL)
    x, v = knots.state()
    x = x + rng.normal(0.0, 0.05 * cfg.spacing, x.shape)
    v = rng.normal(0.0, 0.5 * cfg.spacing, v.shape)
    knots.set_state(x, v)
    knots.advance(1)
    xk, vk = knots.state()
    worst = 0.0
    for schedule in (plans.SERIAL, plans.FLOW):
        sc = scene(cfg, plans.LANES, schedule, once=True)
        sc.set_state(x, v)
        sc.advance(1)
        xo, vo = sc.state()
        worst = max(worst, float(np.abs(xo - xk).max()) / max(1.0, float(np.abs(xk).max())))
        worst = max(worst, float(np.abs(vo - vk).max()) / max(1.0, float(np.abs(vk).max())))
    return worst


def main():
    worst = agree()
    tolerance = 1e-9 if PRECISION == "f64" else 1e-4
    print(f"each spring once against the per-knot step, 13×19 drape: largest difference {worst:.2e}", flush=True)
    if not worst <= tolerance:
        sys.exit(f"spring_once.py: the variant differs from the product by {worst:.2e} (allowed {tolerance:g})")
    for task, settings in (("drape", {}), ("8", {"size": 256})):
        cfg = build(task, settings=dict(settings, precision=PRECISION, arch="cpu", substeps=20))
        for once in (False, True):
            got = rate(scene(cfg, plans.LANES, plans.SERIAL, once=once))
            print(
                f"{task:>5} {cfg.size[0]}² {'each spring once' if once else 'both ends':>16}: "
                f"{got / 1e6:6.1f} M knot-substeps/s",
                flush=True,
            )


if __name__ == "__main__":
    main()
