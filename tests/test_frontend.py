"""sim/frontend.py's quick class test: Taichi imported through biyon answers "is this kernel defined inside a
class?" as Taichi's own test does, for every kernel and ti.func that biyon, the solutions and a data-oriented
class define. Run in a fresh interpreter, where Taichi is not imported yet."""

import os
import subprocess
import sys

from conftest import ROOT

SCRIPT = r"""
import importlib.util, sys
import sim  # installs the hook: Taichi is not imported yet
assert "taichi" not in sys.modules
import taichi as ti
from taichi.lang import kernel_impl
assert getattr(kernel_impl._inside_class, "quick", False), "the quick class test is not in place"

quick = kernel_impl._inside_class
seen = []

def _taichis_own(level):  # Taichi's _inside_class, as its source has it
    import inspect
    try:
        line = inspect.getframeinfo(sys._getframe(level + 1))[3][0].strip()
    except Exception:
        return False
    return any(p.match(line) for p in kernel_impl._KERNEL_CLASS_STACKFRAME_STMT_RES)

def both(level_of_class_stackframe):
    got = quick(level_of_class_stackframe + 1)
    seen.append((got, _taichis_own(level_of_class_stackframe)))
    return got

kernel_impl._inside_class = both
ti.init(arch=ti.cpu)
import app.draw.drawing, sim.facade.scene, sim.facade.sums, sim.step.flow, sim.step.implicit, sim.step.lanes  # noqa
import sim.theory.meter  # noqa
for task in range(1, 9):
    path = f"exercises/solutions/task{task}.py"
    spec = importlib.util.spec_from_file_location(f"solution{task}", path)
    spec.loader.exec_module(importlib.util.module_from_spec(spec))

@ti.data_oriented
class Inside:
    @ti.kernel
    def k(self):
        pass

assert seen and all(a == b for a, b in seen), [s for s in seen if s[0] != s[1]]
assert any(a for a, _ in seen) and not all(a for a, _ in seen), "both answers should occur"
print(len(seen))
"""


def test_the_quick_class_test_answers_as_taichis_own(tmp_path):
    script = tmp_path / "classes.py"  # a file: both tests read the definitions' lines from their source
    script.write_text(SCRIPT)
    r = subprocess.run([sys.executable, str(script)], cwd=ROOT, capture_output=True, text=True, timeout=120,
                       env={**os.environ, "PYTHONPATH": ROOT})  # fmt: skip
    assert r.returncode == 0, r.stderr[-3000:]
    assert int(r.stdout.strip().splitlines()[-1]) > 50  # biyon's kernels and funcs, the solutions', the class's
