"""What the live window's controls do, separate from the window: keys, the panel's settings, the duel (the mouse:
app/window/mouse.py).

The window (demo.py) turns GGUI events into these calls; tests call them directly.
"""

import math
import time

import numpy as np

from sim import INTEGRATORS
from sim.facade.run import Diverged, check

from ..draw.view import view_for
from .arrows import ArrowMode
from .energy import EnergyLog
from .mouse import Mouse
from .period import PeriodWatch
from .record import Recorder
from .stage import Stage

METER_EVERY = 0.4  # s of wall time between refreshes of the stability meter in the window
SLOW = (1, 2, 4, 8)  # slow motion: a scene's frame every this many window frames (full, 1/2, 1/4, 1/8)

CONTROLS = (
    ("Left drag", "move a knot (held still while dragged)"),
    ("Right click", "toggle a knot fixed (blue) / free (red)"),
    ("Right drag", "turn the 3D net (trackball)"),
    ("Right / Left", "next / previous task"),
    ("Tab / Shift+Tab", "next / previous integrator"),
    ("c", "integrator duel on/off (this method against the next)"),
    ("space", "pause / run"),
    ("s", "one frame while paused"),
    ("t", "slow motion: full, 1/2, 1/4, 1/8 speed (the same dt)"),
    ("e", "energy chart on/off (a duel: each method's total in its colour)"),
    ("a", "arrows: velocity, then force, then none"),
    ("o", "record the window to MP4 in this folder / stop and save"),
    ("r", "reset the task"),
    ("g", "gravity on/off"),
    ("d", "damper on/off"),
    ("p", "fold / unfold the panel (the view re-centres)"),
    ("v", "with --solution: run the checker on the file again"),
    ("h", "this help"),
    ("Esc / q", "quit"),
)


