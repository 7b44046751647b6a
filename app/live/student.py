"""A student's file in the app (demo --solution, render --solution), run live in a sandboxed child (app/live/child.py):
the app owns the fields, the window and the mouse; the file owns only the physics of its task, through
update(position, velocity, fixed), which the child runs once per frame on the state the window sends.

Saving the file reloads it: a new child loads and compiles the saved file and runs one frame of the current state
as a smoke test while the old one goes on driving the scene; only a file that loads, answers in time and gives
finite numbers replaces it, and its constants as written become the panel's (a save is the file's word). The
sliders k, c, m, |g|, dt and the gravity and damper switches replace the file's constants of those names the same
way (a recompile in a new child); substeps do not apply to a file.
After each load of the file the checker runs in the background, and the panel shows its items."""

import json
import math
import os
import sys
import time
from dataclasses import dataclass

import numpy as np

from sim import runtime
from sim.setup.settings import ConfigError

from .child import DIED, LOAD_S, Link, result_of
from .launcher import Launcher
from .scene import LiveScene
from .verdict import Verdict

WATCH_S = 0.25  # how often the file's modification time is read
SLIDERS = ("k", "c", "m", "g", "dt")  # the constants the panel's sliders and switches replace in the file


@dataclass
class Load:
    """A child loading the file: what it loads (time stamp, constants), since when, why; then its answers."""

    child: object
    want: tuple
    began: float
    reason: str  # open, save or constants
    info: dict = None  # its J answer
    shape: tuple = None  # of its smoke frame's state


