"""The drawing layer and `biyon render`: pixels where the helpers' mappings put them, frames that move when
the task moves, GIFs written whole."""

import math

import numpy as np
import pytest
from conftest import biyon, scene

from sim.setup.settings import STAR

KEEPS_TAICHI = True  # the window lives across the module's tests (conftest.py starts Taichi afresh between others)


@pytest.fixture(scope="module")
def window():
    from app.draw.gui import open_window

    try:
        return open_window("test", (640, 480), show=False)
    except RuntimeError as exc:  # the suite's set-up installs lavapipe; without it say why
        pytest.skip(f"no Vulkan for GGUI here: {exc}")


def draw(window, sc, view=None):
    from app.draw.drawing import Drawing
    from app.draw.gui import frame_rgb
    from app.draw.view import view_for

    Drawing(sc, view or view_for(sc.cfg)).draw(window)
    return frame_rgb(window)


def colour_mask(img, colour):
    r, g, b = (img[..., i].astype(int) for i in range(3))
    if colour == "red":
        return (r > 180) & (g < 90) & (b < 90)
    return (b > 180) & (r < 90) & (g < 120)


def blob_centre(img, pixel, colour, radius=6):
    """Centroid (x, y up) of `colour` pixels within `radius` of `pixel`, or None."""
    h = img.shape[0]
    mask = colour_mask(img, colour)
    rows, cols = np.nonzero(mask)
    ys = h - 1 - rows
    near = (np.abs(cols - pixel[0]) <= radius) & (np.abs(ys - pixel[1]) <= radius)
    if near.sum() < 9:
        return None
    return np.array([cols[near].mean(), ys[near].mean()])


def test_star_tips_land_on_mapped_pixels(window):
    from app.draw.view import View2D

    sc = scene(1, fixed="0")
    img = draw(window, sc)
    pixels = View2D().project(STAR[:5])
    for i, p in enumerate(pixels):
        colour = "blue" if i == 0 else "red"
        centre = blob_centre(img, p, colour)
        assert centre is not None, (i, p, colour)
        assert np.abs(centre - p).max() <= 2.0, (i, centre, p)
    assert blob_centre(img, pixels[0], "red") is None  # the fixed tip is not red
    assert (img.sum(axis=2) < 200).sum() > 400  # black lines are drawn


def test_task2_frame15_is_a_quarter_turn_clockwise(window):
    from app.draw.view import View2D

    sc = scene(2)
    sc.advance(15)
    img = draw(window, sc)
    top = View2D().project([(80.0, 0.0)])[0]  # (0, 80) turned clockwise by 90°
    centre = blob_centre(img, top, "red")
    assert centre is not None and np.abs(centre - top).max() <= 2.0
    assert blob_centre(img, View2D().project([(0.0, 80.0)])[0], "red") is None


def test_net_corners_land_where_the_camera_projects(window):
    from app.draw.view import View3D

    sc = scene(8)
    x = sc.state()[0]
    corners = [0, 9, 90, 99]
    for view in (View3D(), _turned(View3D(), 120, -60)):
        img = draw(window, sc, view)
        for p in view.project(x[corners]):
            centre = blob_centre(img, p, "blue", radius=8)
            assert centre is not None and np.abs(centre - p).max() <= 3.0, (centre, p)


