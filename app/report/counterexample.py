"""The shrunk counterexample drawn as a small SVG (the check's --html page and the class report, beside the
message): the knots and springs of the smallest situation where the file differs, the knot that was moved, the
knot where it differs ringed, and there the answer key's and the file's value as arrows of two colours."""

import html
import math

import numpy as np

SIZE = (260, 170)  # px
MARGIN = 22
KEY, FILE, MOVED = "#2563eb", "#d9480f", "#7c3aed"
WORDS = {
    "en": {"key": "answer key", "file": "your file", "moved": "moved or moving"},
    "ja": {"key": "正解", "file": "あなたのファイル", "moved": "動かした点"},
}


def _flat(points):
    """World points to the drawing's plane: 2D as they are (y up); 3D seen obliquely, so that the net's x–z
    plane shows as a plane and y stays up."""
    p = np.asarray(points, float)
    if p.shape[-1] == 2:
        return p
    return np.stack([p[..., 0] - 0.45 * p[..., 2], p[..., 1] + 0.3 * p[..., 2]], axis=-1)


def svg(picture, lang="en"):
    """The SVG text for result["counterexample"] (exercises/checker/shrink.picture), or "" when it has none."""
    if not picture or "x" not in picture:
        return ""
    words = WORDS.get(lang, WORDS["en"])
    x = np.asarray(picture["x"], float)
    edges = [tuple(e) for e in picture.get("edges", [])]
    knot, mover = int(picture["knot"]), int(picture.get("mover", -1))
    shown = sorted({i for e in edges for i in e} | {knot} | ({mover} if mover >= 0 else set()))
    want, got = np.asarray(picture["want"], float), np.asarray(picture["got"], float)
    position = picture.get("quantity") == "position"
    flat = _flat(x)
    ends = [flat[shown]]
    if position:  # the two positions after the frame are points of the drawing too
        ends.append(_flat(np.stack([want, got])))
    pts = np.concatenate(ends)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = max(float((hi - lo).max()), 1e-9)
    w, h = SIZE
    scale = min(
        (w - 2 * MARGIN) / max(hi[0] - lo[0], span * 0.2), (h - 2 * MARGIN - 14) / max(hi[1] - lo[1], span * 0.2)
    )
    centre = (lo + hi) / 2

    def to_px(p):
        q = (np.asarray(p, float) - centre) * scale
        return w / 2 + q[0], (h - 14) / 2 - q[1]

    out = [f"<svg class=counterexample width={w} height={h} viewBox='0 0 {w} {h}'>",
           "<defs>" + "".join(f"<marker id='arrow-{n}' viewBox='0 0 10 10' refX='9' refY='5' markerWidth='6' "
                              f"markerHeight='6' orient='auto-start-reverse'><path d='M0,0L10,5L0,10z' fill='{c}'/>"
                              "</marker>" for n, c in (("key", KEY), ("file", FILE))) + "</defs>",
           f"<rect width={w} height={h} fill='#fff' stroke='#ddd'/>"]  # fmt: skip
    for a, b in edges:
        (x1, y1), (x2, y2) = to_px(flat[a]), to_px(flat[b])
        out.append(f"<line x1='{x1:.1f}' y1='{y1:.1f}' x2='{x2:.1f}' y2='{y2:.1f}' stroke='#999' stroke-width='1.2'/>")
    fixed = picture.get("fixed", [0] * len(x))
    for i in shown:
        cx, cy = to_px(flat[i])
        colour = MOVED if i == mover else ("#1d4ed8" if fixed[i] else "#444")
        out.append(f"<circle cx='{cx:.1f}' cy='{cy:.1f}' r='3' fill='{colour}'/>")
    v = np.asarray(picture.get("v", np.zeros_like(x)), float)
    if mover >= 0 and np.linalg.norm(v[mover]) > 0:  # a moving knot: its velocity, a fifth of the drawing
        mx, my = to_px(flat[mover])
        tx, ty = to_px(flat[mover] + _flat(v[mover]) / np.linalg.norm(_flat(v[mover])) * min(w, h) / 5 / scale)
        out.append(f"<line class=velocity x1='{mx:.1f}' y1='{my:.1f}' x2='{tx:.1f}' y2='{ty:.1f}' stroke='{MOVED}' "
                   "stroke-width='1.5' stroke-dasharray='3,2'/>")  # fmt: skip
    kx, ky = to_px(flat[knot])
    out.append(f"<circle class=ring cx='{kx:.1f}' cy='{ky:.1f}' r='8' fill='none' stroke='{FILE}' stroke-width='1.5'/>")
    if position:
        tips = [(to_px(_flat(want)), "key"), (to_px(_flat(got)), "file")]
    else:  # accelerations: arrows from the knot, the longer one a third of the drawing
        vecs = _flat(np.stack([want, got]))
        longest = max(float(np.linalg.norm(vecs, axis=1).max()), 1e-300)
        reach = min(w, h) / 3 / scale
        tips = [
            (to_px(flat[knot] + vec / longest * reach), name) for vec, name in zip(vecs, ("key", "file"), strict=True)
        ]
    for (tx, ty), name in tips:
        if math.hypot(tx - kx, ty - ky) < 1.0:
            continue  # a zero vector: no arrow
        colour = KEY if name == "key" else FILE
        out.append(f"<line class=arrow-{name} x1='{kx:.1f}' y1='{ky:.1f}' x2='{tx:.1f}' y2='{ty:.1f}' "
                   f"stroke='{colour}' stroke-width='2' marker-end='url(#arrow-{name})'/>")  # fmt: skip
    legend = [(KEY, words["key"]), (FILE, words["file"])] + ([(MOVED, words["moved"])] if mover >= 0 else [])
    lx = 8
    for colour, text in legend:
        label = f"<text x='{lx + 11}' y='{h - 4}' font-size='10' fill='#333'>{html.escape(text)}</text>"
        out.append(f"<rect x='{lx}' y='{h - 12}' width='8' height='8' fill='{colour}'/>{label}")
        lx += 16 + 6 * len(text)
    out.append("</svg>")
    return "".join(out)
