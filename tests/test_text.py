"""The window's Japanese verdict as text images (app/draw/text.py, app/window/textbox.py): a font that has Japanese
is found or clearly not, Pillow's image of the lines becomes triangles that draw exactly that image, and the box's
lines fit its width. No window here: tests/test_window.py checks the box in a real window's screenshot."""

import importlib.util
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT

from app.draw import text
from app.window.panel import FAIL, LINE_PX, OK, WARN
from app.window.textbox import BACKGROUND, PAD_PX, TIERS, TextBox, japanese_lines

# a Latin font that is always here: the one the Taichi wheel carries for the old ti.GUI
LATIN = os.path.join(importlib.util.find_spec("taichi").submodule_search_locations[0], "assets", "Go-Regular.ttf")
MESSAGE = (  # the checker's words for a task-4 file whose middle knots feel half their springs
    "2本のばねにつながる質点が、ばねの力の和を受けていません：p1 と p0 の間のばねは k = 150 として働きますが、"
    "ばねが1本の p0 では資料どおり k = 300 です。各ばねの力をそのまま足してください"
)


def japanese_font():
    """The font the window would use; where there is none, a failure where scripts/setup.sh could have installed
    one (root and apt-get, as on CI), a skip that says why elsewhere."""
    path = text.japanese_font()
    if path is None:
        if os.geteuid() == 0 and shutil.which("apt-get"):
            pytest.fail("no Japanese font, though scripts/setup.sh can install fonts-ipafont-gothic here: run it")
        pytest.skip("no Japanese font, and scripts/setup.sh cannot install one here (needs root and apt-get)")
    return path


def test_a_font_is_found_by_its_japanese_glyph_or_clearly_not():
    path = japanese_font()
    assert text.has_japanese(path) and not text.has_japanese(LATIN)  # fontconfig names a Latin one when it has none
    assert text.japanese_font({text.ENV: path}) == path
    for forced in ("none", "NONE", LATIN, "/nonexistent/font.ttf"):
        assert text.japanese_font({text.ENV: forced}) is None, forced
    code = "import sys, app.draw.text as t; t.japanese_font(); assert 'taichi' not in sys.modules"
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr  # doctor asks before it knows whether Taichi starts


def redraw(verts, colours, size, shape, left, top):
    """The pixels that a mesh of text.mesh() gives, each quad filled in order (the background first), as a GPU
    fills a pixel whose centre a triangle covers; and the quads' summed area past the background."""
    w, h = size
    out, area = np.zeros((*shape, 3), np.float32), 0
    for i, (quad, c) in enumerate(zip(verts.reshape(-1, 6, 2), colours[::6], strict=True)):
        assert np.allclose(colours[6 * i : 6 * i + 6], c)  # one colour a quad
        x0, x1 = sorted(np.rint(quad[:2, 0] * w - left).astype(int))
        y0, y1 = sorted(np.rint((1 - quad[1:3, 1]) * h - top).astype(int))
        assert 0 <= x0 < x1 <= shape[1] and 0 <= y0 < y1 <= shape[0]
        out[y0:y1, x0:x1] = c
        area += (x1 - x0) * (y1 - y0) if i else 0
    return out, area


