"""`biyon doctor` tells the truth about this machine: run as a user would, with and without Vulkan, a display,
bubblewrap, a working Taichi and a Japanese font (each taken away through the environment alone)."""

import os
import shutil

import pytest
from conftest import biyon

from app.draw import text

NEEDS = [tool for tool in ("Xvfb", "bwrap") if shutil.which(tool) is None]
pytestmark = pytest.mark.skipif(bool(NEEDS), reason=f"needs {', '.join(NEEDS)} (scripts/setup.sh installs them)")

NO_VULKAN = {"VK_ICD_FILENAMES": "/nonexistent/icd.json", "VK_DRIVER_FILES": "/nonexistent/icd.json"}


def doctor(**env):
    base = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = biyon("doctor", env={**base, **env})
    lines = {line.split()[1]: line for line in r.stdout.splitlines() if line[:3] in ("ok ", "-- ", "!! ")}
    return r, lines


def test_everything_present(display):
    from test_text import japanese_font

    font = japanese_font()  # or a failure where scripts/setup.sh could have installed one, a skip elsewhere
    r, lines = doctor(DISPLAY=display)
    assert r.returncode == 0, r.stdout + r.stderr
    assert set(lines) == {"python", "taichi", "vulkan+ggui", "display", "sandbox", "ffmpeg", "japanese"}
    assert all(line.startswith("ok ") for line in lines.values()), r.stdout
    assert "--arch auto runs on the CPU" in lines["taichi"]  # no CUDA here
    assert f"the verdict window draws Japanese with {font} (Pillow)" in lines["japanese"]
    assert "the live window can open here" in r.stdout and len(r.stdout.splitlines()) <= 8


def test_no_display_means_no_window_and_says_what_to_do():
    r, lines = doctor(BIYON_JA_FONT="none")  # and no Japanese font: a note, the window's verdict in English
    assert r.returncode == 1
    assert lines["display"].startswith("!! ") and "DISPLAY is not set" in lines["display"]
    assert "Xvfb" in lines["display"] and lines["vulkan+ggui"].startswith("ok ")
    assert lines["japanese"].startswith("-- ") and "no Japanese font: the window's verdict is in English" in r.stdout
    assert "fonts-ipafont-gothic" in lines["japanese"]


@pytest.mark.slow  # each case is a doctor run; the everyday tier keeps present, no display, no Vulkan
def test_a_display_that_nobody_serves_is_not_a_display(tmp_path):
    r, lines = doctor(DISPLAY=":987")
    assert r.returncode == 1 and "no X server answers" in lines["display"]


def test_no_vulkan(display):
    r, lines = doctor(DISPLAY=display, **NO_VULKAN)
    assert r.returncode == 1
    assert lines["vulkan+ggui"].startswith("!! ") and "Vulkan must be available" in lines["vulkan+ggui"]
    assert "mesa-vulkan-drivers" in lines["vulkan+ggui"]


@pytest.mark.slow  # each case is a doctor run; the everyday tier keeps present, no display, no Vulkan
def test_no_bubblewrap_is_a_note_not_a_failure(display, tmp_path):
    r, lines = doctor(DISPLAY=display, PATH=str(tmp_path))  # nothing on PATH: no bwrap
    assert r.returncode == 0, r.stdout
    assert lines["sandbox"].startswith("-- ") and "no bubblewrap" in lines["sandbox"]
    assert "--no-sandbox" in lines["sandbox"]


def test_a_taichi_that_does_not_start(display, tmp_path):
    fake = tmp_path / "taichi"
    fake.mkdir()
    (fake / "__init__.py").write_text("raise ImportError('libtaichi_python.so: cannot open shared object file')\n")
    r, lines = doctor(DISPLAY=display, PYTHONPATH=str(tmp_path))
    assert r.returncode == 1
    assert lines["taichi"].startswith("!! ") and "cannot open shared object file" in lines["taichi"]
    assert "not tried" in lines["vulkan+ggui"]
    font = text.japanese_font()  # looked for without Taichi (app/draw/text.py)
    assert lines["japanese"].startswith("ok " if font else "-- ") and (font or "") in lines["japanese"], r.stdout
