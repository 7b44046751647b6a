"""The quick charts, as CI runs them: the numbers (orders, limits), not the pictures."""

import csv
import math

import pytest
from conftest import EXPECTED_ORDER, biyon, shared_folder

pytestmark = pytest.mark.slow  # runs the quick charts: minutes

TOLERANCE = {"spring": 0.02, "chain": 0.05, "net": 0.05}


def rows(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    def fill(out):
        r = biyon("chart", "work-precision", "--quick", "--out", str(out), timeout=600)
        assert r.returncode == 0, r.stderr

    out = shared_folder(tmp_path_factory, "chart-wp", fill)
    assert (out / "work_precision.png").stat().st_size > 10_000
    return rows(out / "work_precision.csv")


@pytest.fixture(scope="module")
def stab(tmp_path_factory):
    def fill(out):
        r = biyon("chart", "stability", "--quick", "--out", str(out), timeout=600)
        assert r.returncode == 0, r.stderr

    out = shared_folder(tmp_path_factory, "chart-st", fill)
    assert (out / "stability.png").stat().st_size > 10_000
    return rows(out / "stability.csv")


@pytest.mark.parametrize("scene", ["spring", "chain", "net"])
def test_observed_orders(work, scene):
    from studies.work_precision import fitted_order

    mine = [dict(r, dt=float(r["dt"]), error=float(r["error"])) for r in work if r["scene"] == scene]
    for method, order in EXPECTED_ORDER.items():
        got = fitted_order(mine, scene, method)
        assert got == pytest.approx(order, abs=0.2), (scene, method, got)


def test_reference_is_ten_times_below_every_plotted_point(work):
    for r in work:
        if r["status"] == "ok" and r["scene"] != "spring":
            assert float(r["reference_error"]) * 10 <= float(r["error"]), r


def test_costs_are_measured(work):
    for r in work:
        if r["status"] != "diverged":  # at least one force evaluation per step
            assert float(r["wall_s_per_sim_s"]) > 0 and float(r["force_evals_per_sim_s"]) >= 1 / float(r["dt"]) - 1e-6


def test_measured_limits_agree_with_linear_theory(stab):
    for r in stab:
        if r["method"] == "backward-euler":
            assert math.isinf(float(r["measured_dt"])) and math.isinf(float(r["theory_dt"]))
            continue
        ratio = float(r["measured_dt"]) / float(r["theory_dt"])
        assert abs(ratio - 1) <= TOLERANCE[r["scene"]], r


def test_single_spring_theory_is_the_spec_formulas(stab):
    zeta = 5 / (2 * math.sqrt(300))
    omega = math.sqrt(300)
    want = {"explicit-euler": 2 * zeta, "semi-implicit-euler": 2 * (math.sqrt(1 + zeta**2) - zeta)}
    for r in stab:
        if r["scene"] == "spring" and r["method"] in want and float(r["k"]) == 300 and float(r["c"]) == 5:
            assert float(r["theory_dt"]) * omega == pytest.approx(want[r["method"]], rel=2e-3)


@pytest.fixture(scope="module")
def drift(tmp_path_factory):
    def fill(out):
        r = biyon("chart", "energy", "--quick", "--out", str(out), timeout=900)
        assert r.returncode == 0, r.stderr

    out = shared_folder(tmp_path_factory, "chart-en", fill)
    assert (out / "energy.png").stat().st_size > 10_000
    return rows(out / "energy.csv")


def _halves(drift, scene, method, substeps):
    """(diverged, max |error| over the first half of the run, over the second half)."""
    pts = [r for r in drift if (r["scene"], r["method"], r["substeps"]) == (scene, method, str(substeps))]
    assert pts, (scene, method, substeps)
    if pts[-1]["status"] == "diverged":
        return True, math.nan, math.nan
    errs = [abs(float(r["rel_error"])) for r in pts]
    half = len(errs) // 2
    return False, max(errs[:half]), max(errs[half:])


@pytest.mark.parametrize("scene", ["chain", "net"])
@pytest.mark.parametrize("substeps", [1, 4])
def test_energy_of_symplectic_methods_stays_bounded(drift, scene, substeps):
    """Undamped, at the handout's dt and at 4 substeps: semi-implicit Euler and verlet keep their energy error
    in a band (it may widen while the falling net's motion spreads over its modes: 2× on the net at 4 substeps
    in the first 10 s, then it settles, media/energy.png); forward Euler and the handout's Heun gain energy until
    they blow up; backward Euler loses it."""
    for method in ("semi-implicit-euler", "verlet"):
        gone, first, second = _halves(drift, scene, method, substeps)
        assert not gone and second <= 3.0 * first, (method, first, second)
    for method in ("explicit-euler", "heun-seed"):
        gone, first, second = _halves(drift, scene, method, substeps)
        assert gone or second > 10 * first, (method, first, second)
    last = [r for r in drift if (r["scene"], r["method"], r["substeps"]) == (scene, "backward-euler", str(substeps))]
    assert float(last[-1]["rel_error"]) < -0.1