@pytest.mark.slow
def test_drape_rests_in_front_of_its_sphere(tmp_path):
    """Cloth between the camera and the sphere is drawn, not hidden by it (GGUI's particle sphere hid it).

    Drawn by `biyon render` in its own process, as a user meets it. Drawn in the suite's own process, after the
    other windows and scenes of its worker, the cloth was missing in about one fresh-clone run of six (98 % of
    these knots in the ball's colour, in the second frame too), and never when this file or this test ran alone:
    GGUI's vertex buffers held what their memory had held (app/draw/gui.py `_zeroed_vertex_buffers`, the next test,
    docs/testing.md)."""
    import imageio.v3 as iio

    from app.draw.view import view_for

    out = tmp_path / "r"
    # one image a simulated second: image 1 is after 60 frames, fallen 0.3 and resting on the sphere
    run = biyon("render", "--task", "drape", "--frames", "60", "--fps", "1", "--format", "png",
                "--precision", "f64", "--arch", "cpu", "--out", str(out))  # fmt: skip
    assert run.returncode == 0, run.stderr[-2000:]
    img = iio.imread(out / "taskdrape" / "frame_0001.png")[..., :3]
    sc = scene("drape")
    sc.advance(60)  # the same f64 run on the CPU: the state that image shows
    view = view_for(sc.cfg)
    x = sc.state()[0]
    eye, centre, radius = np.array(view.eye), np.array(sc.cfg.sphere[:3]), 0.98 * sc.cfg.sphere[3]  # as drawn
    d = x - eye  # rays from the eye to each knot: the sphere is hit first at t1 (t = 1 at the knot)
    a, b, c = (d * d).sum(1), 2 * (d * (eye - centre)).sum(1), ((eye - centre) ** 2).sum() - radius**2
    disc = b * b - 4 * a * c
    t1 = (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a)
    in_front = (disc > 0) & (t1 > 1.0)  # the knot's ray crosses the sphere, behind the knot
    assert in_front.sum() > 1000
    px = np.round(view.project(x[in_front])).astype(int)
    rgb = img[img.shape[0] - 1 - px[:, 1], px[:, 0]].astype(int)
    ball = rgb[:, 2] > np.maximum(rgb[:, 0], rgb[:, 1]) + 20  # the ball's blue-violet, not cloth green or pink
    assert ball.mean() < 0.02, (ball.mean(), str(out))  # pytest keeps the frames for a look


def test_ggui_vertex_buffers_start_as_zeros(window):
    """taichi.ui makes each frame's vertex buffer with np.ndarray and fills only what a call gives, so a mesh's
    texture coordinates (and a one-colour mesh's colours) held old memory, and lavapipe then dropped the drape's
    cloth or sphere for a whole task after task 8 in about half the runs. A window of ours makes them zeros."""
    import importlib

    for name in ("taichi.ui.scene", "taichi.ui.canvas"):
        make = importlib.import_module(name).get_vbo_field_v2
        for n in (1225, 4096):
            junk = np.full((n, 12), np.nan, np.float32)  # memory that the next buffer may be given
            del junk
            buf = make(np.zeros((n, 3)))
            assert buf.shape == (n, 12) and buf.dtype == np.float32 and not buf.any(), name


def _turned(view, dx, dy):
    view.turn(dx, dy)
    return view


def test_trackball_full_window_drag_is_one_turn():
    from app.draw.view import View3D

    view = View3D()
    view.turn(640, 0)
    np.testing.assert_allclose(view.rot, np.eye(3), atol=1e-12)
    view.turn(160, 0)  # a quarter of the width: a quarter turn about the screen's up axis
    _, _, up, _ = view.basis()
    np.testing.assert_allclose(view.rot @ up, up, atol=1e-12)
    assert math.isclose(np.trace(view.rot), 1 + 2 * math.cos(math.pi / 2), abs_tol=1e-12)


