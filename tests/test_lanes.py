"""The large-net path (sim/step/lanes.py: L knots per iteration, SIMD) is the per-knot path's physics, to rounding."""

import os

import numpy as np
import pytest
from conftest import tier
from mutants import EVERY_TASK

from sim import build, methods
from sim.facade.scene import Scene
from sim.step import plan as plans

CASES = {
    # the drape's model: axial dashpot, air drag, sphere contact, all three spring kinds; 19 columns leave
    # lanes past the row's end
    "drape": ("drape", dict(size="13,19", spacing=1 / 19, k=3e4 * 19, c=1e4 / 19, substeps="auto")),
    # the drape started inside its sphere: contact with Coulomb friction from the first substep
    "drape-contact": (
        "drape",
        dict(size="13,19", spacing=1 / 19, k=3e4 * 19, c=1e4 / 19, substeps="auto", height=0.29),
    ),
    # the handout's net: relative damper, gravity, pinned corners
    "net-heun-seed": ("8", dict(size="17,16", integrator="heun-seed", substeps=4)),
    # the handout's 10×10 net itself: 3 columns a lane, the last lane holding one knot (f64: 4 lanes)
    "net-10x10": ("8", dict(substeps=2)),
    # the narrowest that fits: 2 columns a lane (the stencil's reach), the last lane's second past the row's end
    "net-7-wide": ("8", dict(size="6,7", fixed="corners", substeps=2)),
    # undamped, weightless, structural springs only, an odd number of substeps (the ping-pong ends on the copy)
    "undamped-euler": (
        "8",
        dict(size="5,33", integrator="explicit-euler", c=0, g="0,0,0", springs="structural", substeps=3),
    ),
}


def on(cfg, layout, schedule):
    """A scene on a path of the test's choosing."""
    return Scene(cfg, plans.forced(cfg, layout, schedule))


def _pair(task, settings, serial=False):
    """(the lanes, the per-knot parallel step) on one config."""
    cfg = build(task, settings=dict(settings, precision="f64", arch="cpu"))
    return on(cfg, plans.LANES, plans.SERIAL if serial else plans.FLOW), on(cfg, plans.KNOTS, plans.PARALLEL)


# the serial sweep is the flow's numbers bit for bit (test_the_flow_gives_the_serial_sweep_bit_for_bit): the
# per-knot step is its match on the drape's contact, the net's narrowest lanes and an odd number of substeps
# (every case with BIYON_EVERY_TASK=1)
SERIAL = list(CASES) if EVERY_TASK else ["drape-contact", "net-7-wide", "undamped-euler"]


@pytest.mark.parametrize(
    "case,serial",
    tier([(c, False) for c in CASES] + [(c, True) for c in SERIAL], {("undamped-euler", False)}, spread=True),
    ids=lambda v: v if isinstance(v, str) else ("serial" if v else "parallel"),
)
def test_lanes_match_the_per_knot_step(case, serial):
    task, settings = CASES[case]
    lanes, knots = _pair(task, settings, serial)
    assert lanes.lanes is not None and knots.lanes is None and not knots.serial
    rng = np.random.default_rng(7)
    x, v = lanes.state()
    spacing = lanes.cfg.spacing
    x = x + rng.normal(0.0, 0.05 * spacing, x.shape)  # stretched and sheared springs, not a flat rest state
    v = rng.normal(0.0, 0.5 * spacing, v.shape)
    for sc in (lanes, knots):
        sc.set_state(x, v)
        sc.set_pin(5, 1)  # fixed
        sc.set_pin(sc.n - 3, 2)  # held by the mouse
    for _ in range(3):
        lanes.advance(1)
        knots.advance(1)
    (xl, vl), (xk, vk) = lanes.state(), knots.state()
    assert np.abs(xl - x).max() > 1e-3 * spacing, "the net should have moved"
    np.testing.assert_allclose(xl, xk, rtol=0, atol=1e-11 * max(1.0, np.abs(xk).max()))
    np.testing.assert_allclose(vl, vk, rtol=0, atol=1e-9 * max(1.0, np.abs(vk).max()))
    for i in (5, lanes.n - 3):
        assert np.array_equal(xl[i], x[i]) and not vl[i].any(), "a pinned knot stays still"


