"""One real window under Xvfb: every task runs a few frames, keys switch task and integrator, the mouse toggles
and drags knots, and the window closes cleanly on q."""

import json
import os
import shutil
import subprocess
import sys
import time

import pytest
from conftest import ROOT

NEEDS = [tool for tool in ("Xvfb", "xdotool") if shutil.which(tool) is None]
pytestmark = [
    pytest.mark.skipif(bool(NEEDS), reason=f"needs {', '.join(NEEDS)} (scripts/setup.sh installs them)"),
    pytest.mark.slow,  # a real window under Xvfb
]


DEMO = {}  # the demo that start_demo started: what xdo reports when its window is gone


def find_window(env):
    """The newest visible window of the demo (xdotool search waits for one)."""
    found = subprocess.run(
        ["xdotool", "search", "--sync", "--onlyvisible", "--name", "Biyooooooooon"],
        env=env,
        timeout=120,
        capture_output=True,
        text=True,
    )
    return found.stdout.split()[-1]


def xdo(env, *args):
    done = subprocess.run(["xdotool", *args], env=env, timeout=30, capture_output=True, text=True)
    if done.returncode:
        proc = DEMO.get("proc")
        gone = proc is not None and proc.poll() is not None
        err = proc.communicate(timeout=60)[1][-3000:] if gone else "(the demo still runs)"
        pytest.fail(f"xdotool {' '.join(args)}: {done.stderr.strip()}; demo exit {proc and proc.returncode}: {err}")


def close_with(proc, env, wid, key):
    """Send the key that closes the window; the demo's exit. The window can close on the key's press, before
    xdotool sends its release to that window, and xdotool then exits 1 with BadWindow (CI met it twice): that
    is a close, if the demo then exits."""
    done = subprocess.run(["xdotool", "key", "--window", wid, key], env=env, timeout=30, capture_output=True, text=True)
    try:
        out, err = proc.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        pytest.fail(f"the demo ran on 120 s after {key} (xdotool exit {done.returncode}: {done.stderr.strip()})")
    if done.returncode and "BadWindow" not in done.stderr:
        pytest.fail(f"xdotool key {key}: {done.stderr.strip()}")
    assert proc.returncode == 0, err
    return out, err