@pytest.mark.slow
def test_render_all_tasks(tmp_path):
    """CI renders all eight tasks into a temporary folder and checks them (not the committed media)."""
    import imageio.v3 as iio

    r = biyon("render", "--all", "--frames", "30", "--fps", "30", "--format", "gif,png", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    for task in range(1, 9):
        gif = tmp_path / f"task{task}.gif"
        frames = iio.imread(gif, index=None)
        # Pillow merges identical consecutive GIF frames: the still star is one frame shown for the whole time
        assert frames.shape[0] == (1 if task == 1 else 16) and frames.shape[1:3] == (480, 640), frames.shape
        assert gif.stat().st_size < 2_000_000
        pngs = sorted((tmp_path / f"task{task}").glob("frame_*.png"))
        assert len(pngs) == 16
        # the nets' few flat colours come through the GIF's one palette exactly
        assert np.array_equal(frames[-1][..., :3], iio.imread(pngs[-1])[..., :3]), task
        first = iio.imread(pngs[0])[..., :3].astype(int)
        last = iio.imread(pngs[-1])[..., :3].astype(int)
        assert (first.sum(axis=2) < 600).sum() > 50, task  # not blank: lines and knots drawn
        moved = np.abs(first - last).sum() > 0
        assert moved == (task != 1), task
    assert not list(tmp_path.glob(".*partial*"))


def test_mp4_is_h264_yuv420p_with_every_frame_and_even_size(tmp_path):
    """Into a folder that does not exist yet (made as mkdir -p does), an odd size: H.264, yuv420p, padded to even,
    one video frame per PNG frame, and the pictures are the PNGs' (up to the codec's loss)."""
    import imageio.v3 as iio
    import imageio_ffmpeg

    out = tmp_path / "new" / "videos"
    r = biyon("render", "--task", "4", "--frames", "40", "--size", "321x241", "--format", "mp4,png", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["task4", "task4.mp4"]  # no GIF asked for, none written
    frames = imageio_ffmpeg.read_frames(str(out / "task4.mp4"))
    meta = next(frames)
    video = [np.frombuffer(f, np.uint8).reshape(242, 322, 3) for f in frames]
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p") and meta["size"] == (322, 242)
    assert meta["fps"] == pytest.approx(30)
    pngs = sorted((out / "task4").glob("frame_*.png"))
    assert len(video) == len(pngs) == 21
    for i in (0, 10, 20):
        png = iio.imread(pngs[i])[..., :3].astype(int)
        assert png.shape == (241, 321, 3)
        assert np.abs(video[i][:241, :321].astype(int) - png).mean() < 6, i
    assert not list(tmp_path.rglob(".*partial*"))


@pytest.mark.parametrize(
    "args,message",
    [
        (["--task", "1", "--format", "webm"], "--format: 'webm' is not a format; allowed: gif, mp4, png"),
        (["--task", "1", "--all"], "give exactly one; allowed: --task N"),
        (["--task", "1", "--size", "big"], "--size: 'big' must be WxH"),
        (["--task", "1", "--fps", "0"], "--fps: 0 is out of range; allowed: 0.01..1000"),
        (["--task", "1", "--frames", "-3"], "--frames: -3 must be >= 0"),
        (["--task", "1", "--set", "k=-1"], "setting k: '-1' is out of range; allowed: a number 0..1e12"),
    ],
)
def test_render_bad_input(tmp_path, args, message):
    out = tmp_path / "o"
    r = biyon("render", *args, "--out", str(out))
    assert r.returncode == 2 and message in r.stderr and r.stderr.strip().count("\n") == 0, r.stderr
    assert not out.exists()


def test_render_divergence_writes_nothing(tmp_path):
    r = biyon("render", "--task", "8", "--set", "k=1e6", "--frames", "60", "--out", str(tmp_path / "o"))
    assert r.returncode == 3 and "diverged" in r.stderr
    assert not (tmp_path / "o").exists()


def test_render_without_vulkan_says_what_to_install(tmp_path):
    import os
    import subprocess
    import sys

    from conftest import ROOT

    env = dict(os.environ, VK_ICD_FILENAMES="/nonexistent.json", VK_DRIVER_FILES="/nonexistent.json")
    r = subprocess.run(
        [sys.executable, "-m", "app", "render", "--task", "1", "--out", str(tmp_path / "o")],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 2 and "mesa-vulkan-drivers libvulkan1" in r.stderr
    assert r.stderr.strip().count("\n") == 0, r.stderr


@pytest.mark.slow
@pytest.mark.parametrize("sig,code", [("SIGTERM", 143), ("SIGINT", 130)])
def test_interrupted_render_leaves_nothing_partial(tmp_path, sig, code):
    import os
    import signal
    import subprocess
    import sys
    import time

    from conftest import ROOT

    out = tmp_path / "o"
    proc = subprocess.Popen(
        [sys.executable, "-m", "app", "render", "--all", "--format", "gif,png", "--frames", "600", "--out", str(out)],
        cwd=ROOT,
        env=dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0"),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(6.0)  # well into the rendering, before anything is written
    proc.send_signal(getattr(signal, sig))
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == code, err
    assert "interrupted" in err
    leftovers = list(out.rglob("*")) if out.exists() else []
    assert leftovers == [], leftovers