EXPLICIT = [name for name, m in methods.METHODS.items() if m.kind != methods.IMPLICIT]
# each kind of pass on the lanes, the method that uses most of it: a one-stage step with both velocities in the
# position's (beta 1/2), RK stages with a weight of zero (midpoint) and with every tableau entry (Gill's), and
# verlet's kept acceleration. The others are RK stages or one-stage steps with other numbers, and run on the lanes
# in the tests around this one: forward Euler against the per-knot step (the undamped case), semi-implicit Euler
# too (the f32 child), heun against the serial sweep (the flow's child); BIYON_EVERY_TASK=1 runs every method here
PASS_KINDS = ("heun-seed", "midpoint", "rk-gill", "verlet")


@pytest.mark.parametrize("method", tier(EXPLICIT if EVERY_TASK else PASS_KINDS, {"midpoint"}))  # the cheapest RK
def test_every_explicit_method_on_the_lanes(method):
    """Each explicit method's kind of pass on the lanes (issue 14; PASS_KINDS, every method with
    BIYON_EVERY_TASK=1), as the flow, against its per-knot stages, on the drape's whole model (contact with
    friction, drag, the axial dashpot, a fixed and a held knot). The serial sweep is the flow's numbers bit for
    bit, shown on each kind of pass below (one stage, RK stages, verlet's two)."""
    task, settings = CASES["drape-contact"]
    cfg = build(task, settings=dict(settings, integrator=method, precision="f64", arch="cpu"))
    knots = on(cfg, plans.KNOTS, plans.PARALLEL)
    rng = np.random.default_rng(11)
    x, v = knots.state()
    x = x + rng.normal(0.0, 0.05 * cfg.spacing, x.shape)
    v = rng.normal(0.0, 0.5 * cfg.spacing, v.shape)
    runs = [knots, on(cfg, plans.LANES, plans.FLOW)]
    for sc in runs:
        sc.set_state(x, v)
        sc.set_pin(5, 1)
        sc.set_pin(sc.n - 3, 2)
        sc.advance(2)
        sc.set_state(*sc.state())  # a host change between frames (verlet re-primes its kept a)
        sc.advance(1)
    (xk, vk) = knots.state()
    assert np.abs(xk - x).max() > 1e-3 * cfg.spacing and np.abs(xk).max() < 10, "moved, and stayed finite"
    for sc in runs[1:]:
        assert sc.lanes is not None
        xl, vl = sc.state()
        np.testing.assert_allclose(xl, xk, rtol=0, atol=1e-11 * max(1.0, np.abs(xk).max()))
        np.testing.assert_allclose(vl, vk, rtol=0, atol=1e-9 * max(1.0, np.abs(vk).max()))


def test_pack_then_unpack_is_exact():
    lanes, _ = _pair(*CASES["drape"])
    rng = np.random.default_rng(3)
    x, v = rng.normal(size=(lanes.n, 3)), rng.normal(size=(lanes.n, 3))
    lanes.set_state(x, v)
    lanes.lanes.substeps(0, 0.0)
    xs, vs = lanes.state()
    assert np.array_equal(xs, x) and np.array_equal(vs, v)


def test_which_scenes_take_the_lanes():
    def chosen(task, **settings):  # the plan a Scene of it runs (test_the_drape_shares_... builds one)
        return plans.plan(build(task, settings=dict(settings, precision="f64", arch="cpu"))).lanes

    assert chosen("drape")  # 16384 knots, 62 substeps a frame (auto), explicit, on the CPU
    assert chosen("8", substeps=100)  # the 10×10 net with work to do (10000 knot-substeps a frame)
    assert not chosen("8")  # ... and at the handout's one substep a frame: the per-knot step, quick to compile
    assert not chosen("8", substeps="auto")  # auto plans one there (from the cheap bound, before a meter exists)
    assert chosen("8", size="128,128")  # 16384 knots take them at one substep
    assert chosen("8", size="6,7", fixed="corners", substeps=400)  # f64: 4 lanes of 2 columns, the narrowest
    assert not chosen("8", size="200,4", fixed="corners", substeps=400)  # ... 1 column a lane: too narrow
    assert chosen("drape", integrator="rk4")  # every explicit method
    assert not chosen("drape", integrator="backward-euler")  # the implicit solver keeps its own loops