@pytest.mark.parametrize("antialias, levels", [(False, 1), (True, 4)])
def test_a_japanese_line_becomes_triangles_that_draw_its_image(antialias, levels):
    font = text.load(japanese_font(), 14)
    lines = [("確かめる：ばねの力 fs = −k·(l − l0)", FAIL), ("8/10 合格", OK)]
    coverage, colour = text.rasterize(lines, font, 259, LINE_PX, PAD_PX, antialias=antialias)
    assert coverage.shape == (3 * LINE_PX, 259) and coverage[: LINE_PX // 2].max() == 0  # half a line above
    assert coverage[LINE_PX // 2 : LINE_PX // 2 + LINE_PX, PAD_PX : PAD_PX + 14].sum() > 20  # 確 is inked
    bg, size, left, top = np.array((0.06, 0.06, 0.06), np.float32), (960, 540), 701, 30
    verts, colours = text.mesh(coverage, colour, bg, left, top, size, levels=levels)
    assert verts.dtype == colours.dtype == np.float32 and len(verts) == len(colours) and len(verts) % 6 == 0
    assert len(verts) // 6 > 50 and (0 <= verts).all() and (verts <= 1).all()
    level = np.rint(coverage * levels) / levels
    assert antialias or set(np.unique(coverage)) == {0.0, 1.0}  # one-bit glyphs: no level lost
    drawn, area = redraw(verts, colours, size, coverage.shape, left, top)
    np.testing.assert_allclose(drawn, bg + (colour - bg) * level[..., None], atol=1e-6)  # Pillow's image, quantized
    assert area == (level > 0).sum()  # no pixel drawn twice: the runs do not overlap


def test_an_empty_box_is_its_background_alone():
    font = text.load(japanese_font(), 14)
    coverage, colour = text.rasterize([("", OK)], font, 100, LINE_PX, PAD_PX)
    verts, _ = text.mesh(coverage, colour, (0, 0, 0), 0, 0, (200, 100))
    assert len(verts) == 6


class Verdict:
    def __init__(self, status, local):
        self.status, self.local = status, local


def test_the_box_lines_fit_its_width_and_keep_every_failing_item():
    font = text.load(japanese_font(), 14)
    width = 259 - 2 * PAD_PX
    names = ["鎖が動く", "ばねの力 fs = −k·(l − l0)、向き e = (p1 − p0)/l", "各線分がばね：両端の点は1本のばねを受ける"]
    names += ["a = f/m（質量）", "どの状況でも update() の結果が模範解答と一致"]
    items = [dict(status="fail" if i in (1, 4) else "pass", name=n, message=MESSAGE) for i, n in enumerate(names)]
    lines = japanese_lines(Verdict("fail", items), lambda t, most: text.wrap(t, font, width, most))
    said = [t for t, _ in lines]
    assert said[0].startswith("3/5 合格") and lines[0][1] == FAIL, said
    assert [t.split()[0] for t in said[1:3]] == ["不合格", "不合格"] and said[1].startswith("不合格 ばねの力"), said
    assert said[3].startswith("2本のばね") and [c for _, c in lines[3:7]] == [WARN] * 4 and said[6].endswith("…")
    assert said[7].startswith("合格：鎖が動く、各線分がばね、") and "両端" not in " ".join(said), said
    assert all(font.getlength(t) <= width for t in said), [(t, font.getlength(t)) for t in said]
    assert not any(t[0] in text.CLOSING for t in said[1:]), said  # no line begins with 、 or ）
    long = MESSAGE + "、update(position, velocity, fixed) の結果"
    whole = text.wrap(long, font, width, 20)
    assert "".join(whole).replace(" ", "") == long.replace(" ", "")  # nothing lost where not cut short
    assert all(any(w in t for t in whole) for w in re.findall(r"[\w(),.=]+", long) if w.isascii()), whole
    running = japanese_lines(Verdict("running", []), lambda t, most: text.wrap(t, font, width, most))
    assert running == [("確認中 …  (v: もう一度)", WARN)]


def test_no_font_keeps_the_english_box_and_says_so(monkeypatch):
    monkeypatch.setenv(text.ENV, "none")
    said = []
    box = TextBox((960, 540), "ja", said.append)
    assert not box.on and box.shown is None and "verdict is in English" in said[0]
    assert not TextBox((960, 540), "en", said.append).on and len(said) == 1  # English: nothing to say


def test_the_box_uploads_once_into_the_smallest_buffer_and_pads_it_with_nothing():
    japanese_font()

    class Canvas:
        def __init__(self):
            self.calls = []

        def triangles(self, vertices, per_vertex_color):
            self.calls.append((vertices, per_vertex_color))

    box, canvas = TextBox((960, 540), "ja", print), Canvas()
    items = [dict(status="fail", name="どの状況でも update() の結果が模範解答と一致", message=MESSAGE)]
    v = Verdict("fail", items)
    for _ in range(3):
        box.draw(canvas, v)
    shown = box.shown
    assert shown["lines"][0][0].startswith("0/1 合格") and shown["box_px"] == [701, 0, 259, 7 * LINE_PX], shown
    ((verts, colours),) = set(canvas.calls)  # the same buffers each frame
    used = 3 * shown["triangles"]
    assert used > 600 and verts.shape[0] == next(n for n in TIERS if n >= used), (verts.shape, used)
    got = verts.to_numpy()
    assert np.all(got[used:] == 0) and np.ptp(got[:used], axis=0).min() > 0.1  # the rest: zero-area, at (0, 0)
    np.testing.assert_allclose(colours.to_numpy()[:6], [BACKGROUND] * 6, atol=1e-7)
    box.draw(canvas, Verdict("fail", list(items)))  # a new verdict with the same lines: nothing made again
    assert box.shown is shown


def test_an_error_before_any_item_is_its_message():
    font = text.load(japanese_font(), 14)
    error = [dict(status="error", name="", message="ファイルを読み込めません：SyntaxError")]
    lines = japanese_lines(Verdict("error", error), lambda t, most: text.wrap(t, font, 243, most))
    assert [t for t, _ in lines] == ["エラー  (v: もう一度)", "ファイルを読み込めません：", "SyntaxError"], lines
