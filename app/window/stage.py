"""What the window has on stage: the task, its constants as the panel set them, and the scenes that run them (the
main one, and the duel's second). The Controller (app/window/controls.py) changes them on keys and sliders; the window
draws them."""

import dataclasses
import math

import numpy as np

from sim import PRESETS, build
from sim.facade.scenes import Scenes

TASKS = list(PRESETS)  # the handout's 1..8, then any scenes beyond it
CACHE_SCENES = 24  # compiled scenes kept for instant switching


class Stage:
    def __init__(self, task, integrator=None, file=None, settings=None, compare=None, student=None):
        self.file, self.settings = file, dict(settings or {})
        self.student = student  # a student's file (app/live/student.py): its update() drives the main scene
        self.tasks = [str(task)] if student else TASKS
        self.task_index = self.tasks.index(str(task)) if str(task) in self.tasks else 0
        self.integrator, self.compare = integrator, compare
        self.scenes = []
        self._scenes = Scenes(keep=CACHE_SCENES)  # compiled scenes by structure (sim/facade/scenes.py)
        self._student_scene = None  # the student's scene (its update() is the module's)

    @property
    def task(self):
        return self.tasks[self.task_index]

    def step_task(self, step):
        """The next (or previous) task, with its preset's method."""
        self.task_index = (self.task_index + step) % len(self.tasks)
        self.integrator = None

    def set_task(self, task):
        self.task_index = self.tasks.index(str(task))
        self.integrator = None

    def base_config(self):
        settings = dict(self.settings)
        if self.integrator:
            settings["integrator"] = self.integrator
        cfg = build(self.task, file=self.file, settings=settings, task_wins=True)
        if self.student:
            cfg = self.student.configure(cfg)
        return cfg

    def config(self, integrator=None):
        cfg = self.base
        p = self.params
        g = tuple(p["gmag"] * d for d in self.gdir) if p["gravity"] else (0.0,) * cfg.dim
        return dataclasses.replace(
            cfg,
            k=p["k"],
            c=p["c"] if p["damper"] else 0.0,
            m=p["m"],
            g=g,
            dt=p["dt"],
            substeps=p["substeps"],
            integrator=integrator or cfg.integrator,
        )

    def load(self):
        """Fresh scenes of the current task with its preset's constants."""
        self.base = self.base_config()
        self.integrator = self.base.integrator
        cfg = self.base
        gmag = math.sqrt(sum(v * v for v in cfg.g))
        down = (0.0, -1.0) if cfg.dim == 2 else (0.0, -1.0, 0.0)
        self.gdir = tuple(v / gmag for v in cfg.g) if gmag else down
        self.params = dict(
            k=cfg.k,
            c=cfg.c if cfg.c > 0 else 5.0,
            m=cfg.m,
            dt=cfg.dt,
            substeps=cfg.substeps,
            gmag=gmag if gmag else (980.0 if cfg.dim == 2 else 9.8),
            gravity=gmag > 0,
            damper=cfg.c > 0,
        )
        if self.student:  # the file's constants as it writes them, where it does
            self.student.take_written()
            self.adopt(self.student.written)
        self.scenes = []
        self.rebuild(carry=False)

    def adopt(self, consts):
        """A student's file's constants as written (app/live/student.py) become the panel's: k, m, dt, c (0: the
        damper off), g (0: gravity off) and the rest length l0, which the meter and the energy read."""
        p = self.params
        number = {n: float(v) for n, v in consts.items() if isinstance(v, (int, float)) and math.isfinite(v)}
        p.update({n: number[n] for n in ("k", "m", "dt") if number.get(n, 0) > 0})
        if "c" in number:
            p["damper"] = number["c"] > 0
            p["c"] = number["c"] if number["c"] > 0 else p["c"]
        if consts.get("g") is not None:
            g = np.atleast_1d(np.asarray(consts["g"], float))
            gmag = float(np.linalg.norm(g))
            p["gravity"] = gmag > 0
            if gmag > 0 and np.isfinite(gmag):
                p["gmag"] = gmag
                self.gdir = tuple(float(v) / gmag for v in g) if len(g) == self.base.dim else self.gdir
        if number.get("l0", 0) > 0:
            self.base = dataclasses.replace(self.base, l0=number["l0"])

    def _scene(self, cfg, student=False):
        if student:
            self._student_scene = self._student_scene or self.student.scene(cfg)
            self._student_scene.retune(cfg)
            return self._student_scene
        return self._scenes.get(cfg, busy=self.scenes)

    def rebuild(self, carry=True):
        """Scenes for the current settings; with carry, the motion goes on from the current state."""
        methods = [self.integrator] + ([self.compare] if self.compare else [])
        old = [(sc.state_and_pins(), sc.time, sc.frame) for sc in self.scenes] if carry else []
        self.scenes = []
        for n, method in enumerate(methods):
            sc = self._scene(self.config(method), student=self.student is not None and n == 0)
            self.scenes.append(sc)
            if carry and old:
                (x, v, pin), t, f = old[min(n, len(old) - 1)]
                sc.set_state(x, v, pin)
                sc.time, sc.frame = t, f
                if sc.cfg.substeps == "auto":
                    sc.replan()  # the meter at the carried state (the panel's next refresh does it otherwise)
            else:
                sc.reset()
