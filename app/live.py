"""The window's end of a student's file running live: one sandboxed child (exercises/checker/serve.py, under the
checker's sandbox) that loads the file and runs one update() per frame, and the checker run in the background.
app/student.py decides when to start, load, swap and stop them; this file only talks to them."""

import json
import os
import queue
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

from exercises.checker import sandbox

HEAD = struct.Struct("<cI")  # serve.py's framing: a type byte, a payload length
CHECKER = os.path.dirname(os.path.abspath(sandbox.__file__))
SCRIPTS = (os.path.join(CHECKER, "serve.py"), os.path.join(CHECKER, "runner.py"), sandbox.FRONTEND)
DIED = b"X"  # the reader's mark: the child's end of the pipe closed


class Child:
    """serve.py in a temporary folder of its own, started at once (Taichi starts while nothing waits for it);
    messages arrive on a queue that a reader thread fills, so the window never blocks on the pipe."""

    def __init__(self, memory_mb=2048):
        self.work = os.path.realpath(tempfile.mkdtemp(prefix="biyon-live-"))
        for script in SCRIPTS:
            shutil.copy(script, self.work)
        self.token = sandbox.new_token()
        self.log = os.path.join(self.work, "output.txt")
        with open(self.log, "ab") as log:  # bwrap's own complaints land here too
            pipes = {"stdin": subprocess.PIPE, "stdout": subprocess.PIPE, "stderr": log}
            self.proc = sandbox.spawn(self.work, self.token, ["serve.py"], memory_mb, **pipes)
        self.started = time.perf_counter()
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


class Verdict:
    """`biyon check` on the file, in a background process of low priority (app/verdict.py): the checker's own
    sandbox runs the file; the window reads the English items when it is done, the terminal gets the full text."""

    def __init__(self, task, path, lang):
        self.task, self.path, self.lang = task, path, lang
        self.proc, self.out, self.items, self.status, self.summary = None, None, [], "not run", None

    def start(self):
        self.stop()
        fd, self.out = tempfile.mkstemp(prefix="biyon-verdict-", suffix=".json")
        os.close(fd)
        os.unlink(self.out)  # verdict.py writes it whole, at the end
        argv = [sys.executable, "-m", "app.verdict", str(self.task), self.path, self.out, self.lang]
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
        env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
        nice = {"preexec_fn": lambda: os.nice(10)} if os.name == "posix" else {}
        self.proc = subprocess.Popen(
            argv, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, **nice
        )
        self.status, self.started = "running", time.perf_counter()

    def poll(self):
        """The terminal's text once the run has ended (None before, and after)."""
        if self.proc is None or self.proc.poll() is None:
            return None
        err = self.proc.stderr.read().decode("utf-8", "replace").strip()
        self.proc.stderr.close()
        self.proc = None
        try:
            with open(self.out, encoding="utf-8") as fh:
                data = json.load(fh)
            os.unlink(self.out)
        except (OSError, ValueError):
            self.status, self.items = "error", [dict(status="error", name="the checker", message=err[-200:] or "?")]
            return f"the checker did not finish: {err[-300:]}"
        self.items, self.status, self.summary = data["english"], data["status"], data["summary"]
        self.seconds = time.perf_counter() - self.started
        return "\n".join(data["lines"])

    def stop(self):
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()  # verdict.py ends its check's sandboxed child, then itself
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        if self.proc is not None:
            self.proc.stderr.close()
        self.proc = None
        if self.out and os.path.exists(self.out):
            os.unlink(self.out)
