"""Picking, dragging, toggling, the trackball and the window's controls, without a window."""

import numpy as np
import pytest
from conftest import scene

from app.draw.view import View2D, View3D
from app.window.controls import Controller
from app.window.grab import HELD, Grabber, pick, toggle_fixed
from app.window.stage import TASKS


def test_pick_2d_square_of_7px_lowest_index_wins():
    view = View2D()
    pts = np.array([[0.0, 0.0], [1.0, 0.0], [10.0, 10.0]])  # 0 and 1 are 2.4 px apart
    centre = view.project(pts[:1])[0]
    assert pick(view, pts, centre + [1.2, 0]) == 0  # both within 7 px: the lowest index
    assert pick(view, pts, centre + [7.0 + 2.4, 7.0]) == 1  # a corner of the 15×15 square around knot 1
    assert pick(view, pts, centre + [7.0 + 2.4 + 0.5, 0]) is None
    assert pick(view, pts, view.project(pts[2:])[0] + [-6.9, 6.9]) == 2


def test_pick_3d_front_most():
    view = View3D()
    eye = np.array(view.eye)
    near, far = eye * 0.5, eye * 0.25  # both on the line of sight to the origin: same pixel
    pts = np.array([far, near, [30.0, 0, 0]])
    assert pick(view, pts, view.project(pts[:1])[0]) == 1  # nearer the eye wins


def test_drag_2d_moves_and_holds_then_restores():
    sc = scene(6)
    view = View2D()
    grab = Grabber()
    x = sc.state()[0]
    assert grab.press([sc], view, view.project(x[3:4])[0] + [3, -3]) == 3
    assert sc.pin[3] == HELD
    target = np.array([10.0, -20.0])
    grab.move([sc], view, view.project([target])[0])
    sc.advance(5)
    x, v = sc.state()
    np.testing.assert_allclose(x[3], target, atol=1e-9)
    assert np.all(v[3] == 0)
    grab.release([sc])
    assert sc.pin[3] == 0 and not grab.active


def test_drag_3d_stays_in_screen_parallel_plane():
    sc = scene(8)
    view = View3D()
    view.turn(50, 30)
    x = sc.state()[0]
    grab = Grabber()
    p0 = view.project(x[44:45])[0]
    assert grab.press([sc], view, p0) == 44
    depth = view.depth(x[44:45])[0]
    grab.move([sc], view, p0 + [40, 25])
    new = sc.state()[0][44]
    assert view.depth(new[None])[0] == pytest.approx(depth, abs=1e-9)
    np.testing.assert_allclose(view.project(new[None])[0], p0 + [40, 25], atol=1e-6)
    grab.release([sc])
    assert sc.pin[44] == 0


def test_right_click_toggles_fixed_and_zeroes_velocity():
    sc = scene(6)
    sc.advance(3)
    view = View2D()
    px = view.project(sc.state()[0][2:3])[0]
    assert toggle_fixed([sc], view, px) == 2
    assert sc.pin[2] == 1 and np.all(sc.state()[1][2] == 0)
    assert toggle_fixed([sc], view, px) == 2 and sc.pin[2] == 0
    assert toggle_fixed([sc], view, (5.0, 5.0)) is None


def test_trackball_vertical_drag_turns_about_screen_horizontal():
    view = View3D()
    _, right, _, _ = view.basis()
    view.turn(0, 120)  # a quarter of the height: a quarter turn
    np.testing.assert_allclose(view.rot @ right, right, atol=1e-12)
    assert np.trace(view.rot) == pytest.approx(1.0, abs=1e-12)


@pytest.fixture
def ctl():
    return Controller("1", settings={"precision": "f64", "arch": "cpu"})


def _integrator_keys_on_task_6(ctl):
    """Tab and Shift+Tab on task 6 step through the integrators; q and Esc quit."""
    assert ctl.task == "6" and ctl.integrator == "semi-implicit-euler"
    ctl.key("Tab")
    assert ctl.integrator == "heun-seed" and ctl.scenes[0].cfg.integrator == "heun-seed"
    ctl.key("Tab", shift=True)
    assert ctl.integrator == "semi-implicit-euler"
    assert ctl.key("q") is False and ctl.key("Escape") is False


