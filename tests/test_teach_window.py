"""The energy chart and slow motion in a real window under Xvfb, driven by the keys a teacher presses (issue 37):
one run of task 5 in a duel, its --stats and its screenshot."""

import json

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


def test_the_chart_arrows_and_slow_motion_in_a_duel_in_the_window(display, tmp_path):
    import imageio.v3 as iio

    shot = tmp_path / "chart.png"
    args = ["--task", "5", "--compare", "explicit-euler,semi-implicit-euler", "--set", "substeps=32"]
    proc, env, wid, stats = start_demo(display, tmp_path, *args, "--frames", "300", "--screenshot", str(shot))
    for key in ("e", "a", "t", "t"):  # the chart on, velocity arrows, then a quarter of full speed
        xdo(env, "key", "--window", wid, key)
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == 0, err
    data = json.loads(stats.read_text())
    assert data["slow"] == 4 and data["scene_frames_at_exit"] < 0.5 * data["frames"], data["frames"]
    chart = data["chart"]
    assert chart["shown"] and data["chart_frames"] > 0
    explicit, semi = (np.array(chart["totals"][m]) for m in ("explicit-euler", "semi-implicit-euler"))
    assert explicit[-1] > 1.05 * explicit[0] and np.ptp(semi) < 0.03 * abs(semi[0]), (explicit[::10], semi[::10])

    img = iio.imread(shot)[..., :3].astype(int)
    h, w = img.shape[:2]
    x0, y0, x1, y1 = chart["box"]  # canvas coordinates, y up
    inside = img[int((1 - y1) * h) + 3 : int((1 - y0) * h) - 3, int(x0 * w) + 3 : int(x1 * w) - 3]
    r, g, b = inside[..., 0], inside[..., 1], inside[..., 2]
    background = (np.abs(inside - 245) <= 3).all(axis=2).mean()
    orange = ((r > 200) & (g > 90) & (g < 170) & (b < 80)).sum()  # semi-implicit Euler's total
    black = (inside.max(axis=2) < 60).sum()  # explicit Euler's total
    red, green = ((r > 150) & (g < 80) & (b < 80)).sum(), ((g > 110) & (r < 80) & (b < 100)).sum()
    assert background > 0.5 and min(orange, black, red, green) > 40, (background, orange, black, red, green)

    arrows = data["arrows"]
    assert arrows["mode"] == "velocity" and all(3 <= len(t) <= 5 for t in arrows["tips_px"]), arrows  # p0 is fixed
    dark = near(img, arrows["tips_px"][0], lambda p: p.max(axis=1) < 80)
    orange_tips = near(img, arrows["tips_px"][1], lambda p: (p[:, 0] > 200) & (p[:, 1] > 90) & (p[:, 2] < 80))
    assert dark >= 3 and orange_tips >= 3, (dark, orange_tips, arrows)
