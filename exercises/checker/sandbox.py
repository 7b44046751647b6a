"""Running a submission safely: the child process and its jail (a check's job and what comes back: job.py).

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
import os
import shutil
import signal
import subprocess
import sys
import time
import uuid

POSIX = os.name == "posix"  # Windows: no process groups by setsid, no rlimits, no /proc; a plain child and kill()
if POSIX:
    import resource

HERE = os.path.dirname(os.path.abspath(__file__))
FRONTEND = os.path.join(os.path.dirname(os.path.dirname(HERE)), "sim", "frontend.py")  # copied into each child
OWN_PACKAGES = ("sim", "studies", "app", "exercises", "biyon")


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
    _reap(proc)
    try:
        os.killpg(proc.pid, signal.SIGKILL)  # what stayed in its group after the leader ended
    except OSError:
        pass
    end = time.perf_counter() + 2.0
    while kill_tagged(token) and time.perf_counter() < end:  # until the killed are gone (a zombie has no environ)
        time.sleep(0.005)


def _reap(proc):
    """proc.wait() for a killed child, even where a Ctrl-C left Popen's own waitpid lock taken: the interrupt can
    land between poll()'s acquire of that lock and the try that releases it, and every wait() after it then
    blocks for ever (a class check that never ended). The kill is sent already, so waitpid returns."""
    try:
        proc.wait(timeout=1.0)  # with a timeout, wait() only tries the lock, and gives up (then waitpid blocks)
    except subprocess.TimeoutExpired:
        try:
            _, status = os.waitpid(proc.pid, 0)
            proc.returncode = os.waitstatus_to_exitcode(status)
        except ChildProcessError:  # reaped meanwhile
            pass


def child_env(work, token):
    """The child's whole environment: a clean one, its home and temporary folder the work folder."""
    env = {
        "PATH": "/usr/bin:/bin" if POSIX else os.environ.get("PATH", ""),
        "HOME": work,
        "TMPDIR": work,
        "LANG": "C.UTF-8",
        "ENABLE_TAICHI_HEADER_PRINT": "0",
        # the child does no linear algebra: NumPy's OpenBLAS would start a thread a CPU that spin at its import
        "OPENBLAS_NUM_THREADS": "1",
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
