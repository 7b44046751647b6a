"""Properties every scene keeps: pinned knots stay put, internal forces cancel, l = 0 stays finite."""

import numpy as np
import pytest
from conftest import ROOT, _trees, scene, tier

from sim import INTEGRATORS, ConfigError, build

RNG = np.random.default_rng(3)


@pytest.mark.parametrize("method", tier(INTEGRATORS, {"semi-implicit-euler", "verlet"}))
def test_fixed_knots_never_move(method):
    sc = scene(8, integrator=method, substeps=4, fixed="0,9,45,90,99")
    start = sc.state()[0]
    sc.advance(90)
    x, v = sc.state()
    pins = [0, 9, 45, 90, 99]
    assert np.array_equal(x[pins], start[pins])
    assert np.all(v[pins] == 0.0)
    assert np.abs(x - start).max() > 0.1  # the rest did move


def test_held_knot_zero_velocity_and_release():
    sc = scene(6)
    sc.advance(10)
    sc.set_pin(3, 2)  # held by the mouse
    x_held = sc.state()[0][3].copy()
    sc.advance(10)
    x, v = sc.state()
    assert np.array_equal(x[3], x_held) and np.all(v[3] == 0.0)
    sc.set_pin(3, 0)
    sc.advance(5)
    assert np.abs(sc.state()[0][3] - x_held).max() > 0.0


@pytest.mark.parametrize("task,settings", [(8, dict(size="6x7", springs="structural,shear,bending")), (4, {})])
def test_internal_forces_sum_to_zero(task, settings):
    sc = scene(task, fixed="none", g="0,0,0" if task == 8 else "0,0", c=3.0, **settings)
    x0, _ = sc.state()
    sc.set_state(x0 + RNG.normal(0, 0.3, x0.shape), RNG.normal(0, 1, x0.shape))
    total = sc.accel().sum(axis=0)
    assert np.abs(total).max() < 1e-9
    assert np.abs(sc.accel()).max() > 1.0  # and there were forces to cancel


@pytest.mark.parametrize("method", tier(INTEGRATORS, {"semi-implicit-euler", "backward-euler"}))
def test_coincident_knots_stay_finite(method):
    sc = scene(6, integrator=method)
    x, v = sc.state()
    x[2] = x[1]  # dragged on top of its neighbour
    x[3] = x[1]
    sc.set_state(x, v)
    assert np.all(np.isfinite(sc.accel()))
    sc.advance(5)
    assert np.all(np.isfinite(sc.state()[0]))


def test_scene_compiles_only_what_it_models():
    assert not scene(4).gravity and not scene(4).damped
    sc = scene(6)
    assert sc.gravity and sc.damped and not sc.net
    net = scene(8, springs="structural")
    assert {abs(o[0]) + abs(o[1]) for o in net.model.stencil} == {1}


def test_energy_decreases_with_damper_and_is_conserved_by_rk4_without():
    damped = scene(6, points="0,0;0,50")
    e0 = damped.energy()
    damped.advance(60)
    assert damped.energy() < e0
    free = scene(3, points="0,0;0,50", integrator="rk4", substeps=8)
    e0 = free.energy()
    free.advance(120)
    assert free.energy() == pytest.approx(e0, rel=1e-4)