class Student:
    """A file being run live: its child, the next one loading, a spare one starting, and the checker's verdict."""

    def __init__(self, path, task, lang="en", say=None):
        self.path, self.task, self.lang = os.path.abspath(path), str(task), lang
        self.name = os.path.basename(path)
        self.say = say or (lambda text: print(f"biyon: {text}", file=sys.stderr, flush=True))
        from exercises.checker.sandbox import sandbox_kind

        self.sandboxed = sandbox_kind() == "bwrap"
        self.info = {}
        self.candidate = None  # the Load under way
        self.launcher = Launcher()  # starts and stops the children, with a spare for the next load
        self.overrides, self.first_cfg, self.scene_ref = {}, None, None
        self.written = {}  # the file's constants as written (its last load without the sliders' values)
        self.new_written = False  # written changed since the window last took it (take_written)
        self.seen, self._watched = self._mtime(), 0.0
        self.loaded = None  # the file's time stamp and the constants that the active child runs
        self.failed_at, self.reloads = None, []
        self.line, self.error = "", None  # the panel's load line, and the last failed load's message
        self.link = Link(None, self._stopped)  # the active child's frame exchange (app/live/child.py)
        self.verdict, self.verdicts = Verdict(self.task, self.path, lang), True

    # ---- opening -------------------------------------------------------------------------------------
    @classmethod
    def open(cls, path, task, arch="auto", precision="f32", lang="en", verdicts=True):
        """Start Taichi here (the scene's fields), the file's child, and load it (blocking); one-line ConfigError
        if it cannot. verdicts: each good save starts the checker in the background (the window's panel)."""
        from ..files.paths import check_input

        path = check_input(path, "--solution", "a student's .py file")
        runtime.init(arch, precision)
        student = cls(path, task, lang)
        student.verdicts = verdicts
        if not student.sandboxed:
            student.say("no sandbox here (bubblewrap does not run): the file runs as a plain child process")
        began = time.perf_counter()
        try:
            student._begin()
            while student.candidate is not None:  # the same load as a save's, waited for
                student._advance(wait=0.05)
        except BaseException:  # Ctrl-C or SIGTERM during the load: its child ends with us
            student.close()
            raise
        if student.link.child is None:
            student.close()
            why = student.reloads[-1]["error"] if student.reloads else student.line
            raise ConfigError(f"--solution: {path} {why}")
        student.open_s = time.perf_counter() - began  # a load without a spare: Python and Taichi start too
        student.launcher.start_spare()
        return student

    def start_verdict(self):
        self.verdict.start()

    def configure(self, cfg):
        return configure(cfg, self.info.get("position"))

    def scene(self, cfg, blocking=False):
        self.first_cfg = self.first_cfg or cfg
        sc = LiveScene(cfg, self, blocking)
        self.scene_ref = sc
        return sc

    def close(self):
        """Stop the verdict and every child: nothing of the file outlives the window."""
        self.launcher.close()  # the starts and stops asked for so far are done, and the spare closed
        self.verdict.stop()
        for child in (self.link.child, self.candidate and self.candidate.child):
            if child is not None:
                child.close()
        self.link.child = self.candidate = None

    def _stopped(self, child, why):
        """The active child stopped (stuck, or its process ended): it goes, and the panel and terminal say why."""
        self.launcher.retire(child)
        self.error = why
        self.say(f"{self.name}: {why}")

    # ---- reloads (called once per window frame) ------------------------------------------------------
    def poll(self):
        """Watch the file, move a load on, read the verdict. Returns True when a new load took over."""
        now = time.perf_counter()
        if now - self._watched >= WATCH_S:
            self._watched = now
            seen = self._mtime()
            if seen != self.seen:
                self.seen = seen
                self.failed_at = None
                self.overrides = {}  # a save: the file's constants as written
        took_over = False
        if self.candidate is None and self._wanted():
            self._begin()
        if self.candidate is not None:
            took_over = self._advance()
        text = self.verdict.poll()
        if text:
            print(text, flush=True)
        return took_over

    def retune(self, cfg):
        """The sliders' values as the file's constants (only those the file defines, only where they differ
        from what it writes); a change loads the file again with them. While a save waits to load, the file's
        own constants come next (the window takes them for its sliders then)."""
        if self._save_waits():
            return
        out = {}
        for name in SLIDERS:
            if self.written.get(name) is None:
                continue
            written, value = self.written[name], getattr(cfg, name)
            if name == "g":  # a vector as a vector; a number keeps the sign the file writes it with
                value = list(value) if isinstance(written, list) else math.copysign(np.linalg.norm(value), written)
            if not np.allclose(np.asarray(value, float), np.asarray(written, float), rtol=1e-6, atol=1e-12):
                out[name] = value
        self.overrides = out

    def take_written(self):
        """The file's constants as written, once after each load that read them (None otherwise)."""
        fresh, self.new_written = self.new_written, False
        return self.written if fresh else None

    def _save_waits(self):
        """A save seen and not yet loaded (nor failed): its constants as written come next."""
        if self.loaded is None or self.seen is None or self.seen == self.loaded[0]:
            return False
        return self.failed_at is None or self.failed_at[0] != self.seen

    def _mtime(self):
        try:
            return os.stat(self.path).st_mtime_ns
        except OSError:
            return None

    def _wanted(self):
        """What the active child should be running (the file as saved, with the sliders' constants), if that is
        not what it runs and has not just failed."""
        if self.seen is None:
            return None  # the file is gone for now (an editor's save in two steps): keep the last good one
        want = (self.seen, tuple(sorted((k, str(v)) for k, v in self.overrides.items())))
        return want if want != self.loaded and want != self.failed_at else None

    def _begin(self):
        want = self._wanted()
        if want is None:
            self.line = f"cannot read {self.name}"
            return
        child = self.launcher.take_spare()
        try:
            child.load(self.path, self.overrides)
        except OSError as exc:  # the file went between its time stamp and the copy
            self.launcher.retire(child)
            self.failed_at, self.line = want, f"cannot read {self.name}: {exc.strerror}"
            return
        reason = "open" if self.loaded is None else "constants" if want[0] == self.loaded[0] else "save"
        self.candidate = Load(child, want, time.perf_counter(), reason)
        self.line = f"loading {self.name} ..."

    def _advance(self, wait=0.0):
        """Move the load on by the messages that came: loaded, then its smoke frame of the current state."""
        load = self.candidate
        while True:
            msg = load.child.get(wait)
            if msg is None:
                if time.perf_counter() - load.began > LOAD_S:
                    return self._fail(f"did not load within {LOAD_S:g} s")
                return False
            kind, body = msg
            if kind == b"R":
                continue
            if kind == DIED:
                return self._fail(f"its process ended: {load.child.output()}")
            if kind == b"E":
                return self._fail(f"update() raised {json.loads(body)['error']}")
            if kind == b"J":
                load.info = json.loads(body)
                if not load.info["ok"]:
                    return self._fail(f"does not load: {load.info['error']}")
                if self.scene_ref is None:
                    return self._swap()
                x, v, pin = self.scene_ref.state_out()
                load.shape = x.shape
                load.child.frame(x, v, pin)
            elif kind == b"K":
                _, x1, v1 = result_of(body, *load.shape)
                if not (np.isfinite(x1).all() and np.isfinite(v1).all()):
                    return self._fail("update() gives NaN or inf from the current state")
                return self._swap()

    def _fail(self, why):
        load, self.candidate = self.candidate, None
        self.launcher.retire(load.child)
        self.failed_at = load.want
        self.error = f"{self.name} {why}"
        self.line = f"kept the last good file: {self.error}"
        s = time.perf_counter() - load.began
        self.reloads.append({"reason": load.reason, "ok": False, "s": s, "error": why[:200]})
        if load.reason != "open":  # a first load that fails is open()'s one line
            self.say(f"{self.error} — the last good version keeps running")
            self.launcher.start_spare()
        return False

    def _swap(self):
        load, self.candidate = self.candidate, None
        old, self.info = self.link.child, load.info
        self.link.take(load.child)  # warm (its smoke frame compiled), with no state yet
        self.loaded, self.error = load.want, None
        if not load.want[1]:  # loaded without the sliders' values: its constants as written
            self.written, self.new_written = dict(load.info.get("constants") or {}), True
        if old is not None:
            self.launcher.retire(old)
        if load.reason == "open":  # open() starts the spare; the verdict is the caller's (the window, not render)
            self.line = f"loaded {self.name}"
            return True
        took = time.perf_counter() - load.began
        record = {"reason": load.reason, "ok": True, "s": took}
        if load.reason == "save":
            record["from_save_s"] = time.time() - load.want[0] / 1e9  # the save's time stamp to the new file running
        self.reloads.append(record)
        self.line = f"{'reloaded' if load.reason == 'save' else 'constants set in'} {self.name} ({took:.1f} s)"
        self.say(self.line)
        self.launcher.start_spare()
        if load.reason == "save" and self.verdicts:
            self.verdict.start()
        return True

    # ---- read-outs -----------------------------------------------------------------------------------
    def stats(self):
        def ms(values):
            return 1000 * float(np.median(values)) if values else None

        return {
            "sandbox": "bwrap" if self.sandboxed else "none",
            "open_s": getattr(self, "open_s", None),
            "exchange_ms": ms(self.link.times["exchange"][5:]),  # the window's time a frame (LiveScene.advance)
            "round_trip_ms": ms(self.link.times["round_trip"][5:]),  # asked to answered (the window draws meanwhile)
            "update_ms": ms(self.link.times["update"][5:]),  # update() itself, in the child
            "frames": len(self.link.times["update"]),
            "reloads": self.reloads,
            "verdict": self.verdict.status,
        }


def configure(cfg, pos):
    """The task's config, starting from the student's own `position` where a polyline task has one."""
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
