"""The window's teaching read-outs without a window (issue 37): the energy chart's data separates the methods, and
slow motion is the same motion, only fewer frames a window frame."""

import numpy as np
import pytest

from app.window.controls import Controller
from app.window.energy import SAMPLES

F64 = {"precision": "f64", "arch": "cpu"}


def totals(ctl, frames):
    """Each scene's total from the chart's own data over `frames` frames from a reset."""
    ctl.reset()
    for _ in range(frames):
        ctl.step()
    assert ctl.banner is None and len(ctl.chart.series) == len(ctl.scenes)
    return [s.column("total") for s in ctl.chart.series]


def test_the_energy_chart_separates_the_methods():
    """Task 5 (no damper) in a duel, the same second each (32 substeps: explicit Euler blows up within 0.2 s at
    the preset's one): explicit Euler's total climbs at every frame, semi-implicit Euler's stays within 3 % of
    its start, backward Euler's falls at every frame."""
    ctl = Controller("5", "explicit-euler", compare="semi-implicit-euler", settings=F64)
    assert ctl.params["damper"] is False
    ctl.set("substeps", 32)  # the panel's slider
    explicit, semi = totals(ctl, 60)
    assert len(explicit) == 61 <= SAMPLES and ctl.chart.series[0].column("t")[-1] == pytest.approx(1.0)
    e0 = abs(explicit[0])
    assert explicit[-1] - explicit[0] > 0.3 * e0 and np.all(np.diff(explicit) > 0), explicit[::10]
    assert np.max(np.abs(semi - semi[0])) < 0.03 * e0, semi[::10]
    ctl.set_integrator("backward-euler")
    assert [sc.cfg.integrator for sc in ctl.scenes] == ["backward-euler", "semi-implicit-euler"]
    backward, semi_again = totals(ctl, 60)
    assert backward[0] - backward[-1] > 0.2 * e0 and np.all(np.diff(backward) < 0), backward[::10]
    np.testing.assert_array_equal(semi_again, semi)  # a reset starts the chart afresh, the same motion
    taken = ctl.chart.series[0].column("taken")
    assert np.all(taken == 0.0)  # no damper: nothing taken out
    ctl.key("d")  # the damper on: what it takes out is counted, and the total with it stays near its start
    ctl.set_integrator("semi-implicit-euler")
    ctl.reset()
    for _ in range(60):
        ctl.step()
    s = ctl.chart.series[0]
    taken, total = s.column("taken"), s.column("total")
    assert taken[-1] > 0.05 * e0
    assert np.max(np.abs(total - total[0])) < 0.05 * e0
    ctl.key("e")
    assert ctl.chart.shown


def test_slow_motion_is_the_same_motion_bit_for_bit():
    """At 1/4 speed, every fourth window frame advances the scenes one frame of the same dt: at the same
    simulated time the state is full speed's, bit for bit."""
    ctl = Controller("6", settings=F64)
    for _ in range(30):
        ctl.step()
    full = ctl.scenes[0].state()
    t_full = ctl.scenes[0].time
    ctl.reset()
    ctl.key("t")
    ctl.key("t")
    assert ctl.slow == 4
    for n in range(1, 121):
        ctl.step()
        assert ctl.scenes[0].frame == n // 4  # fewer frames a window frame, never a different dt
    slow = ctl.scenes[0].state()
    assert ctl.scenes[0].time == t_full
    for a, b in zip(full, slow, strict=True):
        np.testing.assert_array_equal(a, b)
    ctl.key("t")
    ctl.key("t")
    assert ctl.slow == 1


def test_the_period_is_measured_from_the_motion():
    """Task 3: p1's period from its velocity's zero crossings beside 2π·√(m/k); the handout's start swings p1
    through p0 at five times the rest length, so the measured one is longer, and with k four times as large
    both halve (the motion's shape is the same). A larger dt shifts the measured one, not the formula's."""
    ctl = Controller("3", settings=F64)

    def measured():
        ctl.reset()
        for _ in range(int(round(2.0 / ctl.scenes[0].dt))):
            ctl.step()
        line = ctl.period.line(ctl.scenes[0])
        assert line.startswith("period ") and "2pi sqrt(m/k)" in line, line
        return ctl.period.crossings.period, float(line.split()[-2])

    t300, formula300 = measured()
    assert formula300 == pytest.approx(2 * np.pi * np.sqrt(1 / 300), rel=1e-3)
    assert 1.05 * formula300 < t300 < 1.3 * formula300, (t300, formula300)
    ctl.set("k", 1200.0)
    t1200, formula1200 = measured()
    assert formula1200 == pytest.approx(formula300 / 2, rel=1e-3) and t1200 == pytest.approx(t300 / 2, rel=0.02)
    ctl.set("k", 300.0)
    ctl.set("dt", 0.04)
    t_dt, formula_dt = measured()
    assert formula_dt == formula300 and abs(t_dt - t300) > 0.005 * t300, (t_dt, t300)
    ctl.set_task("6")  # a chain: the lowest mode's period, timed from its bounce
    for _ in range(240):
        ctl.step()
    assert ctl.period.line(ctl.scenes[0]).startswith("lowest mode's period ") and ctl.period.crossings.period > 0
