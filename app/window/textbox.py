"""The checker's verdict in Japanese, at the window's right where the panel's English box would be: GGUI's font has
no Japanese (docs/window.md), so with --lang ja and a font that has Japanese on this machine the lines are drawn as
text images on the canvas (app/draw/text.py), from the items in Japanese that the background check writes
(app/live/verdict.py). Without such a font, or in English, the panel's imgui box stays."""

import time

import numpy as np

from ..draw.text import japanese_font, load, mesh, rasterize, wrap
from .panel import FAIL, LINE_PX, OK, PANEL, WARN

FONT_PX, PAD_PX = 14, 8
BACKGROUND = (0.06, 0.06, 0.06)  # imgui's dark windows' colour, opaque
# the vertex buffers, of so many quads: a frame draws the smallest that holds the lines (every vertex of a buffer
# costs the window's thread time, its zero-area padding too)
TIERS = tuple(6 * n for n in (512, 1024, 1536, 2048, 3072, 4096))
HEAD = {"running": "確認中 …", "not run": "未確認", "error": "エラー"}
MARK = {"fail": "不合格", "error": "エラー"}


class TextBox:
    """The Japanese verdict's triangles: made again when its lines change (rarely), drawn every frame."""

    def __init__(self, size, lang, say=print):
        self.size, self.font_path = size, japanese_font() if lang == "ja" else None
        self.on = self.font_path is not None
        self.shown = None  # what is drawn, for --stats: the lines, the font, the box in pixels
        if not self.on:
            if lang == "ja":
                say("no Japanese font here: the window's verdict is in English (biyon doctor says what to install)")
            return
        import taichi as ti

        from sim import runtime

        self.font = load(self.font_path, FONT_PX)
        self.left_px = round((1.0 - PANEL[2]) * size[0])
        self.width_px = size[0] - self.left_px
        self.fields = runtime.FieldSet()  # made once, never freed: the window keeps them for its whole life
        self.tiers = [(self.fields.vector(2, ti.f32, n), self.fields.vector(3, ti.f32, n)) for n in TIERS]
        self.fields.finalize()
        self._said, self._lines, self._tier = None, None, None

    def draw(self, canvas, verdict):
        said = (verdict.status, id(verdict.local))  # a verdict's items are a new list each time it comes
        if said != self._said:
            self._said = said
            lines = japanese_lines(verdict, lambda text, most: wrap(text, self.font, self.width_px - 2 * PAD_PX, most))
            if lines != self._lines:
                self._upload(lines)
        verts, colours = self._tier
        canvas.triangles(verts, per_vertex_color=colours)

    def _upload(self, lines):
        began = time.perf_counter()
        self._lines = lines
        while True:  # lines beyond the largest buffer are left out, from the end
            coverage, colour = rasterize(lines, self.font, self.width_px, LINE_PX, PAD_PX)
            v, c = mesh(coverage, colour, BACKGROUND, self.left_px, 0, self.size, levels=1)
            if len(v) <= TIERS[-1] or len(lines) == 1:
                break
            lines = lines[:-1]
        v, c = v[: TIERS[-1]], c[: TIERS[-1]]
        self._tier = next(t for t, n in zip(self.tiers, TIERS, strict=True) if len(v) <= n)
        most = self._tier[0].shape[0]
        out_v, out_c = np.zeros((most, 2), np.float32), np.zeros((most, 3), np.float32)  # the rest: zero-area
        out_v[: len(v)], out_c[: len(c)] = v, c
        self._tier[0].from_numpy(out_v)
        self._tier[1].from_numpy(out_c)
        self.shown = {
            "font": self.font_path,
            "font_px": FONT_PX,
            "lines": [[text, list(rgb)] for text, rgb in lines],
            "box_px": [self.left_px, 0, self.width_px, coverage.shape[0]],  # x, y from the top-left, width, height
            "line_px": LINE_PX,
            "pad_px": PAD_PX,
            "background": list(BACKGROUND),
            "triangles": len(v) // 3,
            "made_ms": 1000 * (time.perf_counter() - began),  # the lines to triangles in the buffer, this once
        }


def japanese_lines(v, fill):
    """The verdict box's lines in Japanese, each (text, colour), as the English box has them (panel.py
    verdict_lines): the head, each failing item, the first failure's message, the passing items by name.
    `fill(text, most)` breaks a text into at most `most` lines of the box's width."""
    items = v.local
    passed = [i for i in items if i["status"] == "pass"]
    failed = [i for i in items if i["status"] != "pass"]
    head = HEAD.get(v.status) or (f"{len(passed)}/{len(items)} 合格" if items else v.status)
    colour = OK if v.status == "pass" else WARN if v.status == "running" else FAIL
    out = [(text, colour) for text in fill(f"{head}  (v: もう一度)", 1)]
    for item in failed:  # an error before any item (the file does not load) has no name: its message says it
        mark = MARK.get(item["status"], item["status"])
        out += [(text, FAIL) for text in fill(f"{mark} {item['name']}", 1) if item["name"]]
    if failed:
        out += [(text, WARN) for text in fill(failed[0]["message"], 4)]
    if passed:  # each name up to its first colon: the item's gist
        names = "、".join(i["name"].split("：")[0] for i in passed)
        out += [(text, OK) for text in fill(f"合格：{names}", 4)]
    return out
