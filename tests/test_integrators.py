"""Each integrator against its formula, its order of convergence, and the linear stability theory."""

import dataclasses
import math

import numpy as np
import pytest
from conftest import EXPECTED_ORDER, scene, tier

from sim import INTEGRATORS
from sim.theory import stability as st

RNG = np.random.default_rng(7)
EXPLICIT = [m for m in INTEGRATORS if m != "backward-euler"]
EVERYDAY = {"semi-implicit-euler", "heun", "verlet", "backward-euler"}  # the fast tier's methods


def accel_by_loops(x, v, pairs, k, c, m, g, pinned, axial=False):
    """Independent of the kernels: loop over an explicit spring list, the handout's formulas."""
    f = np.zeros_like(x)
    for a, b, rest in pairs:
        d, dv = x[b] - x[a], v[b] - v[a]
        length = np.linalg.norm(d)
        e = d / length
        fb = -k * (length - rest) * e
        fb -= c * (dv @ e) * e if axial else c * dv
        f[b] += fb
        f[a] -= fb
    acc = f / m + np.asarray(g)
    acc[pinned] = 0.0
    return acc


def net_pairs(ni, nj, h):
    pairs = []
    for i in range(ni):
        for j in range(nj):
            for di, dj, rest in (
                (0, 1, h),
                (1, 0, h),
                (1, 1, h * 2**0.5),
                (1, -1, h * 2**0.5),
                (0, 2, 2 * h),
                (2, 0, 2 * h),
            ):
                if 0 <= i + di < ni and 0 <= j + dj < nj:
                    pairs.append((i * nj + j, (i + di) * nj + j + dj, rest))
    return pairs


def formula_step(method, x, v, acc, h):
    """The textbook formula of one step of each method."""
    if method == "explicit-euler":
        return x + h * v, v + h * acc(x, v)
    if method == "semi-implicit-euler":
        vn = v + h * acc(x, v)
        return x + h * vn, vn
    if method == "heun-seed":
        vn = v + h * acc(x, v)
        return x + h / 2 * (v + vn), vn
    if method == "heun":
        a1 = acc(x, v)
        xp, vp = x + h * v, v + h * a1
        return x + h / 2 * (v + vp), v + h / 2 * (a1 + acc(xp, vp))
    if method == "midpoint":
        a1 = acc(x, v)
        xm, vm = x + h / 2 * v, v + h / 2 * a1
        return x + h * vm, v + h * acc(xm, vm)
    if method == "rk4":
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + h / 2 * k1v, acc(x + h / 2 * k1x, v + h / 2 * k1v)
        k3x, k3v = v + h / 2 * k2v, acc(x + h / 2 * k2x, v + h / 2 * k2v)
        k4x, k4v = v + h * k3v, acc(x + h * k3x, v + h * k3v)
        return x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    if method == "rk-gill":  # Gill (1951) in his low-storage form: q carries the stages' correction
        r = math.sqrt(2.0)
        y, q = np.concatenate([x, v]), 0.0

        def f(yy):
            n = len(x)
            return np.concatenate([yy[n:], acc(yy[:n], yy[n:])])

        for coef_a, coef_b, coef_c in ((0.5, 2.0, 0.5), (1 - 1 / r, 1.0, 1 - 1 / r), (1 + 1 / r, 1.0, 1 + 1 / r)):
            k = h * f(y)
            step = coef_a * (k - coef_b * q)
            y = y + step
            q = q + 3 * step - coef_c * k
        k = h * f(y)
        y = y + (k - 2 * q) / 6
        return y[: len(x)], y[len(x) :]
    if method == "verlet":  # the first step of a run: a(t) is evaluated afresh
        a0 = acc(x, v)
        xn = x + h * v + h * h / 2 * a0
        return xn, v + h / 2 * (a0 + acc(xn, v + h * a0))
    raise AssertionError(method)


@pytest.mark.parametrize("method", tier(EXPLICIT, EVERYDAY))
@pytest.mark.parametrize("damper", tier(["relative", "axial"], {"axial"}))
def test_single_step_matches_formula_on_net(method, damper):
    h = 0.01
    sc = scene(8, integrator=method, dt=h, substeps=1, size="5x4", fixed="0,7", damper=damper, c=2.0, k=50)
    x0, _ = sc.state()
    x = x0 + RNG.normal(0, 0.2, x0.shape)
    v = RNG.normal(0, 1.0, x0.shape)
    pinned = sc.pinned()
    v[pinned] = 0.0
    sc.set_state(x, v)
    sc.advance(1)
    got_x, got_v = sc.state()

    pairs = net_pairs(5, 4, 1.0)

    def acc(xx, vv):
        return accel_by_loops(xx, vv, pairs, 50.0, 2.0, 1.0, (0, -9.8, 0), pinned, axial=damper == "axial")

    want_x, want_v = formula_step(method, x, v, acc, h)
    want_x[pinned], want_v[pinned] = x[pinned], 0.0
    np.testing.assert_allclose(got_x, want_x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got_v, want_v, rtol=0, atol=1e-10)


