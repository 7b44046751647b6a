"""The integrator registry (sim/methods.py) is the one list: everything that names methods derives from it, and a
new explicit Runge–Kutta method is one record."""

import subprocess
import sys

from conftest import EXPECTED_ORDER, ROOT

from sim import INTEGRATORS, methods


def test_everything_that_names_methods_reads_the_registry():
    from app import chart
    from app.args import SETTINGS_EPILOG
    from exercises.checker import behaviour, judge_update, texts

    names = [m.name for m in methods.REGISTRY]
    assert list(INTEGRATORS) == names and list(EXPECTED_ORDER) == names
    assert list(chart.MARKERS) == names and list(chart.COLOURS) == names
    assert all(f"  {name} " in SETTINGS_EPILOG for name in names)
    explicit = {m.name for m in methods.REGISTRY if m.explicit}
    assert behaviour.ACCEPTED["default"] == explicit
    assert {"verlet", "rk-gill", "heun-seed"} <= behaviour.ACCEPTED[7] < explicit
    assert set(judge_update.MULTI) == {m.name for m in methods.REGISTRY if m.kind in (methods.RK, methods.VERLET)}
    for m in methods.REGISTRY:
        if m.note:
            assert texts.say(f"method.{m.name}", "ja") == m.note[1]


RALSTON = """
import math, os, sys
sys.path.insert(0, {root!r})
os.environ["ENABLE_TAICHI_HEADER_PRINT"] = "0"
from sim import methods
methods.register(methods.Method("ralston", methods.RK, 2, False, "Ralston's RK2", "p", "tab:cyan",
                                a=((2 / 3,),), b=(0.25, 0.75)))
from sim import build, runtime
from sim.theory import stability
from sim.twins.reference import SpringModel
from sim.facade.scene import Scene
from app.chart import MARKERS
runtime.init("cpu", "f64")
assert "ralston" in MARKERS
errors = []
for n in (16, 32):  # the damped spring against its exact solution (the spec's)
    sc = Scene(build("6", settings=dict(points="0,0;0,50", g="0,0", integrator="ralston", substeps=n,
                                        precision="f64", arch="cpu")))
    sc.advance(60)
    wd = math.sqrt(300 - 2.5 ** 2)
    exact = math.exp(-2.5) * 20 * (math.cos(wd) + 2.5 / wd * math.sin(wd))
    errors.append(abs(sc.state()[0][1, 1] - 30.0 - exact))
sc = Scene(build("8", settings=dict(integrator="ralston", precision="f64", arch="cpu")))
x0, v0 = sc.state()
sc.advance(3)
model = SpringModel.of(sc.cfg)
x, v = model.steps("ralston", x0, v0, sc.h, 3, sc.pinned())
print(math.log2(errors[0] / errors[1]), abs(sc.state()[0] - x).max(), stability.limit("ralston", 0.1),
      stability.limit("heun", 0.1))
"""


def test_a_new_runge_kutta_method_is_one_record(tmp_path):
    """Ralston's RK2, registered in a child process: the settings take it, the scene runs it from its tableau at
    order 2, the NumPy twin agrees, and the stability theory gives it heun's limit (every two-stage RK2 has
    R(z) = 1 + z + z²/2)."""
    script = tmp_path / "ralston.py"
    script.write_text(RALSTON.format(root=ROOT))
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    order, gap, limit, heun = map(float, done.stdout.split()[-4:])
    assert abs(order - 2) < 0.15 and gap < 1e-9 and abs(limit - heun) < 1e-9 * heun
