"""Running a submission safely: a child process in a temporary folder with a clean environment, a wall-clock
timeout (a stuck Taichi kernel cannot be interrupted, only killed), a memory limit and captured output."""

import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

import numpy as np

RUNNER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "runner.py")
OUTPUT_CHARS = 500


@dataclass
class Probe:
    """A state the parent chooses and how many frames of the submission's update() to run from it."""

    name: str
    x0: np.ndarray
    v0: np.ndarray
    fixed: np.ndarray
    frames: int


@dataclass
class Run:
    """What came back: the module's facts, each probe's trajectory or error, and how the child ended."""

    module: dict = field(default_factory=dict)
    results: dict = field(default_factory=dict)  # probe name -> (x (F+1,P,D), v) or None
    errors: dict = field(default_factory=dict)  # probe name -> message
    output: str = ""
    problem: str | None = None  # timed out, killed, exited early: why the child did not finish
    seconds: float = 0.0


def _limits(memory_mb):
    def apply():
        os.setsid()  # its own process group: a timeout kills everything it started
        limit = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    return apply


def run(path, probes, timeout=15.0, memory_mb=4096):
    """Run the submission at `path` on `probes` in a child process; never raises for the submission's faults."""
    work = tempfile.mkdtemp(prefix="biyon-check-")
    out = Run()
    start = time.perf_counter()
    try:
        shutil.copy(path, os.path.join(work, "submission.py"))
        shutil.copy(RUNNER, os.path.join(work, "runner.py"))
        arrays = {}
        for n, p in enumerate(probes):
            arrays.update({f"x{n}": p.x0, f"v{n}": p.v0, f"fixed{n}": p.fixed})
        np.savez(os.path.join(work, "probes.npz"), **arrays)
        job = {"module": os.path.join(work, "submission.py"), "probes": [{"frames": p.frames} for p in probes]}
        with open(os.path.join(work, "job.json"), "w") as fh:
            json.dump(job, fh)
        env = {
            "PATH": "/usr/bin:/bin",
            "HOME": work,
            "TMPDIR": work,
            "LANG": "C.UTF-8",
            "ENABLE_TAICHI_HEADER_PRINT": "0",
            "TI_OFFLINE_CACHE_FILE_PATH": os.path.join(work, "ticache"),
        }
        log_path = os.path.join(work, "output.txt")
        with open(log_path, "wb") as log:
            proc = subprocess.Popen(
                [sys.executable, "-I", "runner.py", "job.json"],
                cwd=work,
                env=env,
                stdin=subprocess.DEVNULL,
                stdout=log,
                stderr=subprocess.STDOUT,
                preexec_fn=_limits(memory_mb),
            )
            try:
                code = proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
                code = None
                out.problem = f"timed out after {timeout:g} s (an endless loop, or a kernel that never ends?)"
        with open(log_path, "rb") as fh:
            text = fh.read(64 * 1024).decode("utf-8", "replace")
        text = "\n".join(line for line in text.splitlines() if not line.startswith("[Taichi]"))
        out.output = text[:OUTPUT_CHARS] + ("…" if len(text) > OUTPUT_CHARS else "")
        out.module = _read_json(os.path.join(work, "module.json")) or {}
        for n, p in enumerate(probes):
            status = _read_json(os.path.join(work, f"status{n}.json"))
            if status is None:
                continue
            if not status.get("ok"):
                out.errors[p.name] = f"{status.get('error', 'failed')} (frame {status.get('frame', '?')})"
            out.results[p.name] = _read_arrays(os.path.join(work, f"result{n}.npz"), p)
        if out.problem is None and code != 0:
            if code is not None and code < 0:
                sig = signal.Signals(-code).name
                out.problem = f"the check process was killed by {sig} (out of memory, or a crash in a kernel?)"
            else:
                out.problem = f"the file exited with code {code} before the checks finished (sys.exit or os._exit?)"
        elif out.problem is None and len(out.results) < len(probes) and "error" not in out.module:
            if out.module.get("has_update"):
                out.problem = "the file stopped the checks early (sys.exit or os._exit?)"
    finally:
        shutil.rmtree(work, ignore_errors=True)
        out.seconds = time.perf_counter() - start
    return out


def _read_json(path):
    try:
        with open(path) as fh:
            data = json.load(fh)
        return data if isinstance(data, dict) else None
    except (OSError, ValueError):
        return None


def _read_arrays(path, probe):
    """The trajectory, only if it has the shape the probe asked for and is made of numbers."""
    try:
        with np.load(path, allow_pickle=False) as d:
            x, v = np.asarray(d["x"], float), np.asarray(d["v"], float)
    except Exception:
        return None
    want = probe.x0.shape
    if x.ndim != 3 or x.shape[1:] != want or v.shape != x.shape:
        return None
    return x, v
