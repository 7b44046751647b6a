"""A check's job: the variants and probes that the child runs (runner.py, in the sandbox of sandbox.py), and
what comes back: each probe's trajectory or error, the module's facts, and how the child ended."""

import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass, field

import numpy as np

from .sandbox import FRONTEND, HERE, new_token, sandbox_kind, spawn, stop

RUNNER = os.path.join(HERE, "runner.py")
OUTPUT_CHARS = 500
# the default limit on a submission's run, wall clock (app/check.py's --timeout says the same): a correct file's
# every variant, each compiled afresh, must fit in it on a busy laptop; the parent's judging at the pause is not
# counted, since the child only waits then
TIMEOUT_S = 30.0


@dataclass
class Probe:
    """A state the parent chooses and how many frames of the submission's update() to run from it."""

    name: str
    x0: np.ndarray
    v0: np.ndarray
    fixed: np.ndarray
    frames: int


@dataclass
class Variant:
    """The file as written (no overrides) or with module constants replaced, and the probes run on it."""

    name: str
    overrides: dict
    probes: list


@dataclass
class Run:
    """What came back: the module's facts, each probe's trajectory or error, and how the child ended."""

    module: dict = field(default_factory=dict)
    results: dict = field(default_factory=dict)  # (variant, probe) -> (x (F+1,P,D), v) or None
    errors: dict = field(default_factory=dict)  # (variant, probe) -> message
    output: str = ""
    problem: tuple | None = None  # (message key, params): timed out, killed, exited early
    sandbox: str = "bwrap"  # or "none"
    variants: list = field(default_factory=list)  # the variants that ran (all, or those before a pause)


def _write_job(work, variants, pause_after=None, serve=False):
    arrays, job = {}, {"variants": [], "pause_after": pause_after, "serve": serve}
    for vi, var in enumerate(variants):
        for n, p in enumerate(var.probes):
            arrays.update({f"x{vi}_{n}": p.x0, f"v{vi}_{n}": p.v0, f"fixed{vi}_{n}": p.fixed})
        job["variants"].append(
            {"name": var.name, "overrides": var.overrides, "probes": [{"frames": p.frames} for p in var.probes]}
        )
    np.savez(os.path.join(work, "probes.npz"), **arrays)
    with open(os.path.join(work, "job.json"), "w") as fh:
        json.dump(job, fh)


def run(path, variants, timeout=TIMEOUT_S, memory_mb=4096, pause_after=None, go_on=None, serve=None):
    """Run the submission at `path` on each variant's probes in a child; never raises for the submission's faults.

    With `pause_after` = k and `go_on`: the child stops after the first k variants; go_on(Run of those) says
    whether it runs the rest (the same child: Taichi starts once). out.variants says which variants ran.
    With `serve`: once the variants are done, serve(Run of them, ask) runs while the child waits, and
    ask(overrides, [Probe]) runs more probes in that child (Ask.__call__). Only the child's own time counts
    towards `timeout`, as at the pause."""
    work = os.path.realpath(tempfile.mkdtemp(prefix="biyon-check-"))
    out = Run(sandbox=sandbox_kind())
    start = time.perf_counter()
    token = new_token()
    try:
        shutil.copy(path, os.path.join(work, "submission.py"))
        shutil.copy(RUNNER, os.path.join(work, "runner.py"))
        shutil.copy(FRONTEND, os.path.join(work, "frontend.py"))  # the runner's front-end speed-up
        pause = pause_after if go_on is not None and pause_after is not None and pause_after < len(variants) else None
        _write_job(work, variants, pause, serve is not None)
        log_path = os.path.join(work, "output.txt")
        piped = pause is not None or serve is not None
        with open(log_path, "wb") as log:
            proc = spawn(
                work, token, ["runner.py", "job.json"], memory_mb,
                stdin=subprocess.PIPE if piped else subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
            )  # fmt: skip
            ran, judged = variants, 0.0
            try:
                if pause is not None:
                    ran, judged = _pause(proc, work, variants, pause, go_on, log_path, start + timeout, serve is None)
                spoiled = False
                if serve is not None:
                    extra, spoiled = _serve(proc, work, ran, serve, log_path, start + timeout + judged)
                    judged += extra
                if spoiled:  # a candidate repair crashed or hung the child, after the file's own runs: no fault
                    stop(proc, token)
                    code = 0
                else:
                    code = proc.wait(timeout=max(start + timeout + judged - time.perf_counter(), 0.01))
            except subprocess.TimeoutExpired:
                code = None
                out.problem = ("problem.timeout", {"s": f"{timeout:g}"})
            finally:  # also on Ctrl-C or SIGTERM in the parent
                stop(proc, token)
        out.variants = list(ran)
        _collect(out, work, ran, code, log_path)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out


PAUSED = "paused.json"  # the child's mark that the first variants are done and it waits on stdin


def _wait_for(proc, mark, deadline):
    """True once the child has written `mark`; False if it ended first. Raises TimeoutExpired past the deadline."""
    while not os.path.exists(mark):
        if proc.poll() is not None:
            return os.path.exists(mark)
        if time.perf_counter() > deadline:
            raise subprocess.TimeoutExpired(proc.args, 0)
        time.sleep(0.003)
    return True


