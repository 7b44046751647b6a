"""The stability meter (sim/theory/meter.py): ω_max of the linearised scene at its state, its method's stable step, and
substeps=auto planned from them."""

import math

import numpy as np
import pytest
from conftest import scene, tier
from mutants import EVERY_TASK

from sim import methods as registry
from sim.theory import stability
from sim.twins import reference
from studies import energy_gain


def _dense(sc):
    """(∂a/∂x, ∂a/∂v) of the free coordinates at the scene's state, from the NumPy answer key."""
    x, v = sc.state()
    pinned = sc.pinned()
    model = reference.SpringModel.of(sc.cfg)
    free = ~pinned

    def accel(xf, vf):
        xx, vv = x.copy(), v.copy()
        xx[free], vv[free] = xf, vf
        return model.accel(xx, vv, pinned)[free]

    return reference.jacobians(accel, x[free], v[free])


def test_the_meter_finds_task_8s_highest_mode():
    """At task 8's start (at rest, every spring at its rest length), against the dense linearised net."""
    sc = scene(8)
    est = sc.estimate()
    jx, _ = _dense(sc)
    omega = math.sqrt(np.linalg.eigvalsh(-(jx + jx.T) / 2).max())
    assert est.source == "lanczos" and est.omega_max == pytest.approx(omega, rel=1e-3)
    assert omega == pytest.approx(53.63, abs=0.01)  # issue 13: the cheap bound said 84.9
    assert stability.estimate_bound(sc.cfg).stable_dt < 0.7 * est.stable_dt  # the bound is far too cautious


@pytest.mark.parametrize("method", tier(["semi-implicit-euler", "verlet", "heun-seed"], {"semi-implicit-euler"}))
def test_the_meter_agrees_with_the_dense_theory(method):
    """On a 6×6 net pulled out of shape (stretched springs: a transverse stiffness), against the exact linear
    theory of the dense linearised system (every mode, coupled). The RK methods' estimate is the pure-damping
    bound there, up to 11 % under the coupled theory (cautious): they are held to the measured limits below."""
    sc = scene(8, integrator=method, size="6x6", fixed="corners")
    x, v = sc.state()
    sc.set_state(x * [1.15, 1.0, 1.1], v)
    est = sc.estimate()
    jx, jv = _dense(sc)
    assert est.stable_dt == pytest.approx(stability.theory_limit(method, jx, jv), rel=0.02)


def test_forward_euler_on_task_8_meets_the_coupled_theory():
    """Forward Euler's limit on the net is set by the dampers coupling its modes: with uncoupled Ritz modes the
    meter said 0.02457 s, 13 % over the measured 0.02179 s; the coupled theory in a Krylov space (meter.py) is the
    dense linear theory of every mode, coupled (0.02172 s)."""
    sc = scene(8, integrator="explicit-euler")
    est = sc.estimate()
    jx, jv = _dense(sc)
    dense = stability.theory_limit("explicit-euler", jx, jv)
    assert dense == pytest.approx(0.02172, rel=2e-3)
    assert est.stable_dt == pytest.approx(dense, rel=0.01)


def test_auto_substeps_follow_the_meter_and_replan_on_a_change():
    sc = scene(8, substeps="auto", k=3000)
    est = sc.last_estimate
    assert est is not None and sc.substeps == stability.substeps_for(sc.cfg, est.stable_dt)
    assert sc.h <= stability.AUTO_SAFETY * est.stable_dt < sc.dt / (sc.substeps - 1)
    before = sc.substeps
    sc.retune(sc.cfg.with_settings({"k": "12000"}))  # four times as stiff: twice the frequency
    assert sc.substeps >= 2 * before - 1


def test_undamped_forward_euler_is_never_stable():
    est = scene(8, integrator="explicit-euler", c=0).estimate()
    assert est.stable_dt == 0.0


@pytest.mark.slow
def test_the_drape_plans_at_most_75_substeps_and_stays_on_its_sphere():
    """Issue 13: the cheap bound planned 98 substeps a frame; 55 diverge, 70 hold."""
    sc = scene("drape", substeps="auto")
    assert 56 <= sc.substeps <= 75, sc.substeps
    for _ in range(120):
        sc.advance(1)
    finite, stretch = sc.health()
    assert finite and stretch < 1.5


# frames a trial runs: just past a limit the growth is slow, and the chain shows it only once it hangs still
# (3000 frames put its RK2 and RK4 thresholds 5-6 % above the meter); the net's settle within 1 % by 3000
LONG = {"6": 20000, "8": 5000}
EXPLICIT = [m.name for m in registry.REGISTRY if m.explicit]
# on the net, each stability function once: every 2-stage RK of order 2 has heun's (1 + z + z²/2), every 4-stage
# of order 4 rk4's, so midpoint's and Gill's limits are theirs (they run on the chain; BIYON_EVERY_TASK=1: here too)
SAME_LIMIT = () if EVERY_TASK else (("8", "midpoint"), ("8", "rk-gill"))


@pytest.mark.slow
@pytest.mark.parametrize("task,method", [(t, m) for t in ("6", "8") for m in EXPLICIT if (t, m) not in SAME_LIMIT])
def test_the_meter_is_within_5_percent_of_where_energy_starts_to_grow(task, method):
    """From rest, over LONG[task] frames: no gain at 1/1.05 of the meter's step, and a first gain (scanning up by 1 %)
    by 1/0.95 of it; the scan stops at 1/0.94, a failure. The README's table has every method (from
    scripts/meter_accuracy.py). A scan, not a bisection: on the chain the steps that gain do not form an interval
    (energy_gain.energy_limit)."""
    sc = scene(task, integrator=method)
    est = sc.estimate()
    got = energy_gain.energy_limit(sc, sc.cfg, est.stable_dt / 1.05, est.stable_dt / 0.94, LONG[task], rel=1e-2)
    assert est.stable_dt == pytest.approx(got, rel=0.05), (est.stable_dt, got)
