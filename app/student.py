"""A student's file in the app (demo --solution, render --solution), run live in a sandboxed child (app/live.py):
the app owns the fields, the window and the mouse; the file owns only the physics of its task, through
update(position, velocity, fixed), which the child runs once per frame on the state the window sends.

Saving the file reloads it: a new child loads and compiles the saved file and runs one frame of the current state
as a smoke test while the old one goes on driving the scene; only a file that loads, answers in time and gives
finite numbers replaces it. The sliders k, c, m, |g|, dt and the gravity and damper switches replace the
file's constants of those names the same way (a recompile in a new child); substeps do not apply to a file.
After each load of the file the checker runs in the background, and the panel shows its items."""

import os
import queue
import sys
import threading
import time

import numpy as np
import taichi as ti

from sim import plan as plans
from sim import runtime
from sim.scene import Scene
from sim.settings import ConfigError

from .live import DIED, Child, Verdict, result_of

FRAME_S = 3.0  # a frame's update() that has not answered by then is stuck: its child is killed
LOAD_S = 60.0  # a load: Taichi's start, the import, the first frame's compile (a cold cache)
WAIT_S = 0.02  # how long a window's frame waits for its answer before it draws the last state
WATCH_S = 0.25  # how often the file's modification time is read
SLIDERS = ("k", "c", "m", "g", "dt")  # the constants the panel's sliders and switches replace in the file


class FileProblem(ConfigError):
    """The student's file stopped the scene: the message is the banner's (and render's) whole line."""


