"""The classroom window's framing, as a screenshot shows it: every knot of task 8 inside the area right of the panel
at the start and while the net hangs, knots drawn as 7-px squares (red free, blue fixed), the view re-centred when
the panel folds, 2D tasks centred too, and picking on what is drawn. Headless here; under Xvfb in test_window."""

import numpy as np
import pytest
from test_render import colour_mask

from app.window.controls import Controller
from app.window.grab import pick

SIZE = (960, 540)
PANEL_PX = 0.27 * SIZE[0]  # app/demo.py's PANEL

KEEPS_TAICHI = True  # the window lives across the module's tests (conftest.py starts Taichi afresh between others)


@pytest.fixture(scope="module")
def window():
    from app.draw.gui import open_window

    try:
        return open_window("framing", SIZE, show=False)
    except RuntimeError as exc:
        pytest.skip(f"no Vulkan for GGUI here: {exc}")


def shot(window, ctl):
    from app.draw.drawing import Drawing, draw_all
    from app.draw.gui import frame_rgb

    drawing = Drawing(ctl.scenes[0], ctl.view)
    draw_all(window, [drawing])
    img = frame_rgb(window)
    drawing.destroy()
    return img


def inside(px, left, margin=3.5):
    return bool(np.all((px[:, 0] >= left + margin) & (px[:, 0] <= SIZE[0] - margin))) and bool(
        np.all((px[:, 1] >= margin) & (px[:, 1] <= SIZE[1] - margin))
    )


def square_size(img, p, colour):
    """The width and height (px) of the `colour` blob around pixel p (x, y up)."""
    h = img.shape[0]
    rows, cols = np.nonzero(colour_mask(img, colour))
    ys = h - 1 - rows
    near = (np.abs(cols - p[0]) <= 8) & (np.abs(ys - p[1]) <= 8)
    return cols[near].max() - cols[near].min() + 1, ys[near].max() - ys[near].min() + 1


def test_task8_is_framed_right_of_the_panel_and_knots_are_7px(window):
    ctl = Controller("8", settings={"precision": "f64", "arch": "cpu"}, size=SIZE, panel_px=PANEL_PX)
    sc = ctl.scenes[0]
    for frames in (0, 150, 150):  # the start, falling, hanging
        sc.advance(frames)
        x = sc.state()[0]
        px = ctl.view.project(x)
        assert inside(px, PANEL_PX), (frames, px.min(axis=0), px.max(axis=0))
        img = shot(window, ctl)
        assert not colour_mask(img, "red")[:, : int(PANEL_PX)].any()  # nothing under the panel
        gaps = np.linalg.norm(px[:, None] - px[None], axis=2) + 1e9 * np.eye(len(px))
        alone = np.flatnonzero(gaps.min(axis=1) > 12)[:6]  # knots whose square no other touches
        assert len(alone) >= 2, frames
        for i in alone:
            w, h = square_size(img, px[i], "blue" if sc.pinned()[i] else "red")
            assert 6 <= w <= 8 and 6 <= h <= 8, (frames, i, w, h)
        assert pick(ctl.view, x, tuple(px[alone[0]])) == alone[0]  # picking works on what is drawn
    spread = np.ptp(px, axis=0)
    assert spread[0] > 0.3 * (SIZE[0] - PANEL_PX) and spread[1] > 0.2 * SIZE[1]  # framed, not a speck


def test_folding_the_panel_recentres_the_view(window):
    ctl = Controller("8", settings={"precision": "f64", "arch": "cpu"}, size=SIZE, panel_px=PANEL_PX)
    x = ctl.scenes[0].state()[0]
    shown = ctl.view.project(x).mean(axis=0)
    assert shown[0] == pytest.approx(PANEL_PX + (SIZE[0] - PANEL_PX) / 2, abs=40)
    ctl.key("p")
    assert not ctl.panel and ctl.left == 0
    folded = ctl.view.project(x)
    assert inside(folded, 0) and folded.mean(axis=0)[0] == pytest.approx(SIZE[0] / 2, abs=40)
    ctl.key("p")
    assert ctl.panel and ctl.view.project(x).mean(axis=0)[0] == pytest.approx(shown[0])


def test_2d_tasks_are_centred_in_the_free_area(window):
    ctl = Controller("4", settings={"precision": "f64", "arch": "cpu"}, size=SIZE, panel_px=PANEL_PX)
    x = ctl.scenes[0].state()[0]
    px = ctl.view.project(x)
    assert inside(px, PANEL_PX)
    assert ctl.view.project(np.zeros((1, 2)))[0, 0] == pytest.approx(PANEL_PX + (SIZE[0] - PANEL_PX) / 2)
    img = shot(window, ctl)
    w, h = square_size(img, px[2], "red")
    assert 6 <= w <= 8 and 6 <= h <= 8