class Controller:
    def __init__(
        self,
        task="1",
        integrator=None,
        file=None,
        settings=None,
        compare=None,
        size=(640, 480),
        student=None,
        panel_px=0.0,
    ):
        self.size = size
        self.panel_px = panel_px  # how wide the panel is when shown (pixels); the view frames the rest
        self.panel = panel_px > 0  # shown
        self.stage = Stage(task, integrator, file, settings, compare, student)
        self.paused, self.help, self.banner = False, False, None
        self.slow, self._ticks = 1, 0  # slow motion: a frame of the scenes every `slow` window frames
        self.banner_from_file = False  # the banner is the student's file's: a good save clears it
        self.mouse = Mouse()
        self.chart = EnergyLog()  # the energy chart's samples (app/window/energy.py)
        self.period = PeriodWatch()  # the period measured from the motion (app/window/period.py)
        self.arrows = ArrowMode()  # velocity or force arrows on the knots (app/window/arrows.py)
        self.recorder = Recorder()  # the window's frames to MP4 (app/window/record.py; the window feeds it)
        self._metered = -math.inf  # when the stability meter last ran (monotonic s)
        self._meter_cost = 0.0  # and how long it took (s)
        self.load_task()

    # ---- what is on stage (app/window/stage.py) -------------------------------------------------------------
    task = property(lambda self: self.stage.task)
    tasks = property(lambda self: self.stage.tasks)
    scenes = property(lambda self: self.stage.scenes)
    params = property(lambda self: self.stage.params)
    base = property(lambda self: self.stage.base)
    integrator = property(lambda self: self.stage.integrator)
    compare = property(lambda self: self.stage.compare)
    student = property(lambda self: self.stage.student)

    def load_task(self):
        """Fresh scenes of the current task with its preset's constants, and a view that frames them."""
        self.mouse.release(self.scenes)
        self.stage.load()
        self.view = view_for(self.base, self.size, self.left)
        self.banner = None
        self._metered = time.monotonic()
        self.chart.record(self.scenes, fresh=True)

    def rebuild(self, carry=True):
        """Scenes for the current settings; with carry, the motion goes on from the current state."""
        self.mouse.release(self.scenes)
        self.stage.rebuild(carry)
        self._metered = time.monotonic()
        self.chart.record(self.scenes, fresh=True)

    # ---- keys ----------------------------------------------------------------------------------------
    def key(self, name, shift=False):
        """Handle a key by GGUI's name ('Right', 'Tab', ' ', 'r', ...). Returns False to quit."""
        if name in ("Escape", "q"):
            return False
        if name in ("Right", "Left"):
            self.stage.step_task(1 if name == "Right" else -1)
            self.load_task()
        elif name == "Tab":
            self.cycle_integrator(-1 if shift else 1)
        elif name == " ":
            self.paused = not self.paused
        elif name == "s":
            self.step(force=True)
        elif name == "t":
            self.slow, self._ticks = SLOW[(SLOW.index(self.slow) + 1) % len(SLOW)], 0
        elif name == "r":
            self.reset()
        elif name == "g":
            self.set("gravity", not self.params["gravity"])
        elif name == "d":
            self.set("damper", not self.params["damper"])
        elif name == "h":
            self.help = not self.help
        elif name == "e":
            self.chart.shown = not self.chart.shown
        elif name == "a":
            self.arrows.next()
        elif name == "o":
            self.record()
        elif name == "p":
            self.fold_panel(self.panel)
        elif name == "c":  # a student's file is compared with the answer key, the reference with the next method
            self.set_compare(None if self.compare else self.integrator if self.student else self.next_integrator(1))
        elif name == "v" and self.student:
            self.student.start_verdict()
        return True

    def record(self):
        """Start recording, or stop and save (at the scene's frame rate: played back, full speed is real time)."""
        if self.recorder.on:
            self.recorder.stop()
        else:
            self.recorder.start(self.task, int(min(60, max(10, round(1 / self.scenes[0].dt)))))

    @property
    def left(self):
        """Pixels the panel covers on the window's left (0 when folded)."""
        return self.panel_px if self.panel else 0.0

    def fold_panel(self, fold=True):
        """Fold the panel away (or back): the view re-centres on the free area, keeping its rotation."""
        self.panel = self.panel_px > 0 and not fold
        self.view = view_for(self.scenes[0].cfg, self.size, self.left, rot=getattr(self.view, "rot", None))

    def next_integrator(self, step):
        return INTEGRATORS[(INTEGRATORS.index(self.integrator) + step) % len(INTEGRATORS)]

    def cycle_integrator(self, step):
        self.set_integrator(self.next_integrator(step))

    def set_integrator(self, name):
        if name != self.integrator and not self.student:
            self.stage.integrator = name
            if self.compare == name:
                self.stage.compare = self.next_integrator(1)
            self.rebuild()

    def set_compare(self, name):
        self.stage.compare = name
        self.rebuild()

    def set_task(self, task):
        self.stage.set_task(task)
        self.load_task()

    def set(self, name, value):
        """A panel setting (k, c, m, gmag, dt, substeps, gravity, damper); recompiles only when needed."""
        old = self.params.get(name)
        if isinstance(value, float) and isinstance(old, float) and abs(value - old) <= 1e-6 * max(1.0, abs(old)):
            return  # a slider hands back its own value rounded to f32: not a change
        if old != value:
            self.stage.params[name] = value
            self.rebuild()

    def reset(self):
        self.mouse.release(self.scenes)
        for sc in self.scenes:
            sc.reset()
        self.banner, self.paused, self.banner_from_file = None, False, False
        self._ticks = 0
        self.chart.record(self.scenes, fresh=True)

    # ---- time ----------------------------------------------------------------------------------------
    def step(self, force=False):
        """One frame, unless paused (force: the `s` key). A divergence pauses with a banner, never NaN."""
        if self.student:
            took = self.student.poll()
            written = self.student.take_written()
            if written is not None:  # a save took over: its constants as written are the panel's now
                self.stage.adopt(written)
                self.rebuild()
            if took and self.banner_from_file:
                self.banner, self.paused, self.banner_from_file = None, False, False  # a good save takes over
        if (self.paused and not force) or self.banner:
            return
        self.mouse.hold(self.scenes, self.view)
        self._ticks += 1
        if not force and self._ticks % self.slow:
            return  # slow motion: this window frame shows the last frame again
        for sc in self.scenes:
            sc.save()
        for sc in self.scenes:  # the student's scene first: while its answer is late, the duel's other waits
            before = sc.frame
            try:
                sc.advance(1)
            except Exception as exc:  # a student's file that raises or stops pauses the view, it does not crash it
                self.paused, self.banner_from_file = True, self.student is not None
                hint = "fix the file and save; r resets"
                self.banner = f"{exc} — {hint}" if self.student else f"{type(exc).__name__}: {exc}"
                return
            if sc.frame == before:
                return
        for sc in self.scenes:
            try:
                check(sc)
            except Diverged as exc:
                for other in self.scenes:
                    other.restore()
                self.paused = True
                self.banner = f"{sc.cfg.integrator} failed at dt={sc.dt:.4g} s — press r to reset. {exc}"
                return
        self.chart.record(self.scenes)  # the parts that the checks' launches just summed
        self.period.add(self.scenes[0])

    # ---- mouse (app/window/mouse.py) ----------------------------------------------------------------------
    def left_press(self, px):
        self.mouse.left_press(self.scenes, self.view, px)

    def left_move(self, px):
        self.mouse.left_move(self.scenes, self.view, px)

    def left_release(self):
        self.mouse.release(self.scenes)

    def right_press(self, px):
        self.mouse.right_press(self.scenes, self.view, px)

    def right_move(self, px):
        self.mouse.right_move(self.scenes, self.view, px)

    def right_release(self, px):
        self.mouse.right_release(self.scenes, self.view, px)

    # ---- read-outs -----------------------------------------------------------------------------------
    def energy(self):
        return self.scenes[0].energy()

    def meter(self, now=None):
        """(h, the meter's Estimate) of the main scene: refreshed at most every METER_EVERY s of wall time (a few
        times a second), at once after a change of task, method or constant; substeps=auto re-plans with it."""
        sc = self.scenes[0]
        now = time.monotonic() if now is None else now
        if sc.last_estimate is None or now - self._metered >= max(METER_EVERY, 10 * self._meter_cost):
            start = time.perf_counter()
            sc.replan()
            self._meter_cost = time.perf_counter() - start  # the meter stays under a tenth of the window's time
            self._metered = now
        return sc.h, sc.last_estimate

    def distance(self):
        """Largest distance between the duel's two knots of the same index."""
        if len(self.scenes) < 2:
            return 0.0
        a, b = (sc.x.to_numpy() for sc in self.scenes[:2])
        return float(np.max(np.linalg.norm(a - b, axis=1)))