@pytest.mark.parametrize("method", tier(EXPLICIT, EVERYDAY))
def test_single_step_matches_formula_on_chain(method):
    h = 1 / 60
    sc = scene(6, integrator=method)
    x0, _ = sc.state()
    x = x0 + RNG.normal(0, 5, x0.shape)
    v = RNG.normal(0, 20, x0.shape)
    v[0] = 0.0
    sc.set_state(x, v)
    sc.advance(1)
    pairs = [(i, i + 1, 30.0) for i in range(5)]
    pinned = sc.pinned()

    def acc(xx, vv):
        return accel_by_loops(xx, vv, pairs, 300.0, 5.0, 1.0, (0, -980), pinned)

    want_x, want_v = formula_step(method, x, v, acc, h)
    want_x[0], want_v[0] = x[0], 0.0
    got_x, got_v = sc.state()
    np.testing.assert_allclose(got_x, want_x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(got_v, want_v, rtol=0, atol=1e-8)


def max_error_damped_spring(sc, substeps):
    """Max position error over 1 s of the damped single spring (exact solution in the spec), on scene sc retuned to
    `substeps` (a run-time setting: one compiled scene serves the whole ladder) and reset to its start."""
    sc.retune(dataclasses.replace(sc.cfg, substeps=substeps))
    sc.reset()
    wd = math.sqrt(300 - 2.5**2)
    worst = 0.0
    for f in range(1, 61):
        sc.advance(1)
        t = f / 60
        exact = math.exp(-2.5 * t) * 20 * (math.cos(wd * t) + 2.5 / wd * math.sin(wd * t))
        worst = max(worst, abs(sc.state()[0][1, 1] - 30.0 - exact))
    return worst


@pytest.mark.parametrize("method", tier(INTEGRATORS, {"verlet"}))
def test_observed_order_of_convergence(method):
    ladder = (8, 16, 32, 64)
    sc = scene(6, points="0,0;0,50", g="0,0", integrator=method)
    errors = [max_error_damped_spring(sc, k) for k in ladder]
    slopes = [math.log2(a / b) for a, b in zip(errors, errors[1:], strict=False)]
    assert slopes[-1] == pytest.approx(EXPECTED_ORDER[method], abs=0.15), (errors, slopes)


def test_linear_theory_limits():
    for zeta in (0.0, 0.05, 0.1443, 0.5):
        assert st.limit("semi-implicit-euler", zeta) == pytest.approx(2 * (math.sqrt(1 + zeta**2) - zeta), rel=1e-6)
        if zeta > 0:
            assert st.limit("explicit-euler", zeta) == pytest.approx(2 * zeta, rel=1e-6)
    assert st.limit("rk4", 0.0) == pytest.approx(2 * math.sqrt(2), rel=1e-6)
    for method in ("explicit-euler", "heun-seed", "heun", "midpoint"):
        assert st.limit(method, 0.0) == st.NEVER


def test_handout_dt_sits_on_forward_euler_boundary():
    """dt = 1/60 = c/k: forward Euler on the damped spring neither grows nor decays (spec)."""
    omega = math.sqrt(300.0)
    zeta = 5.0 / (2 * omega)
    assert (1 / 60) * omega == pytest.approx(st.limit("explicit-euler", zeta), rel=1e-6)
    assert st.radius("explicit-euler", omega / 60, zeta) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("method,growth", [("explicit-euler", 11.0), ("heun-seed", 3.4)])
def test_undamped_growth_per_second(method, growth):
    sc = scene(3, points="0,0;0,31", integrator=method)  # amplitude 1: stays linear (never reaches p0)
    e0 = sc.energy()
    sc.advance(60)
    # energy ~ |(x, v/ω)|²: the amplitude grows by `growth` per second
    assert math.sqrt(sc.energy() / e0) == pytest.approx(growth, rel=0.03)


@pytest.mark.parametrize("hw,stable", [(1.98, True), (2.02, False)])
def test_semi_implicit_limit_in_practice(hw, stable):
    """Undamped single spring: bounded just under h·ω = 2, growing just over."""
    dt = hw / math.sqrt(300.0)
    sc = scene(3, points="0,0;0,31", dt=dt, stretch_limit=1e9)
    worst = 0.0
    for _ in range(400):
        sc.advance(1)
        worst = max(worst, abs(sc.state()[0][1, 1] - 30.0))
    # bounded: the numerical orbit is an ellipse stretched ~1/sqrt(1 - (hω/2)²) ≈ 7 times; unstable: explodes
    assert (worst < 20.0) == stable, worst


@pytest.mark.parametrize(
    "task,method",
    tier(
        [
            (6, "semi-implicit-euler"),
            (8, "rk4"),
            (8, "heun"),
            (7, "heun-seed"),
            (8, "verlet"),
            (8, "rk-gill"),
            (6, "verlet"),
        ],
        {(8, "verlet"), (6, "semi-implicit-euler")},
        spread=True,
    ),
)
def test_numpy_reference_equals_the_kernels(task, method):
    """The NumPy SpringModel (the checker's answer key) and the Taichi scene agree."""
    from sim.twins.reference import SpringModel

    sc = scene(task, integrator=method)
    x, v = sc.state()
    x = x + RNG.normal(0, 0.1 if task == 8 else 3, x.shape)
    v = RNG.normal(0, 1, x.shape)
    pinned = sc.pinned()
    v[pinned] = 0
    sc.set_state(x, v)
    model = SpringModel.of(sc.cfg)
    x, v = model.steps(method, x, v, sc.h, 5, pinned)  # verlet carries its a from step to step, as the scene does
    sc.advance(5)
    np.testing.assert_allclose(sc.state()[0], x, atol=1e-9)
    np.testing.assert_allclose(sc.state()[1], v, atol=1e-7)


@pytest.mark.parametrize("c", [0.0, 5.0])
def test_verlet_reuses_the_last_acceleration(c):
    """One force evaluation a step: a(t + h) from the step before, taken at the predicted velocity. Undamped, that is
    exact Störmer–Verlet (no velocity in a: the same as evaluating afresh); damped, it differs from a fresh start."""
    from sim.twins.reference import SpringModel

    sc = scene(6, integrator="verlet", c=c)
    x, v = sc.state()
    x = x + RNG.normal(0, 3, x.shape)
    pinned = sc.pinned()
    sc.set_state(x, v)
    sc.advance(6)
    model = SpringModel.of(sc.cfg)
    carried = model.steps("verlet", x, v, sc.h, 6, pinned)
    fresh = x, v
    for _ in range(6):
        fresh = model.step("verlet", *fresh, sc.h, pinned)
    np.testing.assert_allclose(sc.state()[1], carried[1], atol=1e-8)
    gap = np.abs(carried[1] - fresh[1]).max()
    assert (gap < 1e-9) if c == 0 else (gap > 1e-4), gap
    sc.set_state(x, v)  # the host changed the state: the next step starts afresh
    sc.advance(1)
    np.testing.assert_allclose(sc.state()[1], model.step("verlet", x, v, sc.h, pinned)[1], atol=1e-8)


def test_registry_stability_functions():
    """R(z) from each tableau: rk-gill has rk4's polynomial (so its limits), verlet Störmer–Verlet's h·ω < 2."""
    from sim import methods

    assert methods.get("rk-gill").polynomial() == pytest.approx(methods.get("rk4").polynomial(), abs=1e-15)
    assert methods.get("heun").polynomial() == pytest.approx((1, 1, 0.5))
    assert st.limit("verlet", 0.0) == pytest.approx(2.0, rel=1e-6)
    assert st.limit("rk-gill", 0.0) == pytest.approx(2 * math.sqrt(2), rel=1e-6)
    assert 0 < st.limit("verlet", 0.1) < 2.0


@pytest.mark.parametrize("damper", tier(["relative", "axial"], {"relative"}))
def test_backward_euler_step_solves_the_linearised_system(damper):
    """Against a dense solve with finite-difference Jacobians, from a state where every spring is stretched
    (so the CG's clamped transverse stiffness is the exact Jacobian). The axial dashpot's dependence on x is
    left out of the linearisation (as Baraff and Witkin do), so it starts from rest there."""
    from sim.twins.reference import SpringModel

    sc = scene(8, integrator="backward-euler", size="4x5", damper=damper, fixed="0,3")
    x, _ = sc.state()
    x = 1.1 * x + RNG.normal(0, 0.01, x.shape)
    v = RNG.normal(0, 1, x.shape) * (damper == "relative")
    pinned = sc.pinned()
    v[pinned] = 0
    sc.set_state(x, v)
    sc.advance(1)
    want_x, want_v = SpringModel.of(sc.cfg).step("backward-euler", x, v, sc.h, pinned)
    np.testing.assert_allclose(sc.state()[0], want_x, atol=1e-7)
    np.testing.assert_allclose(sc.state()[1], want_v, atol=1e-5)


@pytest.mark.slow
@pytest.mark.parametrize("schedule", ["serial", "parallel"])
def test_backward_euler_stays_bounded_where_explicit_methods_fail(schedule):
    """The net at dt = 1/30 with k = 1e5: h·ω_max ≈ 52, far past every explicit method's limit."""
    sc = scene(8, schedule, integrator="backward-euler", k=1e5, dt=1 / 30)
    e0 = None
    for _ in range(60 if schedule == "serial" else 15):
        sc.advance(1)
        finite, stretch = sc.health()
        assert finite and stretch < 1.1
        e0 = e0 or abs(sc.energy())
    assert abs(sc.energy()) < 10 * e0
    for method in ("semi-implicit-euler", "rk4"):
        assert st.margin(sc.cfg.__class__(**{**sc.cfg.__dict__, "integrator": method}), 1)[0] > 10 * st.limit(method)


def test_backward_euler_is_stable_at_any_step_in_theory():
    for zeta in (0.0, 0.1443, 2.0):
        assert st.limit("backward-euler", zeta) == math.inf
        assert st.radius("backward-euler", 50.0, zeta) < 1.0
