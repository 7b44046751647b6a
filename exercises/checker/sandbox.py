"""Running a submission safely.

With bubblewrap (`bwrap`): a new mount, PID, network, IPC and user namespace; read-only binds of only what Python
and Taichi need (/usr, /lib, /etc, the interpreter's prefix and the virtual environment), a private /tmp, and
the submission's temporary folder as the one writable place. The project (and so the answer key) is not there,
sockets find no network, and when the check ends every process the submission started dies with the PID
namespace. Without bwrap (or without user namespaces) the same child runs as a plain process, says so, and is
marked unsandboxed; its process group and every process carrying its token are killed after every run.

Both ways: a clean environment, a wall-clock timeout (a stuck Taichi kernel cannot be interrupted, only killed),
a memory limit and captured output.
"""

import importlib.util
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import uuid
from dataclasses import dataclass, field

import numpy as np

POSIX = os.name == "posix"  # Windows: no process groups by setsid, no rlimits, no /proc; a plain child and kill()
if POSIX:
    import resource

RUNNER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "runner.py")
HERE = os.path.dirname(os.path.abspath(__file__))
FRONTEND = os.path.join(os.path.dirname(os.path.dirname(HERE)), "sim", "frontend.py")  # sim/frontend.py
OUTPUT_CHARS = 500
OWN_PACKAGES = ("sim", "studies", "app", "exercises")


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


_BWRAP = None  # None: not probed yet; then True / False


def sandbox_kind():
    """'bwrap' when bubblewrap runs here (probed once), else 'none'; BIYON_SANDBOX=none forces the fallback."""
    global _BWRAP
    if os.environ.get("BIYON_SANDBOX") == "none":
        return "none"
    if _BWRAP is None:
        _BWRAP = False
        if shutil.which("bwrap"):
            try:
                probe = [
                    "bwrap", "--ro-bind", "/", "/", "--unshare-all", "--die-with-parent", "--new-session", "true",
                ]  # fmt: skip
                _BWRAP = subprocess.run(probe, capture_output=True, timeout=10).returncode == 0
            except (OSError, subprocess.SubprocessError):
                _BWRAP = False
    return "bwrap" if _BWRAP else "none"


def _roots():
    """The read-only places a Python + Taichi child needs."""
    roots = ["/usr", "/lib", "/lib64", "/lib32", "/bin", "/sbin", "/etc", sys.base_prefix, sys.prefix]
    roots += [os.path.dirname(os.path.realpath(sys.executable))]
    out = []
    for r in roots:
        r = os.path.abspath(r)
        if os.path.exists(r) and r not in out:
            out.append(r)
    return out


def _hidden(roots):
    """biyon's own package folders that lie inside a bound place (a non-editable install): covered by a tmpfs."""
    hide = []
    for name in OWN_PACKAGES:
        spec = importlib.util.find_spec(name)
        if spec is None or not spec.origin:
            continue
        folder = os.path.dirname(os.path.realpath(spec.origin))
        if any(folder == r or folder.startswith(r.rstrip("/") + "/") for r in roots):
            hide.append(folder)
    return hide


def _bwrap_argv(work, env):
    argv = ["bwrap", "--unshare-all", "--die-with-parent", "--new-session", "--clearenv"]
    # the private /tmp first: a virtual environment (or the work folder) under /tmp is bound on top of it
    argv += ["--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp"]
    roots = _roots()
    for r in roots:
        if os.path.islink(r):
            argv += ["--symlink", os.readlink(r), r]
        else:
            argv += ["--ro-bind", r, r]
    for folder in _hidden(roots):
        argv += ["--tmpfs", folder]
    argv += ["--bind", work, work, "--chdir", work]
    for key, value in env.items():
        argv += ["--setenv", key, value]
    return argv


def _limits(memory_mb):
    def apply():
        os.setsid()  # its own process group: a timeout kills everything it started
        limit = memory_mb * 1024 * 1024
        for what, value in ((resource.RLIMIT_AS, limit), (resource.RLIMIT_CORE, 0)):
            try:
                resource.setrlimit(what, (value, value))
            except (ValueError, OSError):  # macOS refuses RLIMIT_AS
                pass

    return apply


def _child_options(memory_mb):
    """How the child starts: its own session and limits on POSIX, its own process group on Windows."""
    if POSIX:
        return {"preexec_fn": _limits(memory_mb)}
    return {"creationflags": subprocess.CREATE_NEW_PROCESS_GROUP}


def kill_tagged(token):
    """SIGKILL every process whose environment carries the run's token (the unsandboxed fallback's sweep, and
    what a sandbox's own processes are while they die); how many there were."""
    mark = f"BIYON_CHECK_RUN={token}".encode()
    if not os.path.isdir("/proc"):  # macOS, Windows: the process group is all there is to kill
        return 0
    found = 0
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/environ", "rb") as fh:
                if mark in fh.read().split(b"\0"):
                    os.kill(int(pid), signal.SIGKILL)
                    found += 1
        except OSError:
            continue
    return found