def test_the_drape_shares_its_frames_among_the_cores(tmp_path, monkeypatch):
    """Above the crossing (machine.py; nothing measured here: the default) the lanes run the flow, below serial."""
    from sim import runtime
    from sim.step import machine

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert machine.serial_max_knots() == machine.DEFAULT_SERIAL_MAX_KNOTS < 128 * 128
    drape = Scene(build("drape", settings=dict(precision="f64", arch="cpu")))
    assert drape.lanes is not None and drape.serial == (runtime.threads() == 1)
    assert drape.plan == plans.plan(drape.cfg)
    assert Scene(build("8", settings=dict(substeps=100, precision="f64", arch="cpu"))).serial  # 100 knots: serial


def test_the_plan_reads_the_machine_and_says_why():
    """sim/step/plan.py is the one reader of the thresholds, the thread count and the crossing; its reason names
    them."""
    two = plans.Machine("cpu", 2, 2048)

    def on_two(task, here=two, **settings):
        return plans.plan(build(task, settings=dict(settings, precision="f64", arch="cpu")), here)

    drape = on_two("drape")
    assert (drape.layout, drape.schedule, drape.small) == ("lanes", "flow", False)
    assert "over the crossing, 2048 (the default)" in drape.reason
    measured = on_two("drape", here=plans.Machine("cpu", 2, 20000, measured=True))
    assert measured.schedule == "serial" and "at most the crossing, 20000 (measured by biyon bench --record)" in (
        measured.reason
    )
    alone = on_two("drape", here=plans.Machine("cpu", 1, 2048))  # a one-CPU affinity: threads would take turns
    assert (alone.layout, alone.schedule) == ("lanes", "serial") and alone.reason.endswith("one thread")
    gpu = on_two("drape", here=plans.Machine("cuda", 1, 2048))
    assert (gpu.layout, gpu.schedule) == ("knots", "parallel")
    net = on_two("8")
    assert (net.layout, net.schedule, net.small) == ("knots", "serial", True)
    assert (
        net.line()
        == "plan: knots, serial (100 knots, 100 knot-substeps a frame, under 8192 for the lanes; at most 4096: serial)"
    )
    big = on_two("8", size="100,100", integrator="backward-euler")  # the implicit solver keeps its own loops
    assert (big.layout, big.schedule, big.small) == ("knots", "parallel", False)
    narrow = on_two("8", size="200,4", fixed="corners", substeps=400)
    assert narrow.layout == "knots" and "rows of 4 are too short for the lanes" in narrow.reason
    assert on_two("6").line() == "plan: knots, serial (6 knots; at most 4096: serial)"
    with pytest.raises(ValueError, match="the lanes are for a net"):
        plans.forced(build("6"), plans.LANES, plans.SERIAL)
    with pytest.raises(ValueError, match="the flow is the lanes' schedule"):
        plans.forced(build("8"), plans.KNOTS, plans.FLOW)


def child_lines(code, *args, **env):
    """Run `code` in a Python child (a process of its own: its own threads or precision) with these arguments and
    environment variables; its stdout's lines, split into words. It must exit 0."""
    import subprocess
    import sys

    from conftest import ROOT

    run = subprocess.run([sys.executable, "-c", code, *args], cwd=ROOT, env=dict(os.environ, **env),
                         capture_output=True, text=True, timeout=600)  # fmt: skip
    assert run.returncode == 0, run.stderr[-2000:]
    return [line.split() for line in run.stdout.splitlines() if line.split()]


