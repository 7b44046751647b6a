"""A student's file running live: the same fields, mouse and drawing as the reference scene."""

import os

import numpy as np
import pytest
from conftest import ROOT, biyon, scene, tier

from app.controls import Controller
from app.student import Student, StudentScene, configure, load
from sim import ConfigError, build

SOL = os.path.join(ROOT, "exercises", "solutions")


@pytest.mark.parametrize("task", tier([6, 8], {6}))
def test_reference_solution_runs_like_the_scene(task):
    module = load(os.path.join(SOL, f"task{task}.py"))
    cfg = configure(build(str(task), settings={"precision": "f64", "arch": "cpu"}), module)
    student, ref = StudentScene(cfg, module), scene(task)
    student.advance(60)
    ref.advance(60)
    np.testing.assert_allclose(student.state()[0], ref.state()[0], atol=1e-9)


@pytest.mark.slow
def test_controller_runs_a_solution_and_duels_the_answer_key():
    module = load(os.path.join(SOL, "task6.py"))
    ctl = Controller("6", settings={"precision": "f64", "arch": "cpu"}, student=Student(module))
    ctl.key("Right")
    assert ctl.task == "6"  # a student's file stays on its task
    ctl.key("c")
    assert isinstance(ctl.scenes[0], StudentScene) and not isinstance(ctl.scenes[1], StudentScene)
    for _ in range(30):
        ctl.step()
    assert ctl.distance() < 1e-9 and ctl.scenes[0].frame == 30


def test_a_raising_update_pauses_with_a_banner(tmp_path):
    path = tmp_path / "bad.py"
    path.write_text("def update(position, velocity, fixed):\n    raise ValueError('oops')\n")
    ctl = Controller("4", settings={"precision": "f64", "arch": "cpu"}, student=Student(load(str(path))))
    ctl.step()
    assert ctl.paused and "oops" in ctl.banner


def test_broken_solution_is_one_line(tmp_path):
    path = tmp_path / "broken.py"
    path.write_text("def update(:\n")
    with pytest.raises(ConfigError, match="does not load: SyntaxError"):
        load(str(path))
    with pytest.raises(ConfigError, match="does not exist"):
        load(str(tmp_path / "none.py"))


@pytest.mark.slow
def test_render_a_solution(tmp_path):
    r = biyon(
        "render", "--task", "8", "--solution", os.path.join(SOL, "task8.py"), "--frames", "10", "--out", str(tmp_path)
    )
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "task8.gif").stat().st_size > 1000
