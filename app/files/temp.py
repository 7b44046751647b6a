"""The process's temporary files live in one private folder under TMPDIR (private_temp), removed on every exit."""

import contextlib
import os
import shutil
import tempfile

from .leftovers import lock, stale
from .staging import held_signals

GUI_PRIVATE_CWD = False  # the CLI sets it: a window then moves the process into a temporary folder (imgui.ini)
TEMP_PREFIX = "biyon."  # TMPDIR/biyon.PID.RANDOM: one a run, locked while it lives
_TEMP = {}  # path, fd, and what TMPDIR and tempfile.tempdir were
_EXIT_HOOKED = []


def private_temp():
    """Make this run's temporary folder under TMPDIR and point TMPDIR (and tempfile, and so every child) at it,
    after sweeping the folders that dead runs left there. Everything of ours that goes to TMPDIR lands inside:
    end_temp removes it on every way out."""
    if _TEMP:
        return _TEMP["path"]
    with held_signals():  # made and noted together: an interrupt cannot come between
        try:
            base = tempfile.gettempdir()
            _sweep_temp(base)
            path = tempfile.mkdtemp(prefix=f"{TEMP_PREFIX}{os.getpid()}.", dir=base)
        except OSError:  # no writable TMPDIR: the run goes on, and whatever needs one says so itself
            return None
        fd = os.open(path, os.O_RDONLY) if os.name == "posix" else None
        if fd is not None:
            lock(fd)
        _TEMP.update(path=path, fd=fd, env=os.environ.get("TMPDIR"), tempdir=tempfile.tempdir)
        os.environ["TMPDIR"] = path
        tempfile.tempdir = path
    if not _EXIT_HOOKED:  # once a process (main() runs many times in the tests' own process)
        import atexit

        atexit.register(end_temp)
        _EXIT_HOOKED.append(True)
    return path


def restore_temp():
    """TMPDIR and tempfile as they were before private_temp (the folder itself stays until end_temp)."""
    if _TEMP and "env" in _TEMP:
        env, tempfile.tempdir = _TEMP.pop("env"), _TEMP.pop("tempdir")
        if env is None:
            os.environ.pop("TMPDIR", None)
        else:
            os.environ["TMPDIR"] = env


def in_temp(path):
    return bool(_TEMP) and (path + os.sep).startswith(_TEMP["path"] + os.sep)


def end_temp():
    """Remove this run's temporary folder (idempotent; also from a signal handler)."""
    if not _TEMP:
        return
    restore_temp()
    shutil.rmtree(_TEMP["path"], ignore_errors=True)
    if _TEMP.get("fd") is not None:
        with contextlib.suppress(OSError):
            os.close(_TEMP["fd"])
    _TEMP.clear()


def _sweep_temp(base):
    try:
        names = [n for n in os.listdir(base) if n.startswith(TEMP_PREFIX)]
    except OSError:
        return
    for name in names:
        parts = name.split(".")
        path = os.path.join(base, name)
        if len(parts) == 3 and parts[1].isdigit() and os.path.isdir(path) and stale(path, int(parts[1])):
            shutil.rmtree(path, ignore_errors=True)