def stop(proc, token):
    """Nothing the submission started outlives its check (or its live run)."""
    if not POSIX:
        if proc.poll() is None:
            proc.kill()
        proc.wait()
        return
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except OSError:
            pass
    proc.wait()
    try:
        os.killpg(proc.pid, signal.SIGKILL)  # what stayed in its group after the leader ended
    except OSError:
        pass
    end = time.perf_counter() + 2.0
    while kill_tagged(token) and time.perf_counter() < end:  # until the killed are gone (a zombie has no environ)
        time.sleep(0.005)


def _write_job(work, variants, pause_after=None):
    arrays, job = {}, {"variants": [], "pause_after": pause_after}
    for vi, var in enumerate(variants):
        for n, p in enumerate(var.probes):
            arrays.update({f"x{vi}_{n}": p.x0, f"v{vi}_{n}": p.v0, f"fixed{vi}_{n}": p.fixed})
        job["variants"].append(
            {"name": var.name, "overrides": var.overrides, "probes": [{"frames": p.frames} for p in var.probes]}
        )
    np.savez(os.path.join(work, "probes.npz"), **arrays)
    with open(os.path.join(work, "job.json"), "w") as fh:
        json.dump(job, fh)


def child_env(work, token):
    """The child's whole environment: a clean one, its home and temporary folder the work folder."""
    env = {
        "PATH": "/usr/bin:/bin" if POSIX else os.environ.get("PATH", ""),
        "HOME": work,
        "TMPDIR": work,
        "LANG": "C.UTF-8",
        "ENABLE_TAICHI_HEADER_PRINT": "0",
        "TI_OFFLINE_CACHE_FILE_PATH": os.path.join(work, "ticache"),
        "BIYON_CHECK_RUN": token,
    }
    if not POSIX:  # Python on Windows needs these to start
        env.update({k: os.environ[k] for k in ("SYSTEMROOT", "SYSTEMDRIVE", "WINDIR") if k in os.environ})
    return env


def spawn(work, token, script_args, memory_mb, **popen):
    """`python -I SCRIPT ARGS` in the work folder: under bubblewrap where it runs (sandbox_kind), else a plain
    child; its own session, limits and clean environment either way. End it with stop(proc, token)."""
    env = child_env(work, token)
    argv = [sys.executable, "-I", *script_args]
    if sandbox_kind() == "bwrap":
        argv = _bwrap_argv(work, env) + argv
    return subprocess.Popen(argv, cwd=work, env=env, **popen, **_child_options(memory_mb))


def new_token():
    """A child's tag (a caller's group tag, then its own): every process carrying it dies with stop()."""
    return os.environ.get("BIYON_CHECK_GROUP", "") + uuid.uuid4().hex


def run(path, variants, timeout=15.0, memory_mb=4096, pause_after=None, go_on=None):
    """Run the submission at `path` on each variant's probes in a child; never raises for the submission's faults.

    With `pause_after` = k and `go_on`: the child stops after the first k variants; go_on(Run of those) says
    whether it runs the rest (the same child: Taichi starts once). out.variants says which variants ran."""
    work = os.path.realpath(tempfile.mkdtemp(prefix="biyon-check-"))
    out = Run(sandbox=sandbox_kind())
    start = time.perf_counter()
    token = new_token()
    try:
        shutil.copy(path, os.path.join(work, "submission.py"))
        shutil.copy(RUNNER, os.path.join(work, "runner.py"))
        shutil.copy(FRONTEND, os.path.join(work, "frontend.py"))  # the runner's front-end speed-up
        pause = pause_after if go_on is not None and pause_after is not None and pause_after < len(variants) else None
        _write_job(work, variants, pause)
        log_path = os.path.join(work, "output.txt")
        with open(log_path, "wb") as log:
            proc = spawn(
                work, token, ["runner.py", "job.json"], memory_mb,
                stdin=subprocess.DEVNULL if pause is None else subprocess.PIPE, stdout=log, stderr=subprocess.STDOUT,
            )  # fmt: skip
            ran = variants
            try:
                if pause is not None:
                    ran = _pause(proc, work, variants, pause, go_on, log_path, start + timeout)
                code = proc.wait(timeout=max(start + timeout - time.perf_counter(), 0.01))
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


def _pause(proc, work, variants, k, go_on, log_path, deadline):
    """Wait for the child's pause mark (or its end), ask go_on about the first k variants, answer the child; the
    variants that run. Raises TimeoutExpired past the deadline."""
    mark = os.path.join(work, PAUSED)
    while not os.path.exists(mark):
        if proc.poll() is not None:
            return variants  # it ended before the pause (an error, an exit): _collect reads what there is
        if time.perf_counter() > deadline:
            raise subprocess.TimeoutExpired(proc.args, 0)
        time.sleep(0.005)
    first = Run(sandbox=sandbox_kind())
    _collect(first, work, variants[:k], 0, log_path)
    more = bool(go_on(first))
    try:
        proc.stdin.write(b"go\n" if more else b"stop\n")
        proc.stdin.close()
    except OSError:
        pass  # it is gone already: its exit code says how
    return variants if more else variants[:k]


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
        if code is not None and code < 0:
            sig = signal.Signals(-code).name
            out.problem = ("problem.killed", {"sig": sig})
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
