"""A force term on a knot is one class in sim/physics/terms.py: a term added at run time (in a child process, since it
changes what every kernel compiles) is in the per-knot step, the lanes, the implicit step's matrix, the meter and
the NumPy answer key, with nothing else changed."""

import math
import os
import subprocess
import sys

from conftest import ROOT

BREEZE = """
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np
from sim import build, runtime
from sim.physics import terms
from sim.step import plan as plans
from sim.twins.reference import SpringModel
from sim.facade.scene import Scene

U, RATE = np.array([0.3, 0.0, -0.2]), 0.7


class Breeze:  # a = RATE (U - v): drag towards a wind of velocity U
    @staticmethod
    def on(cfg):
        return True

    @staticmethod
    def fields(md, fs, real):
        md.breeze = fs.scalar(real)

    @staticmethod
    def set(md, cfg, over):
        md.breeze[None] = RATE

    @staticmethod
    @terms.taichi_func
    def accel(md, v):
        return [md.breeze[None] * (U[a] - v[a]) for a in range(len(v))]

    @staticmethod
    @terms.taichi_func
    def damping(md, w):
        return md.breeze[None] * w

    energy = None

    @staticmethod
    def numpy(p, v):
        return RATE * (U - v)


PLAIN = terms.KNOT_TERMS
terms.KNOT_TERMS = PLAIN + (Breeze,)
runtime.init("cpu", "f64")
rng = np.random.default_rng(7)
for method, layout in (("heun", "knots"), ("semi-implicit-euler", "lanes"), ("backward-euler", "knots")):
    cfg = build("8", settings=dict(integrator=method, precision="f64", arch="cpu", c="0.5"))
    sc = Scene(cfg, plans.forced(cfg, layout, plans.SERIAL))
    x, v = sc.state()
    implicit = method == "backward-euler"  # every spring stretched: its clamped stiffness is the exact Jacobian
    x, v = (1.1 * x if implicit else x) + rng.normal(0, 0.01 if implicit else 0.1, x.shape), rng.normal(0, 1, x.shape)
    pinned = sc.pinned()
    v[pinned] = 0
    sc.set_state(x, v)
    frames = 1 if implicit else 3
    sc.advance(frames)
    want = SpringModel.of(cfg).steps(method, x, v, sc.h, frames * sc.substeps, pinned)
    with_terms, terms.KNOT_TERMS = terms.KNOT_TERMS, PLAIN  # the answer key without the breeze
    plain = SpringModel.of(cfg).steps(method, x, v, sc.h, frames * sc.substeps, pinned)
    terms.KNOT_TERMS = with_terms
    got = sc.state()[1]
    print(method, layout, np.abs(got - want[1]).max(), np.abs(got - plain[1]).max())
cfg = build("8", settings=dict(precision="f64", arch="cpu", c="0", g="0,0,0"))
v = rng.normal(0, 1, (cfg.knots, 3))
for name in ("with", "without"):  # the meter of an undamped net, with the breeze's damping and without it
    terms.KNOT_TERMS = PLAIN + (Breeze,) if name == "with" else PLAIN
    sc = Scene(cfg)
    sc.set_state(sc.state()[0], v * ~sc.pinned()[:, None])
    print("meter", name, sc.meter.estimate(cfg).stable_dt, sc.energy())
"""


def test_a_knot_term_added_in_one_place_reaches_every_reader(tmp_path):
    script = tmp_path / "breeze.py"
    script.write_text(BREEZE)
    run = subprocess.run([sys.executable, str(script), ROOT], capture_output=True, text=True, timeout=600,
                         env=dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0"))  # fmt: skip
    assert run.returncode == 0, run.stderr[-2000:]
    lines = [r for r in map(str.split, run.stdout.splitlines()) if r and r[0][0] != "["]  # not Taichi's banner
    rows = {tuple(r[:2]): [float(w) for w in r[2:]] for r in lines}
    for method, layout in (("heun", "knots"), ("semi-implicit-euler", "lanes"), ("backward-euler", "knots")):
        # the scene (per knot, on the lanes, implicit) follows the answer key with the breeze: the explicit steps to
        # rounding, the implicit one to its linear solve's tolerance; and the breeze changed the motion
        gap, gap_plain = rows[method, layout]
        assert gap < (1e-6 if method == "backward-euler" else 1e-9), (method, gap)
        assert gap_plain > 1e-3, (method, gap_plain)
    # the meter reads the breeze's damping (an undamped net's limit changes); it adds no energy term
    (dt_with, e_with), (dt_without, e_without) = rows["meter", "with"], rows["meter", "without"]
    assert math.isfinite(dt_with) and math.isfinite(dt_without) and dt_with != dt_without
    assert e_with == e_without