def _pause(proc, work, variants, k, go_on, log_path, deadline, close=True):
    """Wait for the child's pause mark (or its end), ask go_on about the first k variants, answer the child; (the
    variants that run, the seconds go_on took, while the child waited). Raises TimeoutExpired past the deadline."""
    if not _wait_for(proc, os.path.join(work, PAUSED), deadline):
        return variants, 0.0  # it ended before the pause (an error, an exit): _collect reads what there is
    judging = time.perf_counter()
    first = Run(sandbox=sandbox_kind())
    _collect(first, work, variants[:k], 0, log_path)
    more = bool(go_on(first))
    judged = time.perf_counter() - judging
    try:
        proc.stdin.write(b"go\n" if more else b"stop\n")
        proc.stdin.flush()
        if close:
            proc.stdin.close()
    except OSError:
        pass  # it is gone already: its exit code says how
    return (variants if more else variants[:k]), judged


CANDIDATE_S = 2.0  # s: a candidate repair's round at the most (an edit can make a loop endless)


class Ask:
    """ask(overrides, probes): more probes in the waiting child, on the file with `overrides` (a module loaded
    already is reused, so no compile). Returns [(x, v) or None] per probe, or None when the child did not answer
    (it died, or the time ran out: the check goes on without these). `waited`: the child's seconds."""

    def __init__(self, proc, work, budget):
        self.proc, self.work, self.budget, self.round, self.waited = proc, work, budget, 0, 0.0
        self.dead = False
        self.spoiled = False  # a candidate repair crashed the child or ran past CANDIDATE_S: not the file's fault

    def __call__(self, overrides, probes, source=None):
        """source: another text of the file (a candidate repair), loaded afresh for this round."""
        if self.dead or not probes:
            return None if self.dead else []
        r, self.round = self.round, self.round + 1
        arrays = {}
        for n, p in enumerate(probes):
            arrays.update({f"xm{r}_{n}": p.x0, f"vm{r}_{n}": p.v0, f"fixedm{r}_{n}": p.fixed})
        np.savez(os.path.join(self.work, f"more{r}.npz"), **arrays)
        line = {"round": r, "overrides": overrides, "probes": [{"frames": p.frames} for p in probes]}
        if source is not None:
            line["source"] = source
        asked = time.perf_counter()
        limit = self.budget - self.waited if source is None else min(self.budget - self.waited, CANDIDATE_S)
        try:
            self.proc.stdin.write((json.dumps(line) + "\n").encode())
            self.proc.stdin.flush()
            ok = _wait_for(self.proc, os.path.join(self.work, f"done{r}.json"), asked + limit)
        except (OSError, subprocess.TimeoutExpired):
            ok = False
        self.waited += time.perf_counter() - asked
        done = _read_json(os.path.join(self.work, f"done{r}.json")) if ok else None
        if done is None or "error" in done:
            self.dead = done is None
            self.spoiled = self.dead and source is not None
            return None
        out = []
        for n, p in enumerate(probes):
            status = _read_json(os.path.join(self.work, f"statusm{r}_{n}.json")) or {}
            arrays = _read_arrays(os.path.join(self.work, f"resultm{r}_{n}.npz"), p) if status.get("ok") else None
            out.append(arrays if arrays is not None and len(arrays[0]) == p.frames + 1 else None)
        return out


def _serve(proc, work, variants, serve, log_path, deadline):
    """Wait for the child to finish the variants, then serve(Run of them, Ask); (the seconds that were not the
    child's (the parent's judging), whether a candidate repair spoiled the child). It is told to end either way."""
    if not _wait_for(proc, os.path.join(work, "ready.json"), deadline):
        return 0.0, False
    began = time.perf_counter()
    first = Run(sandbox=sandbox_kind(), variants=list(variants))
    _collect(first, work, variants, 0, log_path)
    ask = Ask(proc, work, max(deadline - began, 0.0))
    try:
        serve(first, ask)
    finally:
        try:
            proc.stdin.write(b"end\n")
            proc.stdin.close()
        except OSError:
            pass
    return time.perf_counter() - began - ask.waited, ask.spoiled


SIGNALS = {int(s) for s in signal.Signals}


def _collect(out, work, variants, code, log_path):
    with open(log_path, "rb") as fh:
        text = fh.read(64 * 1024).decode("utf-8", "replace")
    text = "\n".join(line for line in text.splitlines() if not line.startswith("[Taichi]"))
    out.output = text[:OUTPUT_CHARS] + ("…" if len(text) > OUTPUT_CHARS else "")
    out.module = _read_json(os.path.join(work, "module.json")) or {}
    expected = 0
    for vi, var in enumerate(variants):
        if "error" in out.module.get("variants", {}).get(var.name, {}):
            continue  # that variant did not load (reported as such); its probes were never run
        for n, p in enumerate(var.probes):
            expected += 1
            status = _read_json(os.path.join(work, f"status{vi}_{n}.json"))
            if status is None:
                continue
            key = (var.name, p.name)
            if not status.get("ok"):
                out.errors[key] = f"{status.get('error', 'failed')} (frame {status.get('frame', '?')})"
            out.results[key] = _read_arrays(os.path.join(work, f"result{vi}_{n}.npz"), p)
    if out.problem is None and code != 0:
        signum = -code if code is not None and code < 0 else None
        if out.sandbox == "bwrap" and code is not None and code > 128 and code - 128 in SIGNALS:
            signum = code - 128  # bubblewrap's own exit for a child that a signal ended
        if signum in (signal.SIGSEGV, signal.SIGBUS):  # no index is checked on the CPU: one outside a field
            out.problem = ("problem.crashed", {"sig": signal.Signals(signum).name})
        elif signum is not None:
            out.problem = ("problem.killed", {"sig": signal.Signals(signum).name})
        else:
            out.problem = ("problem.exit", {"code": code})
    elif out.problem is None and len(out.results) < expected and "error" not in out.module:
        if out.module.get("has_update"):
            out.problem = ("problem.early", {})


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
