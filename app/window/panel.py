"""The window's panel: the task, the integrator, the read-outs (time, fps, energy, the meter), the sliders and
switches, and the dialogs (a divergence's banner, the help). It draws what the controller holds and calls it back;
it holds no state of its own."""

import os

from sim import TASK_TITLES

from ..draw.colours import DUEL
from .controls import CONTROLS

PANEL = (0.0, 0.0, 0.27, 1.0)  # x, y, width, height as fractions of the window, top-left origin
FOLDED = (0.0, 0.0, 0.12, 0.08)  # the folded panel: a button that unfolds it
OK, WARN, FAIL = (0.2, 0.8, 0.3), (1.0, 0.75, 0.1), (1.0, 0.25, 0.2)
CHAR_PX, LINE_PX = 7, 17  # GGUI's font: a letter's width and a text line's height, in pixels


class Panel:
    def __init__(self, window, ctl, width_px=960, height_px=540):
        self.window, self.ctl = window, ctl
        self.chars = max(20, int((PANEL[2] * width_px - 18) / CHAR_PX))  # a line of the panel's width
        self.line_h = LINE_PX / height_px  # a text line as a fraction of the window's height
        self.verdict_drawn = False  # the verdict drawn on the canvas instead (app/window/textbox.py): no imgui box

    def covers(self, px, size):
        """Whether a click at px falls on the panel (or, folded, on its small unfold button)."""
        if not self.ctl.panel:
            x0, y0, w, h = FOLDED
            return px[0] <= (x0 + w) * size[0] and px[1] >= (1 - y0 - h) * size[1]
        x0, _, w, _ = PANEL
        return px[0] <= (x0 + w) * size[0]

    def draw(self, fps):
        """The panel (or its unfold button), the banner and the help, for this frame."""
        ctl, gui = self.ctl, self.window.get_gui()
        p = ctl.params
        if not ctl.panel:
            with gui.sub_window("biyon", *FOLDED) as w:
                if w.button("panel (p)"):
                    ctl.key("p")
            self._dialogs(gui)
            return
        with gui.sub_window("biyon", *PANEL) as w:
            if w.button("fold the panel (p)"):
                ctl.key("p")
            w.text(f"task {ctl.task}: {TASK_TITLES.get(ctl.task, ctl.task)}")
            if ctl.student:  # the file's task only, its update() the method
                self._student(w, ctl.student)
            else:
                if w.button("previous task"):
                    ctl.key("Left")
                if w.button("next task"):
                    ctl.key("Right")
                w.text(f"integrator: {ctl.integrator}")
                if w.button("next integrator"):
                    ctl.key("Tab")
            sc = ctl.scenes[0]
            speed = "" if ctl.slow == 1 else f"   speed 1/{ctl.slow}"  # full speed says nothing: each glyph costs
            w.text(f"t = {sc.time:.2f} s   {fps:.0f} fps{speed}")
            w.text(f"energy {ctl.energy():.5g}")
            timed = ctl.period.line(sc)
            if timed:
                w.text(ascii_short(timed, self.chars))
            h, est = ctl.meter()
            stable = est.stable_dt
            colour = OK if h <= 0.8 * stable else WARN if h <= stable else FAIL
            w.text(f"w_max {est.omega_max:.4g} rad/s ({'at the state' if est.source == 'lanczos' else 'bound'})")
            lim_text = "never stable undamped" if stable == 0 else f"limit {stable:.3g}"
            w.text(f"h {h:.3g} s / {lim_text}", color=colour)
            base = ctl.base  # the ranges reach twice the task's preset (the drape's k is 3.84e6)
            ctl.set("k", w.slider_float("k", p["k"], 0.0, max(3000.0, 2 * base.k)))
            ctl.set("c", w.slider_float("c", p["c"], 0.0, max(50.0, 2 * base.c)))
            ctl.set("m", max(1e-3, w.slider_float("m", p["m"], 0.01, max(10.0, 2 * base.m))))
            gmax = 3000.0 if sc.cfg.dim == 2 else 30.0
            ctl.set("gmag", w.slider_float("|g|", p["gmag"], 0.0, gmax))
            ctl.set("dt", max(1e-4, w.slider_float("dt", p["dt"], 0.001, 0.05)))
            if not ctl.student:  # a file's update() is one frame: substeps do not apply
                auto = w.checkbox("auto substeps", p["substeps"] == "auto")
                if auto:
                    ctl.set("substeps", "auto")
                    w.text(f"substeps {sc.substeps} (auto)")
                else:
                    n = p["substeps"] if p["substeps"] != "auto" else sc.substeps
                    ctl.set("substeps", w.slider_int("substeps", n, 1, 64))
            ctl.set("gravity", w.checkbox("gravity (g)", p["gravity"]))
            ctl.set("damper", w.checkbox("damper (d)", p["damper"]))
            duel = w.checkbox("duel (c)", ctl.compare is not None)
            if duel != (ctl.compare is not None):
                ctl.key("c")
            if ctl.compare:
                w.text(f"black {'your update()' if ctl.student else ctl.integrator}", color=(0.8, 0.8, 0.8))
                w.text(f"orange {ctl.compare}", color=DUEL)
                w.text(f"max distance {ctl.distance():.4g}")
            ctl.paused = w.checkbox("paused (space)", ctl.paused)
            if ctl.arrows.mode:  # the chart and arrows are keys (e, a; the help lists them): no widget while off
                w.text(f"arrows: {ctl.arrows.mode} (a)")
            rec = ctl.recorder
            if rec.on:
                w.text(f"REC {rec.frames / rec.fps:.1f} s (o: stop)", color=FAIL)
            elif rec.error or rec.last:
                w.text(ascii_short(rec.error or f"saved {os.path.basename(rec.last)}", self.chars))
            w.text("h: help")
        self._dialogs(gui)

    def _legend(self, gui):
        """The energy chart's colours and its fixed scale, in a window at the chart's right (app/draw/chart.py)."""
        from ..draw.chart import ORANGE, PARTS, legend_box

        ctl = self.ctl
        with gui.sub_window("energy", *legend_box(ctl.left / ctl.size[0])) as w:
            for _, colour, words in PARTS:
                w.text(words, color=colour)
            w.text(ascii_short(f"total {ctl.integrator}", self.chars), color=(0.8, 0.8, 0.8))
            if ctl.compare:
                w.text(ascii_short(f"total {ctl.compare}", self.chars), color=ORANGE)
            w.text(f"top {ctl.chart.scale():.3g}")

    def _student(self, w, st):
        w.text(ascii_short(f"update(): {st.name}", self.chars))
        if not st.sandboxed:
            w.text("NOT sandboxed (no bubblewrap)", color=WARN)
        colour = FAIL if st.line.startswith("kept") else OK if st.line.startswith(("loaded", "reloaded")) else WARN
        for part in _lines(st.line, 2, self.chars):
            w.text(part, color=colour)
        for part in _lines("k c m |g| dt gravity damper: reload it", 2, self.chars):
            w.text(part)

    def _verdict(self, gui, st):
        """The checker's items on the file, at the window's right, in a window as tall as its lines."""
        lines = verdict_lines(st.verdict, self.chars)
        name = f"checker##{len(lines)}"  # GGUI sizes a window once: a new one for each height
        with gui.sub_window(name, 1.0 - PANEL[2], 0.0, PANEL[2], (len(lines) + 2) * self.line_h) as w:
            for text, colour in lines:
                w.text(text, color=colour)

    def _dialogs(self, gui):
        ctl = self.ctl
        if ctl.student and not self.verdict_drawn:  # imgui's windows lie over the canvas: none over the text
            self._verdict(gui, ctl.student)
        if ctl.chart.shown:
            self._legend(gui)
        if ctl.banner:
            with gui.sub_window("diverged", 0.3, 0.02, 0.68, 0.16) as b:
                text = ascii_short(ctl.banner, 10**6)  # GGUI's font draws only ASCII
                b.text(text[:110], color=FAIL)
                b.text(text[110:220], color=FAIL)
        if ctl.help:
            with gui.sub_window("controls", 0.3, 0.08, 0.6, 0.84) as h:
                for k, v in CONTROLS:
                    h.text(f"{k:<16} {v}")


