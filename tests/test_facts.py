"""The spec's "Facts for tests": the handout's constants give these numbers."""

import math

import numpy as np
import pytest
from conftest import scene

TWO_POINTS = "0,0;0,50"


def test_constants():
    omega = math.sqrt(300.0)
    assert omega == pytest.approx(17.3205, abs=1e-4)
    assert 2 * math.pi / omega == pytest.approx(0.3628, abs=1e-4)


def test_task3_two_points_bounded_oscillation():
    sc = scene(3, points=TWO_POINTS)
    ys, xs = [], []
    for _ in range(600):
        sc.advance(1)
        x = sc.state()[0]
        ys.append(x[1, 1])
        xs.append(x[1, 0])
    assert min(ys) == pytest.approx(9.789, abs=2e-3)
    assert max(ys) == pytest.approx(50.211, abs=2e-3)
    assert max(abs(v) for v in xs) == 0.0


def test_task6_two_points_settle_on_compressed_spring():
    sc = scene(6, points=TWO_POINTS)
    sc.advance(600)
    x = sc.state()[0]
    assert x[1] == pytest.approx([0.0, 26.733], abs=1e-3)
    assert x[0] == pytest.approx([0.0, 0.0])


def test_task6_star_chain_hangs_straight():
    sc = scene(6)
    sc.advance(60 * 120)
    x = sc.state()[0]
    lengths = np.linalg.norm(np.diff(x, axis=0), axis=1)
    assert lengths == pytest.approx([46.33, 43.07, 39.80, 36.53, 33.27], abs=0.01)
    assert lengths == pytest.approx([30 + n * 980 / 300 for n in (5, 4, 3, 2, 1)], abs=1e-3)
    assert np.abs(x[:, 0]).max() < 1e-3  # straight down below the fixed top point
    assert x[-1, 1] == pytest.approx(-119.0, abs=0.01)


def test_task2_turns_clockwise_once_per_second():
    sc = scene(2)
    start = sc.state()[0]
    sc.advance(15)
    assert sc.state()[0][0] == pytest.approx([80.0, 0.0], abs=1e-9)
    sc.advance(45)
    assert np.abs(sc.state()[0] - start).max() < 1e-9


def test_task1_is_still():
    sc = scene(1)
    start = sc.state()[0]
    sc.advance(30)
    assert np.array_equal(sc.state()[0], start)


def test_task3_moves_only_p1():
    sc = scene(3)
    start = sc.state()[0]
    sc.advance(30)
    x = sc.state()[0]
    assert np.array_equal(x[[0, 2, 3, 4, 5]], start[[0, 2, 3, 4, 5]])
    assert np.abs(x[1] - start[1]).max() > 1.0


def test_damped_oscillator_matches_exact_solution():
    """Task 6 without gravity: x(t) = e^(-2.5t)[x0 cos ωd t + (v0 + 2.5 x0)/ωd sin ωd t]; rk4 is near-exact."""
    sc = scene(6, points=TWO_POINTS, g="0,0", integrator="rk4", substeps=8)
    wd = math.sqrt(300 - 2.5**2)
    assert wd == pytest.approx(17.1391, abs=1e-4)
    x0 = 20.0
    for f in range(1, 121):
        sc.advance(1)
        t = f / 60
        exact = math.exp(-2.5 * t) * (x0 * math.cos(wd * t) + 2.5 * x0 / wd * math.sin(wd * t))
        assert sc.state()[0][1, 1] - 30.0 == pytest.approx(exact, abs=1e-5)


def test_net_spring_counts():
    from sim import build
    from sim.setup.topology import springs

    cfg = build("8")
    pairs = springs(cfg)
    rest = pairs[:, 2]
    assert len(pairs) == 502
    assert np.sum(np.isclose(rest, 1.0)) == 180
    assert np.sum(np.isclose(rest, math.sqrt(2))) == 162
    assert np.sum(np.isclose(rest, 2.0)) == 160


def test_net_start_layout():
    sc = scene(8)
    x = sc.state()[0].reshape(10, 10, 3)
    assert x[0, 0] == pytest.approx([-4.5, 5.0, -4.5])
    assert x[9, 9] == pytest.approx([4.5, 5.0, 4.5])
    assert x[0, 9] == pytest.approx([4.5, 5.0, -4.5])  # j runs along x, i along z
    assert sorted(np.flatnonzero(sc.pinned())) == [0, 9, 90, 99]


def test_net_sags_under_gravity_and_settles():
    sc = scene(8)
    sc.advance(60 * 30)
    x, v = sc.state()
    assert np.abs(v).max() < 1e-3
    centre = x.reshape(10, 10, 3)[4:6, 4:6, 1].mean()
    assert centre < 5.0 - 0.5  # it hangs below the pinned corners
    assert np.abs(x[[0, 9, 90, 99], 1] - 5.0).max() == 0.0
