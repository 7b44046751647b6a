"""The panel shows what runs (issue 37, item 5): with a student's file in the window, the values that the panel's
sliders show, the scene's constants (which the meter and the energy read) and the constants that the file's
child runs are the same, through saves, slider moves, resets and a task change. No window: the Controller is
what the panel reads and calls (app/window/panel.py)."""

import os
import time

import numpy as np
import pytest
from conftest import ROOT, scene
from test_student import controller, save, until

SOL = os.path.join(ROOT, "exercises", "solutions")


def settled(ctl, student):
    """Frames until no load is under way or wanted, and the scene has run a frame of the child that runs now."""

    def done():
        return student.candidate is None and student._wanted() is None

    until(ctl, done)
    start = ctl.scenes[0].frame
    until(ctl, lambda: ctl.scenes[0].frame >= start + 2)


def shown_and_run(ctl, student):
    """Each constant as (the panel's slider, the scene's config, the scene's field, the file's child)."""
    p, sc = ctl.params, ctl.scenes[0]
    run = student.info["constants"]  # the module's values in the child that answers the frames
    return {
        "k": (p["k"], sc.cfg.k, sc.k[None], run["k"]),
        "m": (p["m"], sc.cfg.m, sc.m[None], run["m"]),
        "dt": (p["dt"], sc.cfg.dt, sc.dt, run["dt"]),
        "c": (p["c"] if p["damper"] else 0.0, sc.cfg.c, sc.c[None], run["c"]),
        "g": (p["gmag"] if p["gravity"] else 0.0, float(np.linalg.norm(sc.cfg.g)), float(np.linalg.norm(run["g"]))),
    }


def agree(ctl, student, **expected):
    got = shown_and_run(ctl, student)
    for name, values in got.items():
        assert np.allclose(values, values[0], rtol=1e-6), (name, got)
    for name, value in expected.items():
        assert got[name][0] == pytest.approx(value, rel=1e-6), (name, got)
    return got


@pytest.mark.slow  # a student's file in its child, reloaded five times
def test_the_panel_shows_the_constants_that_run(tmp_path):
    path = tmp_path / "mine6.py"
    text = open(os.path.join(SOL, "task6.py")).read()
    assert "k = 300.0" in text and "c = 5.0" in text
    path.write_text(text)
    ctl, student = controller(path, 6)
    try:
        settled(ctl, student)
        agree(ctl, student, k=300.0, c=5.0)
        limit_300 = ctl.meter(now=time.monotonic() + 10)[1].stable_dt

        save(path, text.replace("k = 300.0", "k = 600.0"))  # the save: the checker says k is 600
        until(ctl, lambda: len(student.reloads) == 1)
        settled(ctl, student)
        agree(ctl, student, k=600.0, c=5.0)
        limit_600 = ctl.meter(now=time.monotonic() + 10)[1].stable_dt  # the meter at the file's k
        assert limit_600 < 0.8 * limit_300, (limit_300, limit_600)
        ref = scene(6, k=600.0)  # the energy at the file's k, from the same state
        x, v = ctl.scenes[0].state()
        ref.set_state(x, v)
        assert ctl.energy() == pytest.approx(ref.energy(), rel=1e-9)

        ctl.set("k", 900.0)  # a slider: the file runs with it
        ctl.key("d")  # the damper off: the file's c is 0
        settled(ctl, student)
        agree(ctl, student, k=900.0, c=0.0)
        assert student.overrides == {"k": 900.0, "c": 0.0}

        ctl.reset()
        settled(ctl, student)
        agree(ctl, student, k=900.0, c=0.0)

        save(path, text.replace("k = 300.0", "k = 450.0"))  # a save is the file's word again
        until(ctl, lambda: student.reloads[-1]["reason"] == "save" and len(student.reloads) == 3)
        settled(ctl, student)
        agree(ctl, student, k=450.0, c=5.0)

        ctl.set("k", 1200.0)
        settled(ctl, student)
        ctl.key("Right")  # a task change: with a file, its task afresh, as the file writes it
        settled(ctl, student)
        agree(ctl, student, k=450.0, c=5.0)
    finally:
        student.close()