ASCII = {"−": "-", "·": "*", "…": "...", "—": "-", "–": "-", "√": "sqrt", "×": "x", "²": "^2", "½": "1/2", "≈": "~"}


def ascii_short(text, width):
    """`text` in the characters GGUI's font has, at most `width` of them (the part before a colon first)."""
    text = "".join(ASCII.get(ch, ch if ch.isascii() else "?") for ch in str(text))
    head = text.split(": ")[0] if len(text) > width else text
    return head if len(head) <= width else head[: width - 3] + "..."


def verdict_lines(v, chars):
    """The checker's verdict as the panel's lines of at most `chars`, each (text, colour): the summary, each
    failing item by name, the first failure's message shortened, and the passing items by their short names.
    Few lines and few letters: each glyph costs the window's own thread time, most where Vulkan is software
    (docs/live.md)."""
    head = {"running": "checking ...", "not run": "not checked", "error": "error"}.get(v.status, v.summary or v.status)
    colour = OK if v.status == "pass" else WARN if v.status == "running" else FAIL
    out = [(ascii_short(f"{head}  (v: again)", chars), colour)]
    failed = [item for item in v.items if item["status"] != "pass"]
    out += [(ascii_short(f"FAIL {item['name']}", chars), FAIL) for item in failed]
    if failed:
        out += [(part, WARN) for part in _lines(failed[0]["message"], 3, chars)]
    passed = [ascii_short(item.get("short") or item["name"], chars - 4) for item in v.items if item["status"] == "pass"]
    if passed:  # each name whole on its line
        out += [(part, OK) for part in _fill(["ok:", *(f"{p}," for p in passed[:-1]), passed[-1]], 5, chars)]
    return out


def _lines(text, most, width):
    """`text` in lines of the panel's width, at most `most` of them."""
    return _fill(ascii_short(text, 10**6).split(), most, width)


def _fill(words, most, width):
    """The words (each kept whole) in lines of at most `width`, at most `most` lines; "..." where cut short."""
    lines = [""]
    for word in words:
        if len(lines[-1]) + len(word) + 1 > width and lines[-1]:
            lines.append("")
        lines[-1] = f"{lines[-1]} {word}".strip()
    if len(lines) > most:
        lines = lines[:most]
        lines[-1] = lines[-1][: width - 3] + "..."
    return lines
