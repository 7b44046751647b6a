"""Lines of Japanese text as triangles for the GGUI canvas, with no Taichi. GGUI's font has no Japanese and taichi.ui
cannot load another (docs/window.md), so the lines are drawn by Pillow in a font that has Japanese, and the image
becomes a mesh: one quad (two triangles) per horizontal run of pixels of one coverage level (and the same run in
the rows below it), coloured as the text's colour over the box's background, after an opaque quad of that
background. `biyon doctor` asks japanese_font() before it knows whether Taichi starts, so nothing here imports it."""

import functools
import os
import shutil
import subprocess

import numpy as np

PROBE = "確"  # a kanji that every Japanese font has and a Latin font lacks
MISSING = "\U0010fffd"  # a private-use character no font draws: its mask is the font's "missing" box, if any
LEVELS = 4  # an antialiased image's coverage levels past zero: fewer levels, longer runs, fewer triangles
KNOWN = (  # where the usual Japanese fonts lie: Debian's (fonts-ipafont-gothic, fonts-noto-cjk), macOS's, Windows'
    "/usr/share/fonts/opentype/ipafont-gothic/ipag.ttf",
    "/usr/share/fonts/truetype/ipafont-gothic/ipag.ttf",
    "/usr/share/fonts/truetype/fonts-japanese-gothic.ttf",
    "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/noto-cjk/NotoSansCJK-Regular.ttc",
    "/System/Library/Fonts/ヒラギノ角ゴシック W3.ttc",
    "C:/Windows/Fonts/meiryo.ttc",
    "C:/Windows/Fonts/msgothic.ttc",
)
ENV = "BIYON_JA_FONT"  # a font file to use, or "none" for none (the English box)


def japanese_font(environ=None):
    """The path of a font that draws Japanese here, or None: $BIYON_JA_FONT ("none": none), else fontconfig's
    choice for Japanese, else the known places; each is tried by drawing PROBE with it."""
    choice = (os.environ if environ is None else environ).get(ENV, "").strip()
    return _found(choice)


@functools.lru_cache(maxsize=8)
def _found(choice):
    if choice.lower() == "none":
        return None
    for path in [choice] if choice else [_fc_match(), *KNOWN]:
        if path and os.path.isfile(path) and has_japanese(path):
            return path
    return None