FLOW_CHILD = """
import sys
import numpy as np
from sim import build, runtime
from sim.step import plan as plans
from sim.facade.scene import Scene
runtime.init("cpu", "f64")
print("threads", runtime.threads())
settings = dict(size="13,19", spacing=1 / 19, k=3e4 * 19, c=1e4 / 19, substeps=9, height=0.29)
for method in sys.argv[1:]:
    cfg = build("drape", settings=dict(settings, integrator=method, precision="f64", arch="cpu"))
    flow, serial = (Scene(cfg, plans.forced(cfg, plans.LANES, s)) for s in (plans.FLOW, plans.SERIAL))
    rng = np.random.default_rng(11)
    x, v = flow.state()
    x = x + rng.normal(0.0, 0.05 * cfg.spacing, x.shape)
    v = rng.normal(0.0, 0.5 * cfg.spacing, v.shape)
    for sc in (flow, serial):
        sc.set_state(x, v)
        sc.advance(4)
    (xf, vf), (xs, vs) = flow.state(), serial.state()
    same = np.array_equal(xf, xs) and np.array_equal(vf, vs)
    print(method, flow.lanes.flow.bands, float(np.abs(xf - x).max() / cfg.spacing), same)
"""


@pytest.mark.skipif(len(os.sched_getaffinity(0)) < 2, reason="the flow's sharing needs two CPUs to share")
@pytest.mark.parametrize("methods", tier([("heun",), ("semi-implicit-euler", "verlet")], {("heun",)}), ids=str)
def test_the_flow_gives_the_serial_sweep_bit_for_bit(methods):
    """The flow's bands (pass g of a band after its neighbours' pass g - 1) change who computes a block, never
    what: the serial sweep's numbers exactly, over frames of many passes (heun: 2 a substep, verlet: drift, kick).
    Two threads, in a child: the suite's workers run one each (conftest.py), and one thread shares nothing."""
    lines = child_lines(FLOW_CHILD, *methods, TI_CPU_MAX_NUM_THREADS="2")
    assert ["threads", "2"] in lines
    rows = [r for r in lines if r[0] in methods]
    assert len(rows) == len(methods), lines
    for method, bands, moved, same in rows:
        assert int(bands) >= 3, "bands with neighbours on both sides"
        assert float(moved) > 1e-3 and same == "True", (method, moved, same)


F32_CHILD = """
import numpy as np
from sim import build
from sim.step import plan as plans
from sim.facade.scene import Scene
DRAPE = dict(size="13,21", spacing=1 / 21, k=3e4 * 21, c=1e4 / 21, substeps="auto", height=0.29)
for task, method, more in (("drape", "semi-implicit-euler", DRAPE), ("drape", "verlet", DRAPE),
                           ("8", "semi-implicit-euler", dict(substeps=4))):  # 10×10: 2 columns a lane, 3 empty
    cfg = build(task, settings=dict(more, integrator=method, precision="f32", arch="cpu"))
    knots = Scene(cfg, plans.forced(cfg, plans.KNOTS, plans.PARALLEL))
    lanes = Scene(cfg, plans.forced(cfg, plans.LANES, plans.SERIAL))
    assert lanes.lanes is not None and lanes.lanes.L == 8
    rng = np.random.default_rng(3)
    x, v = knots.state()
    x = (x + rng.normal(0.0, 0.05 * cfg.spacing, x.shape)).astype(np.float32)
    v = rng.normal(0.0, 0.5 * cfg.spacing, v.shape).astype(np.float32)
    for sc in (knots, lanes):
        sc.set_state(x, v)
        sc.set_pin(4, 1)
        sc.advance(2)
    (xk, vk), (xl, vl) = knots.state(), lanes.state()
    print(method, float(np.abs(xl - xk).max()), float(np.abs(vl - vk).max()), float(np.abs(xk - x).max()))
"""


@pytest.mark.slow
def test_the_f32_lanes_match_too():
    """The window's and the bench's precision: 8 lanes of f32 (the rest of the suite runs f64, 4 lanes), in a child
    process since a process has one precision. The layout on 8 lanes, through a one-stage method and verlet's kept
    fields, and on the 10×10 net (2 columns a lane, the last three lanes empty); not rk4, whose 8-lane kernels take
    84 s to compile cold (the f64 test above covers every method)."""
    rows = [r for r in child_lines(F32_CHILD) if r[0] in EXPLICIT]
    assert len(rows) == 3
    for _, dx, dv, moved in rows:
        assert float(moved) > 1e-4 and float(dx) <= 1e-6 and float(dv) <= 1e-4 * max(1.0, float(moved))
