"""`biyon demo`: the live classroom window (Taichi GGUI). Controls: see controls.CONTROLS, or press h.

With no display it says so and renders the demo headless instead.
"""

import argparse
import json
import os
import sys
import time
import weakref

from sim import INTEGRATORS, TASK_TITLES

from .args import SETTINGS_EPILOG, UsageError, add_scene_args, input_path, scene_config
from .controls import CONTROLS, TASKS, Controller

PANEL = (0.0, 0.0, 0.27, 1.0)  # x, y, width, height as fractions of the window, top-left origin
FOLDED = (0.0, 0.0, 0.12, 0.08)  # the folded panel: a button that unfolds it
OK, WARN, FAIL = (0.2, 0.8, 0.3), (1.0, 0.75, 0.1), (1.0, 0.25, 0.2)
# a frame, in order: events + the substeps (+ meter, divergence check), vertex buffers, the imgui panel, render
PHASES = ("physics", "buffers", "panel", "show")


def add_parser(sub):
    p = sub.add_parser(
        "demo",
        help="the live window: drag, pin, turn, switch tasks and integrators",
        description="Open the live classroom window.\n\ncontrols:\n" + "\n".join(f"  {k:<16}{v}" for k, v in CONTROLS),
        epilog=SETTINGS_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_scene_args(p)
    p.add_argument("--compare", metavar="A,B", help="integrator duel: two methods side by side")
    p.add_argument("--size", default="960x540", help="window size WxH (default 960x540)")
    p.add_argument(
        "--knots", choices=("squares", "spheres"), default="squares", help="3D knots: 7-px squares or shaded spheres"
    )
    p.add_argument(
        "--solution", metavar="FILE.py", type=input_path, help="run a student's exercise file (its update()) live"
    )
    p.add_argument("--paused", action="store_true", help="start paused (space runs)")
    p.add_argument("--frames", type=int, default=0, help="quit after this many frames (0: run until closed)")
    p.add_argument("--stats", metavar="FILE.json", help="write frames per second and switch times here on exit")
    p.add_argument("--screenshot", metavar="FILE.png", help="with --frames: save the last frame as PNG")
    p.add_argument("--out", default="out/demo", help="where the headless fallback renders (default out/demo)")
    p.set_defaults(run=run)


def has_display():
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def run(args):
    from .render import parse_size

    size = parse_size(args.size)
    if args.frames < 0:
        raise UsageError(f"--frames: {args.frames} must be >= 0; allowed: 0 (run until closed) or more")
    stats = None
    if args.stats is not None:
        from .files import check_file

        stats = check_file(args.stats, "--stats", (".json",))
    shot = None
    if args.screenshot is not None:
        from .files import check_file

        if not args.frames:
            raise UsageError("--screenshot: needs --frames N (the frame it saves is the last one)")
        shot = check_file(args.screenshot, "--screenshot", (".png",))
    task = args.task or "1"
    if task not in TASKS:
        raise UsageError(f"--task: {task!r} is not a task; allowed: {', '.join(TASKS)}")
    integrator, compare = args.integrator, None
    if args.compare:
        names = [s.strip() for s in args.compare.split(",")]
        bad = [n for n in names if n not in INTEGRATORS]
        if len(names) != 2 or bad:
            raise UsageError(
                f"--compare: {args.compare[:80]!r} is not two methods A,B; allowed: {', '.join(INTEGRATORS)}"
            )
        integrator, compare = names

    # bad settings fail here, before a window opens or the fallback says a word
    first = scene_config(args, default_task=task, integrator=integrator)
    if not has_display():
        return headless_fallback(args, first)
    from sim.presets import parse_sets

    from .draw import open_window

    settings = parse_sets(args.set)
    for flag in ("dt", "substeps", "precision", "arch"):
        if getattr(args, flag) is not None:
            settings[flag] = getattr(args, flag)
    try:
        window = open_window("Biyooooooooon!", size, show=True)
    except RuntimeError as exc:
        raise UsageError(str(exc)) from None
    student = None
    if args.solution:
        from .student import Student

        student = Student.open(args.solution, settings.get("arch", "auto"), settings.get("precision", "f32"))
    panel_px = PANEL[2] * size[0]
    ctl = Controller(task, integrator, args.config, settings, compare, size, student=student, panel_px=panel_px)
    ctl.paused = args.paused
    return Window(window, ctl, size, args.knots).loop(args.frames, stats, shot)


def headless_fallback(args, first):
    """No display: the demo's task (or every task when none was named) rendered as GIFs, 180 frames at 30 fps."""
    from sim.presets import HANDOUT

    from . import render

    print(
        f"biyon demo: no display (DISPLAY is not set): rendering the demo headless to {args.out}/ instead",
        file=sys.stderr,
    )
    tasks = [first.task] if args.task is not None else list(HANDOUT)
    configs = [scene_config(args, task=t, integrator=first.integrator) for t in tasks]
    return render.render(configs, args.out, 180, 30.0, (640, 480), ("gif",), args.solution)


class Window:
    """GGUI events in, controller calls out; draws the scene, the panel, the banner and the help."""

    def __init__(self, window, ctl, size, knots="squares"):
        import taichi as ti

        self.ti, self.window, self.ctl, self.size, self.knot_style = ti, window, ctl, size, knots
        self.fps, self._last = 0.0, time.perf_counter()
        self.stats = {"frames": 0, "fps_by_task": {}, "switch_s": [], "compiling": [], "plans": {}}
        self._drawings_for = None
        self._ran = weakref.WeakSet()  # scenes that have run a frame here: their kernels are compiled
        self._notice = {}  # the compiling notice being shown: what, and its frames left
        self._down = set()  # keys and buttons down, from the events (see events)

    def cursor_px(self):
        x, y = self.window.get_cursor_pos()
        return (x * self.size[0], y * self.size[1])

    def over_panel(self, px):
        """Whether a click at px falls on the panel (or, folded, on its small unfold button)."""
        if not self.ctl.panel:
            x0, y0, w, h = FOLDED
            return px[0] <= (x0 + w) * self.size[0] and px[1] >= (1 - y0 - h) * self.size[1]
        x0, _, w, _ = PANEL
        return px[0] <= (x0 + w) * self.size[0]

    def events(self):
        """This frame's keys and clicks, in the order they came. GGUI's events carry only their key, and its
        PRESS and RELEASE lists lose the order between them (Shift+Tab, then Tab, read in one slow frame: the Tab
        came as shifted), so every event is read in one list, and a key's event is a press unless the key is
        down; the keys down are checked against GGUI's state after each frame."""
        ti, ctl = self.ti, self.ctl
        for e in self.window.get_events():
            key, px = e.key, self.cursor_px()
            if key in self._down:  # its release
                self._down.discard(key)
                if key == ti.ui.LMB:
                    ctl.left_release()
                elif key == ti.ui.RMB:
                    ctl.right_release(px)
                continue
            self._down.add(key)
            if key == ti.ui.LMB and not self.over_panel(px):
                ctl.left_press(px)
            elif key == ti.ui.RMB and not self.over_panel(px):
                ctl.right_press(px)
            elif key not in (ti.ui.LMB, ti.ui.RMB, ti.ui.MMB, ti.ui.SHIFT):
                before = (ctl.task, ctl.integrator, ctl.compare)
                start = time.perf_counter()
                if not ctl.key(key, ti.ui.SHIFT in self._down):
                    return False
                if (ctl.task, ctl.integrator, ctl.compare) != before:
                    self.stats["switch_s"].append(
                        {"to": f"task {ctl.task} {ctl.integrator}", "s": time.perf_counter() - start}
                    )
        self._down = {k for k in self._down if self.window.is_pressed(k)}  # a release missed: no key stays down
        px = self.cursor_px()
        if self.window.is_pressed(ti.ui.LMB):
            ctl.left_move(px)
        if self.window.is_pressed(ti.ui.RMB):
            ctl.right_move(px)
        return True

    def announce(self):
        """Whether this frame is a notice that the scene is compiling, drawn before a scene's first frame here:
        the window cannot draw while Taichi compiles, which takes up to a minute on a machine that has not
        compiled that scene before (the drape's rk4 lanes: 84 s cold), and seconds with Taichi's offline cache
        warm. Two frames (imgui lays a new window out in its first and draws it from the second), each with its
        events as usual; then the scenes count as run."""
        new = [sc for sc in self.ctl.scenes if sc not in self._ran]
        if not new:
            return False
        what = f"task {self.ctl.task} {' and '.join(sc.cfg.integrator for sc in new)}"
        if self._notice.get("what") != what:
            self._notice = {"what": what, "frames": 2}
            self.stats["compiling"].append(what)
            self.stats["plans"][what] = [sc.plan.line() for sc in new]  # the path each scene runs (sim/plan.py)
        if self._notice["frames"] == 0:
            self._ran.update(new)
            self._notice = {}
            return False
        self._notice["frames"] -= 1
        self.window.get_canvas().set_background_color((1.0, 1.0, 1.0))
        with self.window.get_gui().sub_window("compiling", 0.3, 0.42, 0.5, 0.14) as w:
            w.text(f"compiling {what} ...")
            w.text("the first time on a machine this can take a minute")
        return True

    def drawings(self):
        from .draw import BLACK, Drawing

        key = (tuple(id(sc) for sc in self.ctl.scenes), id(self.ctl.view))
        if self._drawings_for != key:
            for old in getattr(self, "_drawings", []):
                old.destroy()  # free its fields: a lesson switches scenes many times
            colours = (BLACK, (0.95, 0.5, 0.0))
            self._drawings = [
                Drawing(sc, self.ctl.view, c, self.knot_style) for sc, c in zip(self.ctl.scenes, colours, strict=False)
            ]
            self._drawings_for = key
        return self._drawings

    def panel(self):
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
            if w.button("previous task"):
                ctl.key("Left")
            if w.button("next task"):
                ctl.key("Right")
            if ctl.student:
                w.text("update(): your file")
            else:
                w.text(f"integrator: {ctl.integrator}")
                if w.button("next integrator"):
                    ctl.key("Tab")
            sc = ctl.scenes[0]
            w.text(f"t = {sc.time:.2f} s   {self.fps:.0f} fps")
            w.text(f"energy {ctl.energy():.5g}")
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
                w.text(f"orange {ctl.compare}", color=(0.95, 0.5, 0.0))
                w.text(f"max distance {ctl.distance():.4g}")
            ctl.paused = w.checkbox("paused (space)", ctl.paused)
            w.text("h: help")
        self._dialogs(gui)

    def _dialogs(self, gui):
        ctl = self.ctl
        if ctl.banner:
            with gui.sub_window("diverged", 0.3, 0.02, 0.68, 0.16) as b:
                b.text(ctl.banner[:110], color=FAIL)
                b.text(ctl.banner[110:220], color=FAIL)
        if ctl.help:
            with gui.sub_window("controls", 0.3, 0.2, 0.5, 0.6) as h:
                for k, v in CONTROLS:
                    h.text(f"{k:<16} {v}")

    def loop(self, max_frames=0, stats_path=None, screenshot=None):
        from .draw import draw_all, frame_rgb

        frames, durations, phases, image = 0, {}, {}, None
        while self.window.running:
            marks = [time.perf_counter()]
            if not self.events():
                break
            if self.announce():
                self.window.show()
                self._last = time.perf_counter()
                continue
            self.ctl.step()
            self.ti.sync()  # so that the simulation's time is not billed to drawing
            marks.append(time.perf_counter())
            draw_all(self.window, self.drawings())
            marks.append(time.perf_counter())
            self.panel()
            marks.append(time.perf_counter())
            if screenshot and frames == max_frames - 1:
                image = frame_rgb(self.window)  # the scene as drawn (the panel is added by show)
            self.window.show()
            now = time.perf_counter()
            marks.append(now)
            split = phases.setdefault(self.ctl.task, {p: [] for p in PHASES})
            for p, a, b in zip(PHASES, marks[:-1], marks[1:], strict=True):
                split[p].append(b - a)
            dt, self._last = now - self._last, now
            self.fps = 1 / dt if not self.fps else 0.9 * self.fps + 0.1 / max(dt, 1e-6)
            durations.setdefault(self.ctl.task, []).append(dt)
            frames += 1
            if max_frames and frames >= max_frames:
                break
        self.stats["frames"] = frames
        self.stats["fixed_at_exit"] = [int(i) for i in self.ctl.scenes[0].pinned().nonzero()[0]]
        self.stats["task_at_exit"], self.stats["integrator_at_exit"] = self.ctl.task, self.ctl.integrator
        if self.ctl.scenes[0].n <= 1000:
            x = self.ctl.scenes[0].x.to_numpy()
            self.stats["x_at_exit"] = x.tolist()
            self.stats["knots_px_at_exit"] = self.ctl.view.project(x).tolist()  # x right, y up, from bottom-left
        self.stats["free_area_px"] = [self.ctl.left, self.size[0]]
        # median frame time per task: compile and switch hiccups do not count
        self.stats["fps_by_task"] = {t: 1 / sorted(d)[len(d) // 2] for t, d in durations.items() if len(d) > 2}
        self.stats["frame_ms_by_task"] = {  # median ms of each phase of a frame (see PHASES)
            t: {p: 1000 * sorted(d)[len(d) // 2] for p, d in split.items()}
            for t, split in phases.items()
            if len(split["physics"]) > 2
        }
        if screenshot and image is not None:
            import imageio.v3 as iio

            from .files import atomic_path

            with atomic_path(screenshot) as tmp:
                iio.imwrite(tmp, image, extension=".png")
        if stats_path:
            from .files import atomic_path

            with atomic_path(stats_path) as tmp, open(tmp, "w") as fh:
                json.dump(self.stats, fh, indent=1)
        self.window.destroy()
        return 0