def start_demo(display, tmp_path, *args, cwd=ROOT):
    """The demo with `args` on the display, its --stats in tmp_path; (process, env, window id, stats path)."""
    env = dict(os.environ, DISPLAY=display, ENABLE_TAICHI_HEADER_PRINT="0")
    stats = tmp_path / "stats.json"
    proc = subprocess.Popen(
        [sys.executable, "-m", "app", "demo", *args, "--stats", str(stats)],
        cwd=cwd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    DEMO["proc"] = proc
    wid = find_window(env)
    time.sleep(1.0)
    return proc, env, wid, stats


def press_keys(display, tmp_path, task, keys, pause, settle, first=0.0):
    """Start the demo on `task`, wait `first` s, send `keys` `pause` s apart, wait `settle` s, quit with q; its
    --stats."""
    proc, env, wid, stats = start_demo(display, tmp_path, "--task", task)
    time.sleep(first)
    for key in keys:
        xdo(env, "key", "--window", wid, key)
        time.sleep(pause)
    time.sleep(settle)
    close_with(proc, env, wid, "q")
    return json.loads(stats.read_text())


def test_keys_visit_every_task_and_switch_integrators(display, tmp_path):
    keys = ["Right"] * 7 + ["Tab", "Tab", "shift+Tab", "c", "space", "s", "g", "d", "h", "r"]
    data = press_keys(display, tmp_path, "1", keys, 0.4, 2.0, first=3.0)  # task 1 runs frames before the keys
    visited = [s["to"] for s in data["switch_s"]]
    assert [v.split()[1] for v in visited[:7]] == ["2", "3", "4", "5", "6", "7", "8"], visited
    assert visited[7:10] == ["task 8 heun-seed", "task 8 heun", "task 8 heun-seed"], visited
    assert data["task_at_exit"] == "8" and data["integrator_at_exit"] == "heun-seed"
    # task 1 ran frames ("fps_by_task" needs three: 3 s before the first key; a fresh clone's run at acbc147 had
    # 3 frames in all when the keys came 1 s after the window). No frame count beyond that: on a cold Taichi cache
    # the burst of keys queues behind ten compiles, and q can arrive a frame after the last switch.
    assert "1" in data["fps_by_task"] and data["frames"] >= 3, data
    split = data["frame_ms_by_task"]["1"]  # the frame's split, median ms per phase (README: the drape's table)
    assert set(split) == {"physics", "buffers", "panel", "show"} and all(v >= 0 for v in split.values())
    assert sum(split.values()) <= 1.5 * 1000 / data["fps_by_task"]["1"]  # medians of parts of the frame


def test_a_scene_says_it_is_compiling_before_its_first_frame_only(display, tmp_path):
    """The window cannot draw while Taichi compiles a scene (up to a minute cold): before a scene's first frame it
    shows a "compiling" notice, and a scene it has run before needs none. c, c, c: the comparison's scene is
    new, then gone, then back (compiled)."""
    # 3 s before the first c: a c that comes while task 8 still compiles (a cold cache on a busy machine) makes one
    # notice for both scenes (a fresh-clone run at 0.6 s)
    data = press_keys(display, tmp_path, "8", ["c", "c", "c"], 0.6, 1.0, first=3.0)
    notices = data["compiling"]
    assert notices[0] == f"task 8 {data['integrator_at_exit']}", notices
    assert len(notices) == 2 and notices[1].startswith("task 8 ") and notices[1] != notices[0], notices
    from sim import runtime

    threads = "one thread" if runtime.threads() == 1 else "at most 4096: serial"  # the window's are this process's
    assert data["plans"][notices[0]] == [
        f"plan: knots, serial (100 knots, 100 knot-substeps a frame, under 8192 for the lanes; {threads})"
    ], data["plans"]


def test_tab_after_shift_tab_goes_forward(display, tmp_path):
    """Keys read in one slow frame keep their order: Shift+Tab then Tab is back then forward (the PRESS and
    RELEASE lists read apart took that Tab as shifted, and went back twice)."""
    keys = ["Tab", "shift+Tab", "Tab", "shift+Tab", "Tab"]  # quicker than the first compiles: they queue
    data = press_keys(display, tmp_path, "8", keys, 0.4, 1.0)
    went = [s["to"] for s in data["switch_s"]]
    assert len(went) == 5 and went[0] == went[2] == went[4] and went[1] == went[3] != went[0], went


def test_mouse_toggles_and_drags_like_the_helper(display, tmp_path):
    # window 960x540, origin at its centre, 2.4 px per unit, xdotool's y runs down
    def pixel(x, y):  # the helper's 2.4 px a unit, centred in the area right of the panel (27 % of 960 px)
        left = 0.27 * 960
        return str(round(left + (960 - left) / 2 + 2.4 * x)), str(round(270 - 2.4 * y))

    proc, env, wid, stats = start_demo(display, tmp_path, "--task", "4", "--paused")
    xdo(env, "mousemove", "--window", wid, *pixel(-76.08, 24.72))  # star point 2
    xdo(env, "click", "--window", wid, "3")
    # GGUI's events carry no position: the window reads the cursor when it handles one, so a frame that comes late
    # on a busy machine would take this click at the next point (it did, once in a fresh-clone run)
    time.sleep(1.0)
    xdo(env, "mousemove", "--window", wid, *pixel(76.08, 24.72))  # star point 3
    xdo(env, "mousedown", "--window", wid, "1")
    time.sleep(1.0)  # each step a frame of its own, on a busy machine too (as the right click above)
    xdo(env, "mousemove", "--window", wid, *pixel(90.0, 70.0))
    time.sleep(1.0)  # a fresh-clone run once let go at the press's point after 0.3 s
    xdo(env, "mouseup", "--window", wid, "1")
    time.sleep(0.5)
    close_with(proc, env, wid, "Escape")
    data = json.loads(stats.read_text())
    assert data["fixed_at_exit"] == [0, 2]
    x3 = data["x_at_exit"][3]
    assert abs(x3[0] - 90.0) < 0.5 and abs(x3[1] - 70.0) < 0.5, x3


def test_task8_in_the_window_is_framed_right_of_the_panel(display, tmp_path):
    """The real window's screenshot: every knot of the hanging net in the area right of the panel, 7-px squares."""
    import imageio.v3 as iio
    import numpy as np
    from test_framing import inside, square_size

    shot = tmp_path / "task8.png"
    proc, env, wid, stats = start_demo(display, tmp_path, "--task", "8", "--frames", "150", "--screenshot", str(shot))
    out, err = proc.communicate(timeout=180)
    assert proc.returncode == 0, err
    data = json.loads(stats.read_text())
    left, width = data["free_area_px"]
    assert left == pytest.approx(0.27 * 960) and width == 960
    px = np.array(data["knots_px_at_exit"])
    assert inside(px, left)
    img = iio.imread(shot)
    assert img.shape[:2] == (540, 960)
    gaps = np.linalg.norm(px[:, None] - px[None], axis=2) + 1e9 * np.eye(len(px))
    for i in np.flatnonzero(gaps.min(axis=1) > 12)[:4]:
        fixed = i in data["fixed_at_exit"]
        w, h = square_size(img, px[i], "blue" if fixed else "red")
        assert 6 <= w <= 8 and 6 <= h <= 8, (i, w, h)


FLAT = """
import taichi as ti


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    for i in position:
        position[i].y = 7.0  # every knot on one height: a behaviour no solution has
        velocity[i] = velocity[i] * 0
"""
STUCK_AFTER = """
calls = 0


def update(position, velocity, fixed):
    global calls
    calls += 1
    while calls > 12:  # never returns, after a few good frames
        pass
"""


def test_a_students_file_is_live_in_the_window(display, tmp_path):
    """demo --solution: a save shows its new behaviour, a broken save keeps the last good file and says why, a
    stuck update() leaves the window running and says so; the verdict and the exchange's cost are in --stats."""
    mine = tmp_path / "mine8.py"
    mine.write_text(open(os.path.join(ROOT, "exercises", "solutions", "task8.py")).read())
    proc, env, wid, stats = start_demo(display, tmp_path, "--task", "8", "--solution", str(mine), "--lang", "en")

    def save(text, wait):
        mine.write_text(text)
        later = time.time_ns() + 10**9
        os.utime(mine, ns=(later, later))
        time.sleep(wait)

    time.sleep(2.0)
    save(FLAT, 4.0)
    save("def update(:\n", 3.0)
    xdo(env, "key", "--window", wid, "r")  # the last good file (FLAT) from the start
    time.sleep(1.0)
    save(STUCK_AFTER, 8.0)
    xdo(env, "key", "--window", wid, "p")  # the window still answers keys
    time.sleep(1.0)
    out, err = close_with(proc, env, wid, "q")
    data = json.loads(stats.read_text())
    live = data["live"]
    oks = [r["ok"] for r in live["reloads"]]
    assert oks == [True, False, True], live["reloads"]
    assert "does not load: SyntaxError" in err and "the last good version keeps running" in err, err
    assert "did not return within 3 s" in data["banner"], data["banner"]
    assert data["free_area_px"][0] == 0  # p folded the panel while the file was stuck
    assert all(abs(x[1] - 7.0) < 1e-6 for x in data["x_at_exit"])  # FLAT's frames, kept when STUCK stopped
    assert live["sandbox"] in ("bwrap", "none") and live["exchange_ms"] < 50
    assert live["verdict"] != "not run"  # the checker started after the good loads


def test_the_verdict_rings_the_knot_and_is_drawn_in_japanese(display, tmp_path):
    """A student's file that fails, with --lang ja: once its verdict is in, the window rings the knot that the
    shrunk counterexample names, where that knot is now (the screenshot's orange ring around its pixel), and the
    verdict's box at the window's right is the Japanese text image, pixel for pixel what Pillow draws of its lines
    (GGUI's own font has none: app/window/textbox.py), with no imgui window over it."""
    import imageio.v3 as iio
    import numpy as np
    from test_text import japanese_font

    from app.draw import text

    japanese_font()  # or a failure where scripts/setup.sh could have installed one, a skip that says why elsewhere
    mine = tmp_path / "mine4.py"
    solution = open(os.path.join(ROOT, "exercises", "solutions", "task4.py")).read()
    # a middle knot's two springs averaged: the chain hangs lower, and stays in the view
    mine.write_text(solution.replace("acc[i] = f / m", "acc[i] = f / m / ti.select((i > 0) & (i < n - 1), 2.0, 1.0)"))
    shot = tmp_path / "ring.png"
    args = ["--task", "4", "--solution", str(mine), "--lang", "ja", "--frames", "1500", "--screenshot", str(shot)]
    proc, env, wid, stats = start_demo(display, tmp_path, *args)
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == 0, err
    data = json.loads(stats.read_text())
    ring = data.get("ring")
    assert ring and ring["frames"] > 0, (data["live"].get("verdict"), err[-2000:])
    img = iio.imread(shot)[..., :3].astype(int)
    x, y = ring["px"]
    # the window's pixels count up from the bottom, and pixel i's centre is at i + 0.5
    row, col = img.shape[0] - y - 0.5, x - 0.5

    def is_orange(p):
        return p[0] > 150 and 30 < p[1] < 140 and p[2] < 90

    def orange_near(t):
        """Orange within 2 px of the ring's radius along the ray at angle t: a 2 px line rasterised at a
        sub-pixel centre lands a pixel either side of the exact radius."""
        return any(is_orange(img[int(round(row - r * np.sin(t))), int(round(col + r * np.cos(t)))])
                   for r in np.arange(9.0, 13.01, 0.5))  # fmt: skip

    a = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    on = [orange_near(t) for t in a]
    assert sum(on) >= 12, (on, x, y)  # most of the circle is drawn (a spring or a knot may cross it)
    inside = [img[int(round(row - 5 * np.sin(t))), int(round(col + 5 * np.cos(t)))] for t in a]
    assert sum(is_orange(p) for p in inside) <= 2, inside  # a ring around the knot, not a disc or a blot

    box = data["textbox"]
    said = [t for t, _ in box["lines"]]
    assert said[0].startswith("8/10 合格") and any(t.startswith("不合格 ") for t in said), said
    left, top, width, height = box["box_px"]
    assert left + width == 960 and top == 0 and width == round(0.27 * 960)  # where the English box would be
    lines = [(t, tuple(c)) for t, c in box["lines"]]
    coverage, colour = text.rasterize(
        lines, text.load(box["font"], box["font_px"]), width, box["line_px"], box["pad_px"]
    )
    bg = np.array(box["background"])
    want = np.rint(255 * (bg + (colour - bg) * coverage[..., None]))
    got = img[top : top + height, left : left + width]
    assert got.shape == want.shape and (coverage > 0).sum() > 2000, (got.shape, want.shape)
    wrong = np.abs(got - want).max(axis=2) > 3
    assert wrong.sum() <= 0.001 * wrong.size, np.argwhere(wrong)[:10]  # every text pixel, and nothing over them
