"""What a run that ended left behind. Every staging name (staging.py) and the process's temporary folder (temp.py)
carry their run's pid, and hold an flock while that run is alive; each run removes the stagings that a dead run
left in its destination (one line says so), and the temporary folders that dead runs left in TMPDIR.
"""

import os
import shutil
import sys

from .paths import show

STAGING = ".biyon-staging"  # .biyon-staging.PID.RANDOM (a set's folder) or .biyon-staging.PID.RANDOM.NAME.EXT


def lock(fd):
    """Hold an exclusive flock on `fd` while this process lives (a sweep takes it only once we are gone)."""
    try:
        import fcntl

        fcntl.flock(fd, fcntl.LOCK_EX)  # blocking: a sweep holds it a moment while it looks
    except (ImportError, OSError):  # Windows, or a filesystem without locks: the pid alone tells
        pass


def _alive(pid):
    if os.name != "posix":
        return True  # no signal 0 there (os.kill would end it): another run's staging is never swept
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True  # someone else's process: alive
    return True


def stale(path, pid):
    """Whether the staging at `path`, made by `pid`, belongs to a run that has ended: nobody holds its flock (a
    run in another PID namespace, a container's, still holds it) and no process here has its pid."""
    if pid == os.getpid():
        return False
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return False
    try:
        import fcntl

        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except (BlockingIOError, PermissionError):
        return False  # held: its run is alive
    except (ImportError, OSError):
        pass  # no locks here: the pid alone tells
    finally:
        os.close(fd)
    return not _alive(pid)


def sweep(folder, say=True):
    """Remove the stagings that dead runs left in `folder`; say so in one line. Returns their names."""
    try:
        names = [n for n in os.listdir(folder) if n.startswith(STAGING + ".")]
    except OSError:
        return []
    removed = []
    for name in sorted(names):
        parts = name.split(".")
        if len(parts) < 4 or not parts[2].isdigit():
            continue
        path = os.path.join(folder, name)
        if not stale(path, int(parts[2])):
            continue
        try:
            if os.path.isdir(path) and not os.path.islink(path):
                shutil.rmtree(path)
            else:
                os.unlink(path)
        except OSError:
            continue
        removed.append(name)
    if removed and say:
        more = f" and {len(removed) - 1} more" if len(removed) > 1 else ""
        print(
            f"biyon: removed what a run that ended left in {show(folder)}: {removed[0]}{more}",
            file=sys.stderr,
        )
    return removed