def test_keys_step_tasks_and_integrators(ctl):
    """The everyday tier's keys: the neighbours of one task and the integrators (the whole round of every task is
    the test below, in the whole suite, as the window's own keys test is)."""
    ctl.set_task("6")
    ctl.key("Right")
    assert ctl.task == "7"
    ctl.key("Left")
    ctl.key("Left")
    assert ctl.task == "5"
    ctl.key("Right")
    _integrator_keys_on_task_6(ctl)


@pytest.mark.slow  # it compiles every task's scenes; the everyday tier steps between neighbours (above)
def test_keys_cycle_tasks_and_integrators(ctl):
    seen = []
    for _ in range(len(TASKS)):
        seen.append(ctl.task)
        ctl.key("Right")
    assert seen == TASKS and ctl.task == "1"
    ctl.key("Left")
    assert ctl.task == TASKS[-1]
    ctl.set_task("6")
    _integrator_keys_on_task_6(ctl)


def test_pause_step_reset_gravity_damper(ctl):
    ctl.set_task("6")
    ctl.key(" ")
    ctl.step()
    assert ctl.scenes[0].frame == 0
    ctl.key("s")
    assert ctl.scenes[0].frame == 1
    ctl.key(" ")
    for _ in range(10):
        ctl.step()
    x_before = ctl.scenes[0].state()[0]
    ctl.key("g")  # the motion goes on from where it was, without gravity
    assert not ctl.scenes[0].gravity and np.array_equal(ctl.scenes[0].state()[0], x_before)
    ctl.key("d")
    assert not ctl.scenes[0].damped
    ctl.key("r")
    assert ctl.scenes[0].frame == 0 and not ctl.paused
    ctl.key("h")
    assert ctl.help


def test_switching_back_reuses_the_compiled_scene(ctl):
    ctl.set_task("8")
    first = ctl.scenes[0]
    ctl.set_task("7")
    ctl.set_task("8")
    assert ctl.scenes[0] is first and ctl.scenes[0].frame == 0


def test_sliders_retune_without_recompiling(ctl):
    ctl.set_task("6")
    sc = ctl.scenes[0]
    ctl.set("k", 600.0)
    ctl.set("dt", 1 / 120)
    assert ctl.scenes[0] is sc and sc.k[None] == 600.0 and sc.h == pytest.approx(1 / 120)
    ctl.set("k", 600.0 + 1e-5)  # slider round-off is not a change
    assert ctl.params["k"] == 600.0


def test_divergence_pauses_with_banner_and_keeps_a_finite_state(ctl):
    ctl.set_task("8")
    ctl.set("k", 1e6)
    for _ in range(20):
        ctl.step()
    assert ctl.paused and ctl.banner and "semi-implicit-euler failed at dt=" in ctl.banner and "press r" in ctl.banner
    assert np.all(np.isfinite(ctl.scenes[0].state()[0]))
    ctl.key("r")
    assert ctl.banner is None


def test_duel_runs_two_integrators_and_measures_their_distance(ctl):
    ctl.set_task("6")
    ctl.key("c")
    assert [sc.cfg.integrator for sc in ctl.scenes] == ["semi-implicit-euler", "heun-seed"]
    for _ in range(30):
        ctl.step()
    assert ctl.distance() > 0.01
    ctl.key("c")
    assert len(ctl.scenes) == 1


def test_meter_readout(ctl):
    """The panel's meter: the Lanczos estimate at the state, refreshed on a clock, and the cheap bound above it."""
    from sim.theory import stability

    ctl.set_task("8")
    h, est = ctl.meter(now=1e9)
    assert est.source == "lanczos" and h == pytest.approx(1 / 60)
    assert est.omega_max == pytest.approx(53.63, rel=2e-3)  # the linearised net's top mode (issue 13)
    assert est.stable_dt == pytest.approx(0.0190, rel=0.02) and h < est.stable_dt
    bound = stability.estimate_bound(ctl.scenes[0].cfg)
    assert bound.source == "bound" and bound.omega_max > est.omega_max and bound.stable_dt < h
    assert ctl.meter(now=1e9 + 0.01)[1] is est  # not refreshed before METER_EVERY
    assert ctl.meter(now=1e9 + 60)[1] is not est  # and refreshed after