def _fc_match():
    """fontconfig's font for Japanese (it names a Latin font when it has none: has_japanese tells)."""
    if shutil.which("fc-match") is None:
        return None
    try:
        done = subprocess.run(["fc-match", "-f", "%{file}", ":lang=ja"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout.strip() or None


def has_japanese(path):
    """Whether the font at `path` has a glyph for PROBE: it inks it, and not as its box for a missing glyph."""
    try:
        font = load(path, 16)
    except OSError:
        return False
    probe, missing = _ink(font, PROBE), _ink(font, MISSING)
    return probe.any() and not np.array_equal(probe, missing)


def load(path, size_px):
    from PIL import ImageFont

    return ImageFont.truetype(path, size_px)


def _ink(font, text):
    from PIL import Image, ImageDraw

    img = Image.new("L", (64, 64))
    ImageDraw.Draw(img).text((8, 8), text, font=font, fill=255)
    return np.asarray(img)


CLOSING = "、。，．）」』】：・…"  # marks that never begin a line (the character before them goes down with them)


def wrap(text, font, width_px, most):
    """`text` in lines of at most `width_px` drawn, at most `most` of them ("…" where cut short): broken between
    any two characters, but not inside a run of Latin letters and digits, nor before a closing mark."""
    words, word = [], ""
    for ch in str(text).replace("\n", " "):
        if ch.isascii() and (ch.isalnum() or word and ch in ".,()=+-/^_'"):
            word += ch
        else:
            words += [word, ch] if word else [ch]
            word = ""
    words += [word] if word else []
    lines = [""]
    for w in words:
        if not lines[-1] or font.getlength(lines[-1] + w) <= width_px:
            lines[-1] += w
        elif w == " ":
            lines.append("")
        elif w in CLOSING and len(lines[-1]) > 1:
            lines[-1:] = [lines[-1][:-1], lines[-1][-1] + w]
        else:
            lines.append(w)
        while font.getlength(lines[-1]) > width_px and len(lines[-1]) > 1:  # a word wider than a line: cut it
            cut = len(lines[-1]) - 1
            while cut > 1 and font.getlength(lines[-1][:cut]) > width_px:
                cut -= 1
            lines[-1:] = [lines[-1][:cut], lines[-1][cut:]]
    lines = [line.strip() for line in lines]
    if len(lines) > most:
        lines = lines[:most]
        while lines[-1] and font.getlength(lines[-1] + "…") > width_px:
            lines[-1] = lines[-1][:-1]
        lines[-1] += "…"
    return lines


def rasterize(lines, font, width_px, line_px, pad_px, antialias=False):
    """The lines [(text, rgb)] drawn by Pillow: (coverage, colour), the text's coverage of each pixel in [0, 1] as
    (H, W) and its colour as (H, W, 3), H = (len(lines) + 1) * line_px: each line in a line_px of its own from
    half a line down, pad_px from the left. Without `antialias`, FreeType's hinted one-bit glyphs (crisp, as
    GGUI's own bitmap font is, and in fewer runs than shaded edges give)."""
    from PIL import Image, ImageDraw

    ascent, descent = font.getmetrics()
    top = (line_px - ascent - descent) // 2  # the glyphs in the middle of their line
    height = (len(lines) + 1) * line_px
    img = Image.new("L", (width_px, height))
    colour = np.zeros((height, width_px, 3), np.float32)
    for i, (text, rgb) in enumerate(lines):
        y = line_px // 2 + i * line_px
        strip = Image.new("L", (width_px, line_px))  # a line of its own: no glyph reaches the next line's rows
        pen = ImageDraw.Draw(strip)
        pen.fontmode = "L" if antialias else "1"
        pen.text((pad_px, top), text, font=font, fill=255)
        img.paste(strip, (0, y))
        colour[y : y + line_px] = rgb
    return np.asarray(img, np.float32) / 255.0, colour


def mesh(coverage, colour, background, left_px, top_px, size_px, levels=LEVELS):
    """The image as triangles for canvas.triangles: (vertices (N, 2), colours (N, 3)), float32, in canvas
    coordinates (x right, y up, [0, 1]²) of a window `size_px` = (W, H), the image's top-left pixel at
    (left_px, top_px) counted from the window's top-left. The first two triangles are the box's background;
    then one quad for each horizontal run of pixels of one coverage level and colour (the same run in the rows
    below it, as a glyph's vertical stroke gives, in the same quad), coloured
    background + (colour - background) · level / levels."""
    h, w = coverage.shape
    q = np.rint(np.clip(coverage, 0.0, 1.0) * levels).astype(np.int64)
    edges = np.diff(np.pad(q, ((0, 0), (1, 1))), axis=1) != 0  # (h, w + 1): a level changes left of column j
    rows, cols = np.nonzero(edges)  # row by row, left to right: each run lies between two edges of one row
    same = rows[:-1] == rows[1:]
    r, start, end = rows[:-1][same], cols[:-1][same], cols[1:][same]
    level = q[r, start]
    inked = level > 0
    r, start, end, level = r[inked], start[inked], end[inked], level[inked]
    _, tint = np.unique(colour[r, start], axis=0, return_inverse=True)  # the line's colour, as a number
    run = ((start * (w + 1) + end) * (levels + 1) + level) * (tint.max(initial=0) + 1) + tint.reshape(-1)
    stride = run.max(initial=0) + 1
    key = r * stride + run  # a run's row, then what it is: the same run a row below has key + stride
    head = ~np.isin(key - stride, key)  # no run like it above: a quad starts here
    tall, below = np.ones(head.sum(), np.int64), key[head] + stride
    while True:  # each quad as tall as the rows below it that have its run
        more = np.isin(below, key)
        if not more.any():
            break
        tall += more
        below = np.where(more, below + stride, -1)  # a quad that has ended looks no further (no key is -1)
    r, start, end, level = r[head], start[head], end[head], level[head]
    bg = np.asarray(background, np.float32)
    mix = bg + (colour[r, start] - bg) * (level[:, None] / levels).astype(np.float32)
    rects = np.concatenate([[[0, 0, w, h]], np.stack([start, r, end, r + tall], axis=1)])  # x0, y0, x1, y1 in px
    colours = np.concatenate([bg[None], mix]).astype(np.float32)
    W, H = size_px
    x0, x1 = (left_px + rects[:, 0]) / W, (left_px + rects[:, 2]) / W
    y0, y1 = 1.0 - (top_px + rects[:, 1]) / H, 1.0 - (top_px + rects[:, 3]) / H
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)]  # two triangles a quad
    verts = np.stack([np.stack(c, axis=1) for c in corners], axis=1).reshape(-1, 2).astype(np.float32)
    return verts, np.repeat(colours, 6, axis=0)
