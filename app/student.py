"""A student's file in the app, the one place where app/ meets it (demo --solution, render --solution): the app
owns the fields, the window and the mouse; the file owns only the physics of its task, through
update(position, velocity, fixed) called once per frame. (`biyon check` runs files apart, in exercises/checker/.)"""

import importlib.util
import os

import numpy as np

from sim import plan as plans
from sim.scene import Scene
from sim.settings import ConfigError


class Student:
    """A loaded file: its task's config, and scenes whose frames are its update()."""

    def __init__(self, module):
        self.module = module

    @classmethod
    def open(cls, path, arch="auto", precision="f32"):
        """Start Taichi for the file (its fields need it), then load it; one-line ConfigError if it cannot."""
        from sim import runtime

        runtime.init(arch, precision)
        return cls(load(path))

    def configure(self, cfg):
        return configure(cfg, self.module)

    def scene(self, cfg):
        return StudentScene(cfg, self.module)


def load(path):
    """Import the student's file (Taichi must be initialised first); one-line ConfigError if it cannot."""
    if not os.path.isfile(path):
        raise ConfigError(f"--solution: {path!r} does not exist")
    spec = importlib.util.spec_from_file_location(f"student_{abs(hash(path))}", path)
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except Exception as exc:
        raise ConfigError(f"--solution: {path} does not load: {type(exc).__name__}: {exc}") from None
    if not callable(getattr(module, "update", None)):
        raise ConfigError(f"--solution: {path} has no update(position, velocity, fixed)")
    return module


def configure(cfg, module):
    """The task's config, starting from the student's own `position` where a polyline task has one."""
    pos = getattr(module, "position", None)
    if cfg.scene != "polyline" or pos is None:
        return cfg
    pts = np.asarray(pos, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 1:
        raise ConfigError("--solution: position must be a list of (x, y) points")
    settings = {"points": [tuple(p) for p in pts]}
    if len(cfg.fixed_indices) and max(cfg.fixed_indices) >= len(pts):
        settings["fixed"] = "none"
    if cfg.links >= len(pts):
        settings["links"] = -1
    return cfg.with_settings(settings)


class StudentScene(Scene):
    """A scene whose frames are the student's update(); energy, health and drawing are the app's."""

    def __init__(self, cfg, module):
        self.module = module
        super().__init__(cfg, plans.Plan(plans.KNOTS, plans.SERIAL, plans.small(cfg.knots), "the student's update()"))

    def advance(self, frames=1):
        for _ in range(frames):
            self.module.update(self.x, self.v, self.pin)
            self.frame += 1
            self.time += self.dt
