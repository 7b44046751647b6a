"""The energy chart, the arrows, slow motion and recording in a real window under Xvfb, driven by the keys a
teacher presses (issue 37): one run of task 5 in a duel, in a folder of its own (where `o` records), its --stats,
its screenshot and its two recordings."""

import json
import subprocess
import time

import numpy as np
import pytest
from test_window import NEEDS, start_demo, xdo

pytestmark = [
    pytest.mark.skipif(bool(NEEDS), reason=f"needs {', '.join(NEEDS)} (scripts/setup.sh installs them)"),
    pytest.mark.slow,  # a real window under Xvfb
]


def near(img, px, colour_test):
    """How many of the pixels px (x right, y up from the bottom-left) have a pixel that passes within 2 px."""
    h, w = img.shape[:2]
    hits = 0
    for x, y in px:
        row, col = int(round(h - y)), int(round(x))
        if 2 <= row < h - 2 and 2 <= col < w - 2:
            patch = img[row - 2 : row + 3, col - 2 : col + 3].reshape(-1, 3)
            hits += bool(colour_test(patch).any())
    return hits


def _recorded_bytes(folder):
    """The bytes under `folder` but the test's own files: a recording being staged, or saved."""
    own = {"stats.json", "chart.png"}
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file() and p.name not in own)


def wait_for(condition, proc, timeout=120):
    """Poll `condition` until it holds; fails if the window ends first or `timeout` s pass."""
    end = time.monotonic() + timeout
    while not condition():
        assert proc.poll() is None and time.monotonic() < end, "the window ended (or timed out) first"
        time.sleep(0.1)


def test_the_chart_arrows_and_slow_motion_in_a_duel_in_the_window(display, tmp_path):
    import imageio.v3 as iio
    import imageio_ffmpeg

    shot = tmp_path / "chart.png"
    args = ["--task", "5", "--compare", "explicit-euler,semi-implicit-euler", "--set", "substeps=32"]
    args += ["--frames", "300", "--screenshot", str(shot)]
    proc, env, wid, stats = start_demo(display, tmp_path, *args, cwd=tmp_path)  # `o` records into its folder
    # the chart on, velocity arrows, a quarter of full speed; a short recording, then one until the window closes.
    # Each `o` only once the one before has shown in the folder: keys that arrive while the scenes compile are all
    # read in one frame, and a recording started and stopped in one frame has no frame to save
    for key in ("e", "a", "t", "t"):
        xdo(env, "key", "--window", wid, key)
    xdo(env, "key", "--window", wid, "o")
    wait_for(lambda: _recorded_bytes(tmp_path) > 20_000, proc)  # the first recording's frames are coming
    xdo(env, "key", "--window", wid, "o")
    wait_for(lambda: list(tmp_path.glob("*.mp4")), proc)  # stopped: moved into place
    xdo(env, "key", "--window", wid, "o")
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == 0, err
    data = json.loads(stats.read_text())
    assert data["slow"] == 4 and data["scene_frames_at_exit"] < 0.5 * data["frames"], data["frames"]
    assert data["period_line"].startswith("lowest mode's period "), data["period_line"]
    chart = data["chart"]
    assert chart["shown"] and data["chart_frames"] > 0
    explicit, semi = (np.array(chart["totals"][m]) for m in ("explicit-euler", "semi-implicit-euler"))
    assert explicit[-1] > 1.05 * explicit[0] and np.ptp(semi) < 0.03 * abs(semi[0]), (explicit[::10], semi[::10])

    img = iio.imread(shot)[..., :3].astype(int)
    h, w = img.shape[:2]
    x0, y0, x1, y1 = chart["box"]  # canvas coordinates, y up
    inside = img[int((1 - y1) * h) + 3 : int((1 - y0) * h) - 3, int(x0 * w) + 3 : int(x1 * w) - 3]
    r, g, b = inside[..., 0], inside[..., 1], inside[..., 2]
    background = (inside >= 250).all(axis=2).mean()  # white: the scene's own background
    orange = ((r > 200) & (g > 90) & (g < 170) & (b < 80)).sum()  # semi-implicit Euler's total
    black = (inside.max(axis=2) < 60).sum()  # explicit Euler's total
    red, green = ((r > 150) & (g < 80) & (b < 80)).sum(), ((g > 110) & (r < 80) & (b < 100)).sum()
    assert background > 0.5 and min(orange, black, red, green) > 40, (background, orange, black, red, green)

    arrows = data["arrows"]
    assert arrows["mode"] == "velocity" and all(3 <= len(t) <= 5 for t in arrows["tips_px"]), arrows  # p0 is fixed
    dark = near(img, arrows["tips_px"][0], lambda p: p.max(axis=1) < 80)
    orange_tips = near(img, arrows["tips_px"][1], lambda p: (p[:, 0] > 200) & (p[:, 1] > 90) & (p[:, 2] < 80))
    assert dark >= 3 and orange_tips >= 3, (dark, orange_tips, arrows)

    rec = data["recorded"]
    assert rec["error"] is None and len(rec["saved"]) == 2, rec
    assert sorted(str(p) for p in tmp_path.glob("*.mp4")) == sorted(rec["saved"]), rec  # nothing staged is left
    for path in rec["saved"]:
        probe = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-i", path], capture_output=True, text=True)
        assert "Video: h264" in probe.stderr and "yuv420p" in probe.stderr, probe.stderr[-800:]
    frames = list(imageio_ffmpeg.read_frames(rec["saved"][-1]))[1:]  # the first item is the video's metadata
    assert len(frames) == rec["frames"] > 10, (len(frames), rec)
    last = np.frombuffer(frames[-1], np.uint8).reshape(h, w, 3).astype(int)
    assert np.abs(last - img).mean() < 4.0  # the last frame recorded is the one drawn (H.264 is lossy)
