"""The live window: GGUI events in, controller calls out (app/window/controls.py); it draws the scenes
(app/draw/drawing.py), the panel (app/window/panel.py) and a compiling notice, and keeps the frame's statistics
for --stats."""

import json
import time
import weakref

from .panel import Panel
from .textbox import TextBox

# a frame, in order: events + the substeps (+ meter, divergence check), vertex buffers, the imgui panel, render
PHASES = ("physics", "buffers", "panel", "show")


class Window:
    """GGUI events in, controller calls out; draws the scene, the panel, the banner and the help."""

    def __init__(self, window, ctl, size, knot_style="squares"):
        import taichi as ti

        self.ti, self.window, self.ctl, self.size, self.knot_style = ti, window, ctl, size, knot_style
        self.panel = Panel(window, ctl, *size)
        student = ctl.student
        self.textbox = TextBox(size, student.lang, student.say) if student else None  # the verdict in Japanese
        self.panel.verdict_drawn = bool(self.textbox and self.textbox.on)
        self.fps, self._last = 0.0, time.perf_counter()
        self.stats = {"frames": 0, "fps_by_task": {}, "switch_s": [], "compiling": [], "plans": {}}
        self._drawings_for = None
        self._ran = weakref.WeakSet()  # scenes that have run a frame here: their kernels are compiled
        self._notice = {}  # the compiling notice being shown: what, and its frames left
        self._down = set()  # keys and buttons down, from the events (see events)

    def cursor_px(self):
        x, y = self.window.get_cursor_pos()
        return (x * self.size[0], y * self.size[1])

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
            if key == ti.ui.LMB and not self.panel.covers(px, self.size):
                ctl.left_press(px)
            elif key == ti.ui.RMB and not self.panel.covers(px, self.size):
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
        the window cannot draw while Taichi compiles, which takes tens of seconds on a machine that has not
        compiled that scene before (the drape's rk4 lanes, docs/window.md), and seconds with Taichi's offline
        cache warm. Two frames (imgui lays a new window out in its first and draws it from the second), each with its
        events as usual; then the scenes count as run."""
        new = [sc for sc in self.ctl.scenes if sc not in self._ran]
        if not new:
            return False
        what = f"task {self.ctl.task} {' and '.join(sc.cfg.integrator for sc in new)}"
        if self._notice.get("what") != what:
            self._notice = {"what": what, "frames": 2}
            self.stats["compiling"].append(what)
            self.stats["plans"][what] = [sc.plan.line() for sc in new]  # the path each scene runs (sim/step/plan.py)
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
        from ..draw.drawing import BLACK, DUEL, Drawing

        key = (tuple(id(sc) for sc in self.ctl.scenes), id(self.ctl.view))
        if self._drawings_for != key:
            for old in getattr(self, "_drawings", []):
                old.destroy()  # free its fields: a lesson switches scenes many times
            colours = (BLACK, DUEL)
            self._drawings = [
                Drawing(sc, self.ctl.view, c, self.knot_style) for sc, c in zip(self.ctl.scenes, colours, strict=False)
            ]
            self._drawings_for = key
        return self._drawings

    def ring(self):
        """Ring the knot where the checker's shrunk counterexample says a student's file differs (a failed
        verdict that found one), at the knot's place now."""
        from ..draw.drawing import Ring

        student, scene = self.ctl.student, self.ctl.scenes[0]
        knot = student.verdict.knot if student else None
        if knot is None or knot >= scene.n:
            return
        if getattr(self, "_ring", None) is None:
            self._ring = Ring()
        px = self._ring.add(self.window.get_canvas(), self.ctl.view, scene.x.to_numpy()[knot])
        if px is not None:
            ring = self.stats.setdefault("ring", {"frames": 0})
            ring.update(knot=int(knot), px=[float(c) for c in px], frames=ring["frames"] + 1)

    def energy_chart(self):
        """The energy chart over the scene (the `e` key), drawn on the canvas (app/draw/chart.py)."""
        log = self.ctl.chart
        if not log.shown:
            return
        if getattr(self, "_chart", None) is None:
            from ..draw.chart import Chart
            from .energy import SAMPLES

            self._chart = Chart(SAMPLES)
        self._chart.add(self.window.get_canvas(), log, self.ctl.left / self.size[0], self.size[1])
        self.stats["chart_frames"] = self.stats.get("chart_frames", 0) + 1

    def arrows(self):
        """The velocity or force arrows (the `a` key) in each scene's colour (app/draw/arrows.py)."""
        from ..draw.arrows import Arrows
        from ..draw.drawing import BLACK, DUEL
        from .arrows import MOST_KNOTS

        found = self.ctl.arrows.vectors(self.ctl.scenes)
        if not found:
            return
        if not hasattr(self, "_arrows"):  # one buffer a scene: GGUI reads each at show()
            self._arrows = [Arrows(MOST_KNOTS), Arrows(MOST_KNOTS)]
        canvas, view = self.window.get_canvas(), self.ctl.view
        drawn = zip(self._arrows[: len(found)], found, (BLACK, DUEL)[: len(found)], strict=True)
        tips = [a.add(canvas, view, x, vec, c) for a, (x, vec), c in drawn]
        self.stats["arrows"] = {"mode": self.ctl.arrows.mode, "tips_px": [t.tolist() for t in tips]}

    def loop(self, max_frames=0, stats_path=None, screenshot=None):
        from ..draw.chart import box as chart_box
        from ..draw.drawing import draw_all
        from ..draw.gui import frame_rgb

        frames, durations, phases, image = 0, {}, {}, None
        checker = {}  # with a student's file: frame times while its checker runs, and after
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
            self.ring()
            self.energy_chart()
            self.arrows()
            if self.panel.verdict_drawn:  # after the scene: over it, where the panel's English box would be
                self.textbox.draw(self.window.get_canvas(), self.ctl.student.verdict)
            marks.append(time.perf_counter())
            self.panel.draw(self.fps)
            marks.append(time.perf_counter())
            if screenshot and frames == max_frames - 1:
                image = frame_rgb(self.window)  # the scene as drawn (the panel is added by show)
            if self.ctl.recorder.on:
                self.ctl.recorder.add(image if image is not None else frame_rgb(self.window))
            self.window.show()
            now = time.perf_counter()
            marks.append(now)
            split = phases.setdefault(self.ctl.task, {p: [] for p in PHASES})
            for p, a, b in zip(PHASES, marks[:-1], marks[1:], strict=True):
                split[p].append(b - a)
            dt, self._last = now - self._last, now
            self.fps = 1 / dt if not self.fps else 0.9 * self.fps + 0.1 / max(dt, 1e-6)
            durations.setdefault(self.ctl.task, []).append(dt)
            if self.ctl.student:  # frames while the checker runs in the background, and the others
                busy = self.ctl.student.verdict.status == "running"
                checker.setdefault("checking" if busy else "idle", []).append(dt)
            frames += 1
            if max_frames and frames >= max_frames:
                break
        self.stats["frames"] = frames
        rec = self.ctl.recorder
        if rec.on:  # closing the window ends the recording and saves it
            rec.stop()
        self.stats["recorded"] = {"saved": rec.saved, "frames": rec.frames, "error": rec.error}
        self.stats["fixed_at_exit"] = [int(i) for i in self.ctl.scenes[0].pinned().nonzero()[0]]
        self.stats["task_at_exit"], self.stats["integrator_at_exit"] = self.ctl.task, self.ctl.integrator
        if self.ctl.scenes[0].n <= 1000:
            x = self.ctl.scenes[0].x.to_numpy()
            self.stats["x_at_exit"] = x.tolist()
            self.stats["knots_px_at_exit"] = self.ctl.view.project(x).tolist()  # x right, y up, from bottom-left
        self.stats["free_area_px"] = [self.ctl.left, self.size[0]]
        self.stats["slow"], self.stats["scene_frames_at_exit"] = self.ctl.slow, self.ctl.scenes[0].frame
        self.stats["period_line"] = self.ctl.period.line(self.ctl.scenes[0])  # as the panel shows it
        self.stats["chart"] = {  # the chart's data at exit: each scene's method and its totals
            "shown": self.ctl.chart.shown,
            "box": list(chart_box(self.ctl.left / self.size[0])),
            "totals": {s.scene.cfg.integrator: s.column("total").tolist() for s in self.ctl.chart.series},
        }

        # median frame time per task: compile and switch hiccups do not count
        def median_fps(by):
            return {k: 1 / sorted(d)[len(d) // 2] for k, d in by.items() if len(d) > 2}

        self.stats["fps_by_task"] = median_fps(durations)
        if self.ctl.student:  # the file's child: the exchange's cost, the reloads, the verdict
            self.stats["live"] = self.ctl.student.stats()
            fps = median_fps(checker)
            self.stats["live"].update(fps_checking=fps.get("checking"), fps_idle=fps.get("idle"))
            self.stats["banner"] = self.ctl.banner
            self.stats["textbox"] = self.textbox.shown  # the Japanese verdict as drawn last (None: not drawn)
        self.stats["frame_ms_by_task"] = {  # median ms of each phase of a frame (see PHASES)
            t: {p: 1000 * sorted(d)[len(d) // 2] for p, d in split.items()}
            for t, split in phases.items()
            if len(split["physics"]) > 2
        }
        if screenshot and image is not None:
            import imageio.v3 as iio

            from ..files.staging import atomic_path

            with atomic_path(screenshot) as tmp:
                iio.imwrite(tmp, image, extension=".png")
        if stats_path:
            from ..files.staging import atomic_path

            with atomic_path(stats_path) as tmp, open(tmp, "w") as fh:
                json.dump(self.stats, fh, indent=1)
        self.window.destroy()
        return 0