class Student:
    """A file being run live: its child, the next one loading, a spare one starting, and the checker's verdict."""

    def __init__(self, path, task, lang="en", say=None):
        self.path, self.task, self.lang = os.path.abspath(path), str(task), lang
        self.name = os.path.basename(path)
        self.say = say or (lambda text: print(f"biyon: {text}", file=sys.stderr, flush=True))
        from exercises.checker.sandbox import sandbox_kind

        self.sandboxed = sandbox_kind() == "bwrap"
        self.active, self.info = None, {}
        self.candidate = None  # (child, stage, what it loads, when it began)
        self.spare = None  # a child with Taichi starting, for the next load
        self.overrides, self.first_cfg, self.scene_ref = {}, None, None
        self.seen, self._watched = self._mtime(), 0.0
        self.loaded = (self.seen, ())  # the file and the constants that the active child runs
        self.pending, self.waited, self.failed_at = None, False, None
        self.stale = 0  # answers still to come for states that were replaced meanwhile (reset, carry)
        self.holds = False  # the active child holds the scene's state as it is (its last answer, untouched)
        self.warm = False  # the active child has run a frame (its kernels are compiled)
        self.line, self.error = "", None  # the panel's load line, and the last failed load's message
        self.exchange_s, self.round_trip_s, self.update_s, self.reloads = [], [], [], []
        self.verdict = Verdict(self.task, self.path, lang)
        self._lock, self._jobs, self.closed = threading.Lock(), queue.Queue(), False
        self._worker = threading.Thread(target=self._serve, daemon=True)
        self._worker.start()

    # ---- opening -------------------------------------------------------------------------------------
    @classmethod
    def open(cls, path, task, arch="auto", precision="f32", lang="en"):
        """Start Taichi here (the scene's fields), the file's child, and load it (blocking); one-line ConfigError
        if it cannot."""
        if not os.path.isfile(path):
            raise ConfigError(f"--solution: {path!r} does not exist")
        runtime.init(arch, precision)
        student = cls(path, task, lang)
        if not student.sandboxed:
            student.say("no sandbox here (bubblewrap does not run): the file runs as a plain child process")
        began = time.perf_counter()
        child = Child()
        child.load(student.path, {})
        deadline = began + LOAD_S
        while True:
            msg = child.get(max(deadline - time.perf_counter(), 0.01))
            if msg is None or msg[0] == DIED:
                why = f"did not load within {LOAD_S:g} s" if msg is None else f"ended: {child.output()}"
                child.close()
                student.close()
                raise ConfigError(f"--solution: {path} {why}")
            kind, body = msg
            if kind == b"J":
                import json

                info = json.loads(body)
                if not info["ok"]:
                    child.close()
                    student.close()
                    raise ConfigError(f"--solution: {path} does not load: {info['error']}")
                student.active, student.info = child, info
                break
        student.line = f"loaded {student.name}"
        student.open_s = time.perf_counter() - began  # a load without a spare: Python and Taichi start too
        student._start_spare()
        return student

    def start_verdict(self):
        self.verdict.start()

    def configure(self, cfg):
        return configure(cfg, self.info.get("position"))

    def scene(self, cfg):
        self.first_cfg = self.first_cfg or cfg
        sc = LiveScene(cfg, self)
        self.scene_ref = sc
        return sc

    def close(self):
        self.closed = True
        self.verdict.stop()
        for child in (self.active, self.spare, self.candidate and self.candidate[0]):
            if child is not None:
                child.close()
        self.active = self.spare = self.candidate = None
        self._jobs.put(None)
        self._worker.join()

    def _later(self, work):
        """Start and stop children off the window's thread (a start forks a process, a stop waits for one), on
        one thread that lives as long as this: bwrap --die-with-parent kills its sandbox when the *thread* that
        started it ends (PR_SET_PDEATHSIG), so a child started from a passing thread would die with it."""
        self._jobs.put(work)

    def _serve(self):
        while (work := self._jobs.get()) is not None:
            work()

    def _retire(self, child):
        self._later(child.close)

    def _start_spare(self):
        def start():
            child = Child()
            with self._lock:
                if self.spare is None and not self.closed:
                    self.spare, child = child, None
            if child is not None:
                child.close()

        self._later(start)

    def _take_spare(self):
        with self._lock:
            child, self.spare = self.spare, None
        return child or Child()

    # ---- a frame -------------------------------------------------------------------------------------
    def in_flight(self):
        return self.pending is not None

    def send(self, x, v, fixed):
        """Ask the child for one update() of this state (its answer: answer())."""
        if self.active is None:
            raise FileProblem(f"your file is not running: {self.error or 'it stopped'}")
        self.active.frame(x, v, fixed)
        self.pending, self.waited, self.shape, self.holds = time.perf_counter(), False, x.shape, True

    def send_next(self):
        """Ask for one update() more of the state the child holds: its last answer, if the scene is still that
        (holds: no reset, carry, restore, mouse or new child since). False when it must be sent whole."""
        if self.active is None or not self.holds:
            return False
        self.active.next_frame()
        self.pending, self.waited = time.perf_counter(), False
        return True

    def answer(self, block):
        """x and v after the update() asked for, or None while it has not come (block: wait for it, up to the
        timeout). Raises FileProblem when the file raised, stopped or did not answer in time."""
        if self.active is None:
            raise FileProblem(f"your file is not running: {self.error or 'it stopped'}")
        limit = FRAME_S if self.warm else LOAD_S
        while True:
            left = self.pending + limit - time.perf_counter()
            msg = self.active.get(left if block else 0.0 if self.waited else min(WAIT_S, left))
            if msg is not None and self.stale and msg[0] in (b"K", b"E"):
                self.stale -= 1  # the answer to a state that is gone
                continue
            break
        self.waited = True
        if msg is None:
            if time.perf_counter() - self.pending < limit:
                return None
            self._retire(self.active)
            self.active, self.pending, self.error = None, None, f"update() did not return within {limit:g} s"
            self.say(f"{self.name}: {self.error}")
            raise FileProblem(f"{self.error}: its process was stopped")
        kind, body = msg
        sent, self.pending = self.pending, None
        if kind == b"K":
            took, x1, v1 = result_of(body, *self.shape)
            self.round_trip_s.append(time.perf_counter() - sent)
            self.update_s.append(took)
            self.warm = True
            return x1, v1
        self.holds = False  # after a raise, the child's fields hold a half-done frame
        if kind == b"E":
            import json

            raise FileProblem(f"update() raised {json.loads(body)['error']}")
        out = self.active.output()
        self._retire(self.active)
        self.active, self.error = None, f"its process ended{': ' + out if out else ''}"
        self.say(f"{self.name}: {self.error}")
        raise FileProblem(f"your file's {self.error}")

    def forget(self):
        """The scene's state was replaced (reset, a carry): the answer to a frame in flight is not for it."""
        self.holds = False
        if self.pending is not None:
            self.stale, self.pending = self.stale + 1, None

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
        from the task's start); a change loads the file again with them."""
        first, consts = self.first_cfg or cfg, self.info.get("constants", {})
        out = {}
        for name in SLIDERS:
            if name not in consts or getattr(cfg, name) == getattr(first, name):
                continue
            value = getattr(cfg, name)
            if name == "g":
                written = consts["g"]
                value = list(value) if isinstance(written, list) else float(np.linalg.norm(value))
            out[name] = value
        self.overrides = out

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
        child = self._take_spare()
        try:
            child.load(self.path, self.overrides)
        except OSError as exc:  # the file went between its time stamp and the copy
            self._retire(child)
            self.failed_at, self.line = want, f"cannot read {self.name}: {exc.strerror}"
            return
        reason = "constants" if want[0] == self.loaded[0] else "save"
        self.candidate = [child, "loading", want, time.perf_counter(), reason]
        self.line = f"loading {self.name} ..."

    def _advance(self):
        import json

        child, stage, want, began, reason = self.candidate
        while True:
            msg = child.get(0.0)
            if msg is None:
                limit = LOAD_S
                if time.perf_counter() - began > limit:
                    return self._fail(f"did not load within {limit:g} s")
                return False
            kind, body = msg
            if kind == b"R":
                continue
            if kind == DIED:
                return self._fail(f"its process ended: {child.output()}")
            if kind == b"E":
                return self._fail(f"update() raised {json.loads(body)['error']}")
            if kind == b"J":
                info = json.loads(body)
                if not info["ok"]:
                    return self._fail(f"does not load: {info['error']}")
                self.candidate[1], self.candidate_info = "smoke", info
                sc = self.scene_ref
                if sc is None:
                    return self._swap()
                self._smoke = sc.x.to_numpy().astype(np.float64), sc.v.to_numpy().astype(np.float64)
                child.frame(*self._smoke, sc.pin.to_numpy())
            elif kind == b"K":
                _, x1, v1 = result_of(body, *self._smoke[0].shape)
                if not (np.isfinite(x1).all() and np.isfinite(v1).all()):
                    return self._fail("update() gives NaN or inf from the current state")
                return self._swap()

    def _fail(self, why):
        child, _, want, began, reason = self.candidate
        self._retire(child)
        self.candidate, self.failed_at = None, want
        self.error = f"{self.name} {why}"
        self.line = f"kept the last good file: {self.error}"
        self.reloads.append({"reason": reason, "ok": False, "s": time.perf_counter() - began, "error": why[:200]})
        self.say(f"{self.error} — the last good version keeps running")
        self._start_spare()
        return False

    def _swap(self):
        child, _, want, began, reason = self.candidate
        old, self.active, self.info = self.active, child, self.candidate_info
        self.candidate, self.loaded, self.pending, self.warm, self.error = None, want, None, True, None
        self.stale, self.holds = 0, False  # the old child's answers die with it; the new one has no state
        if old is not None:
            self._retire(old)
        wall = time.time()
        took = time.perf_counter() - began
        record = {"reason": reason, "ok": True, "s": took}
        if reason == "save" and want[0] is not None:
            record["from_save_s"] = wall - want[0] / 1e9  # the save's time stamp to the new file running
        self.reloads.append(record)
        self.line = f"{'reloaded' if reason == 'save' else 'constants set in'} {self.name} ({took:.1f} s)"
        self.say(self.line)
        self._start_spare()
        if reason == "save":
            self.verdict.start()
        return True

    # ---- read-outs -----------------------------------------------------------------------------------
    def stats(self):
        def ms(values):
            return 1000 * float(np.median(values)) if values else None

        return {
            "sandbox": "bwrap" if self.sandboxed else "none",
            "open_s": getattr(self, "open_s", None),
            "exchange_ms": ms(self.exchange_s[5:]),  # the window's time a frame on the exchange (LiveScene.advance)
            "round_trip_ms": ms(self.round_trip_s[5:]),  # a question to its answer (the window draws meanwhile)
            "update_ms": ms(self.update_s[5:]),  # update() itself, in the child
            "frames": len(self.update_s),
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


class LiveScene(Scene):
    """A scene whose frames are the student's update() in its child; energy, health and drawing are the app's.

    In the window, the next frame is asked for as soon as this one is in, so the child works while the window
    draws; what the mouse did meanwhile (a knot placed, pinned or freed) wins over the answer for those knots.
    blocking (render): each frame is asked for and waited for in turn."""

    def __init__(self, cfg, student, blocking=False):
        self.student, self.blocking, self._touched = student, blocking, set()
        super().__init__(cfg, plans.Plan(plans.KNOTS, plans.SERIAL, plans.small(cfg.knots), "the student's update()"))

    def retune(self, cfg, replan=True):
        super().retune(cfg, replan)
        self.student.retune(cfg)

    # the state replaced whole: an answer on its way is for a state that is gone
    def reset(self):
        self.student.forget()
        super().reset()

    def set_state(self, x, v):
        self.student.forget()
        super().set_state(x, v)

    def restore(self):
        self.student.forget()
        super().restore()

    # one knot changed by the mouse: it keeps the change when the answer comes
    def place(self, i, p):
        super().place(i, p)
        self._touched.add(i)

    def set_pin(self, i, value):
        super().set_pin(i, value)
        self._touched.add(i)

    def _ask(self):
        if not self._touched and self.student.send_next():
            return  # the child goes on from its own copy: nothing to send
        n, dim = self.n, self.cfg.dim
        x, v, pin = np.empty((n, dim)), np.empty((n, dim)), np.empty(n, np.int32)
        self._export(x, v, pin)
        self._touched.clear()
        self.student.send(x, v, pin)

    def advance(self, frames=1):
        start = time.perf_counter()
        for _ in range(frames):
            if not self.student.in_flight():
                self._ask()
            out = self.student.answer(self.blocking)
            if out is None:
                break  # the answer is late: the window draws the last state
            x, v = out
            if self._touched:  # the mouse's knots as they are now
                keep = sorted(self._touched)
                x, v = x.copy(), v.copy()
                x[keep] = self.x.to_numpy()[keep]
                v[keep] = self.v.to_numpy()[keep]
            self._import(x, v)
            self.frame += 1
            self.time += self.dt
            if not self.blocking:
                self._ask()  # the next frame, worked out while the window draws this one
        self.student.exchange_s.append(time.perf_counter() - start)

    # the state out and in, in one launch each (to_numpy and from_numpy cost one per field)
    @ti.kernel
    def _export(self, xa: ti.types.ndarray(), va: ti.types.ndarray(), pa: ti.types.ndarray()):
        ti.loop_config(serialize=True)  # a few hundred knots: waking the thread pool costs more than the copy
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                xa[i, d] = ti.cast(self.x[i][d], ti.f64)
                va[i, d] = ti.cast(self.v[i][d], ti.f64)
            pa[i] = self.pin[i]

    @ti.kernel
    def _import(self, xa: ti.types.ndarray(), va: ti.types.ndarray()):
        ti.loop_config(serialize=True)
        for i in range(self.n):
            for d in ti.static(range(self.cfg.dim)):
                self.x[i][d] = ti.cast(xa[i, d], self.x.dtype)
                self.v[i][d] = ti.cast(va[i, d], self.v.dtype)
