"""The window's end of a student's file running live: Child, one sandboxed process (exercises/checker/serve.py,
under the checker's sandbox) that loads the file and runs one update() per frame, and Link, the frame exchange
with the active one. app/live/student.py decides when to start, load, swap and stop children; app/live/scene.py is the
scene whose frames they make."""

import json
import os
import queue
import select
import shutil
import struct
import subprocess
import tempfile
import threading
import time

import numpy as np

from exercises.checker import sandbox
from sim.setup.settings import ConfigError

HEAD = struct.Struct("<cI")  # serve.py's framing: a type byte, a payload length
CHECKER = os.path.dirname(os.path.abspath(sandbox.__file__))
SCRIPTS = (os.path.join(CHECKER, "serve.py"), os.path.join(CHECKER, "runner.py"), sandbox.FRONTEND)
DIED = b"X"  # the reader's mark: the child's end of the pipe closed
FRAME_S = 3.0  # a frame's update() that has not answered by then is stuck: its child is killed
LOAD_S = 60.0  # a load: Taichi's start, the import, the first frame's compile (a cold cache)
WAIT_S = 0.02  # how long a window's frame waits for its answer before it draws the last state


class Child:
    """serve.py in a temporary folder of its own, started at once (Taichi starts while nothing waits for it).
    Its messages are read where they are awaited (get): on POSIX from the non-blocking pipe with select, on
    Windows from a queue that a reader thread fills; the window never blocks on the pipe longer than it asks."""

    def __init__(self, memory_mb=2048):
        self.work = os.path.realpath(tempfile.mkdtemp(prefix="biyon-live-"))
        for script in SCRIPTS:
            shutil.copy(script, self.work)
        self.token = sandbox.new_token()
        self.log = os.path.join(self.work, "output.txt")
        with open(self.log, "ab") as log:  # bwrap's own complaints land here too
            pipes = {"stdin": subprocess.PIPE, "stdout": subprocess.PIPE, "stderr": log}
            self.proc = sandbox.spawn(self.work, self.token, ["serve.py"], memory_mb, **pipes)
        self.messages = queue.Queue()
        self._buffer, self._ended = b"", False
        if sandbox.POSIX:  # the pipe read where the answer is awaited: no thread to wake in between
            os.set_blocking(self.proc.stdout.fileno(), False)
        else:  # Windows cannot select() a pipe: a thread reads it
            threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        pipe = self.proc.stdout
        try:
            while True:
                head = pipe.read(HEAD.size)
                if len(head) < HEAD.size:
                    break
                kind, size = HEAD.unpack(head)
                body = pipe.read(size)
                if len(body) < size:
                    break
                self.messages.put((kind, body))
        except (OSError, ValueError):
            pass
        self.messages.put((DIED, b""))

    def _drain(self, timeout):
        """POSIX: read what the pipe holds (waiting up to `timeout` s for something), queue whole messages."""
        fd = self.proc.stdout.fileno()
        end = time.perf_counter() + timeout
        while self.messages.empty() and not self._ended:
            left = end - time.perf_counter()
            if not select.select([fd], [], [], max(left, 0.0))[0]:
                return
            try:
                chunk = os.read(fd, 1 << 20)
            except BlockingIOError:
                continue
            except OSError:
                chunk = b""
            if not chunk:
                self._ended = True
                self.messages.put((DIED, b""))
                return
            self._buffer += chunk
            while len(self._buffer) >= HEAD.size:
                kind, size = HEAD.unpack_from(self._buffer)
                if len(self._buffer) < HEAD.size + size:
                    break
                self.messages.put((kind, self._buffer[HEAD.size : HEAD.size + size]))
                self._buffer = self._buffer[HEAD.size + size :]

    def send(self, kind, payload=b""):
        try:
            self.proc.stdin.write(HEAD.pack(kind, len(payload)) + payload)
            self.proc.stdin.flush()
        except (OSError, ValueError):
            pass  # it is gone: the reader says so

    def load(self, path, overrides):
        """Ask it to load the file at `path` (copied now: the file as saved) with these constants replaced."""
        shutil.copy(path, os.path.join(self.work, "submission.py"))
        self.send(b"J", json.dumps({"overrides": overrides}).encode())

    def frame(self, x, v, fixed):
        n, dim = x.shape
        parts = (
            np.ascontiguousarray(x, np.float64),
            np.ascontiguousarray(v, np.float64),
            np.ascontiguousarray(fixed, np.int32),
        )
        self.send(b"F", struct.pack("<ii", n, dim) + b"".join(p.tobytes() for p in parts))

    def next_frame(self):
        """One frame more from the state it holds (its last answer, unchanged since)."""
        self.send(b"N")

    def get(self, timeout=0.0):
        """The next message (kind, body), or None if none came within `timeout` s."""
        if sandbox.POSIX:
            self._drain(timeout)
            timeout = 0
        try:
            return self.messages.get(timeout=timeout) if timeout > 0 else self.messages.get_nowait()
        except queue.Empty:
            return None

    def output(self, chars=300):
        """The end of what the file printed (and Taichi, and bwrap), for an error's line."""
        try:
            with open(self.log, "rb") as fh:
                text = fh.read()[-4096:].decode("utf-8", "replace")
        except OSError:
            return ""
        lines = [line for line in text.splitlines() if line.strip() and not line.startswith("[Taichi]")]
        return " / ".join(lines[-3:])[-chars:]

    def close(self):
        """Stop it and everything it started; remove its folder."""
        self.send(b"Q")
        try:
            self.proc.stdin.close()
        except OSError:
            pass
        try:
            self.proc.wait(timeout=0.2)
        except subprocess.TimeoutExpired:
            pass
        sandbox.stop(self.proc, self.token)
        shutil.rmtree(self.work, ignore_errors=True)