def test_config_layers(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text('task = 4\nk = 100\ng = [0, -5]\nintegrator = "rk4"\n')
    cfg = build("6", file=str(path), settings={"k": "200"}, task_wins=False)
    assert cfg.task == "4" and cfg.k == 200.0 and cfg.g == (0.0, -5.0) and cfg.integrator == "rk4"
    assert cfg.c == 0.0  # task 4 preset
    with pytest.raises(ConfigError, match="unknown setting 'kk'"):
        build("6", settings={"kk": "1"})


def test_auto_substeps_stay_inside_the_limit():
    from sim.theory import stability

    for method in ("semi-implicit-euler", "rk4", "explicit-euler"):
        cfg = build("8", settings={"k": "1e4", "integrator": method, "substeps": "auto"})
        stable = stability.estimate_bound(cfg).stable_dt  # the meter's fallback plan
        n = stability.substeps_for(cfg, stable)
        assert cfg.dt / n <= stability.AUTO_SAFETY * stable and (n == 1 or cfg.dt / (n - 1) > 0.9 * stable)


FREED = """
import sys
sys.path.insert(0, {root!r})
from sim import runtime
from sim.setup.presets import build
from sim.facade.scene import Scene
runtime.init("cpu", "f64")
for n in range(601):
    fs = runtime.FieldSet()
    f = fs.vector(3, runtime.real(), 10)
    fs.finalize()
    if n % 50 == 0:
        f.fill(1.0)  # used by a kernel, as a scene's fields are (compiling is the cost: every 50th)
    if {destroy}:
        fs.destroy()
        # no field of a freed tree waits for Taichi's checks at the next compile, which would read its SNodes
        assert not runtime.ti.lang.impl.get_runtime().matrix_fields
fs = runtime.FieldSet()
f = fs.vector(3, runtime.real(), 10)
fs.finalize()
f.fill(2.0)  # a kernel on the 602nd tree
sc = Scene(build("6", settings={{"precision": "f64", "arch": "cpu"}}))
sc.advance(1)
print("survived")
"""


@pytest.mark.parametrize("destroy", tier([True, False], {True}))  # the everyday tier: destroy() lets a lesson go on
def test_field_sets_are_freed(destroy):
    """Taichi allows 512 SNode trees per process: a kernel on a tree past them kills it. A scene's fields share
    one tree, and destroy() frees it for the next, so a lesson of many switches (or a study of many scenes)
    never runs out: with destroy(), 602 trees and a scene after them run (49 of them freed between two kernels,
    as a scene left before its first frame is: Taichi's checks at the next compile once read their freed SNodes,
    about one run in 20); without, the process dies. Each in a child process of its own, as the process limit
    needs."""
    import subprocess
    import sys

    code = FREED.format(root=ROOT, destroy=destroy)
    child = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    survived = child.returncode == 0 and "survived" in child.stdout
    # a str, so that pytest shows the child's traceback whole (it shortens a tuple's repr in the middle)
    assert survived == destroy, f"destroy={destroy} exit {child.returncode}\n{child.stderr[-3000:]}"


def test_the_compiled_structure_follows_the_registry():
    """A new value of a runtime setting or of a switch that stays on reuses the compiled scene; a switch turned
    off, or a structural setting, does not (sim/setup/settings.py declares which is which, once)."""
    from sim.setup.settings import SETTINGS

    assert {s.compiled for s in SETTINGS.values()} == {"structure", "switch", "runtime"}
    base = build("drape")
    same = dict(drag="2", k="1e5", m="2", friction="0.7", sphere="0,0.1,0,0.4", dt="0.02", substeps="7", height="1")
    assert build("drape", settings=same).structure() == base.structure()
    for changed in (dict(friction="0"), dict(drag="0"), dict(sphere="none"), dict(size="64"), dict(damper="relative")):
        assert build("drape", settings=changed).structure() != base.structure(), changed
    assert build("6", settings=dict(c="2")).structure() == build("6").structure()
    assert build("6", settings=dict(c="0")).structure() != build("6").structure()


@pytest.mark.parametrize("turn", [1, 2])
def test_each_test_meets_taichi_with_no_fields_of_the_tests_before(turn):
    """tests/conftest.py starts Taichi afresh before a test once fields were made: a kernel's cache key holds the
    ids of the fields it touches, which count every field made before, so a scene built after another test's
    compiled cold in every run. The second turn, after the first turn's scene, finds no field tree."""
    assert _trees() == 0, "fields of an earlier test are still in this process's Taichi"
    scene(4).advance(1)
    assert _trees() > 0