def result_of(body, n, dim):
    """A K message's (seconds, x, v)."""
    (took,) = struct.unpack_from("<d", body)
    x = np.frombuffer(body, np.float64, n * dim, 8).reshape(n, dim)
    v = np.frombuffer(body, np.float64, n * dim, 8 + 8 * n * dim).reshape(n, dim)
    return took, x, v


class FileProblem(ConfigError):
    """The student's file stopped the scene: the message is the banner's (and render's) whole line."""


class Link:
    """The frame exchange with the active child: a question (the whole state, or "one frame more" of the state
    it holds) and its answer, at most one in flight; a child that does not answer in time is stopped."""

    def __init__(self, child, stopped):
        self.child, self.stopped = child, stopped  # stopped(child, why): the owner's clean-up and message
        self.times = {"exchange": [], "round_trip": [], "update": []}  # s, a frame each
        self.take(child, warm=False)

    def take(self, child, warm=True):
        """Exchange with this child from now on (a new one holds no state; the old one's answers are gone)."""
        self.child, self.warm = child, warm  # warm: its kernels are compiled (it has run a frame)
        self.pending, self.waited, self.stale, self.holds = None, False, 0, False

    def in_flight(self):
        return self.pending is not None

    def _running(self):
        if self.child is None:
            raise FileProblem(f"your file is not running: {self.why or 'it stopped'}")

    why = None  # why the last child stopped

    def send(self, x, v, fixed):
        """Ask for one update() of this state."""
        self._running()
        self.child.frame(x, v, fixed)
        self.pending, self.waited, self.shape, self.holds = time.perf_counter(), False, x.shape, True

    def send_next(self):
        """Ask for one update() more of the state the child holds (its last answer), if the scene is still that
        (no reset, carry, restore, mouse or new child since). False when it must be sent whole."""
        if self.child is None or not self.holds:
            return False
        self.child.next_frame()
        self.pending, self.waited = time.perf_counter(), False
        return True

    def forget(self):
        """The scene's state was replaced (reset, a carry): the answer to a frame in flight is not for it."""
        self.holds = False
        if self.pending is not None:
            self.stale, self.pending = self.stale + 1, None

    def answer(self, block):
        """x and v after the update() asked for, or None while it has not come (block: wait for it, up to the
        timeout). Raises FileProblem when the file raised, stopped or did not answer in time."""
        self._running()
        limit = FRAME_S if self.warm else LOAD_S
        while True:
            left = self.pending + limit - time.perf_counter()
            msg = self.child.get(left if block else 0.0 if self.waited else min(WAIT_S, left))
            if msg is not None and self.stale and msg[0] in (b"K", b"E"):
                self.stale -= 1  # the answer to a state that is gone
                continue
            break
        self.waited = True
        if msg is None:
            if time.perf_counter() - self.pending < limit:
                return None
            why = self._stop(f"update() did not return within {limit:g} s")
            raise FileProblem(f"{why}: its process was stopped")
        kind, body = msg
        sent, self.pending = self.pending, None
        if kind == b"K":
            took, x1, v1 = result_of(body, *self.shape)
            self.times["round_trip"].append(time.perf_counter() - sent)
            self.times["update"].append(took)
            self.warm = True
            return x1, v1
        self.holds = False  # after a raise, the child's fields hold a half-done frame
        if kind == b"E":
            raise FileProblem(f"update() raised {json.loads(body)['error']}")
        out = self.child.output()
        why = self._stop("its process ended" + (f": {out}" if out else ""))
        raise FileProblem(f"your file's {why}")

    def _stop(self, why):
        child, self.child, self.pending, self.why = self.child, None, None, why
        self.stopped(child, why)
        return why
