"""Every command's output goes through here.

- Destinations are checked before any work starts: a file's folder exists or can be made (as `mkdir -p` would,
  under a writable folder), its disk is not full, the name fits, and what stands there already is a regular file
  of the same kind that we write (a .json that is JSON, a .png that is a PNG, ...). A submission, a text file, a
  folder or a device is never replaced: that is an error naming it. Missing folders are made only when the
  output is written, and removed again when nothing was.
- Everything is staged inside its destination's own folder, so that the last step is a rename within one
  filesystem (a mount point, a container volume, a USB drive's root): a file under a temporary name beside the
  target, a set of files (a render's GIFs, a class's results) in a hidden folder inside the target folder that
  the final renames leave empty. Where a rename is still refused across filesystems, the file is copied beside
  its target and then renamed (the same all or nothing).
- Every staging name starts with STAGING and carries its process's pid, and the staging holds an flock while its
  run is alive; each run removes the stagings that a dead run left in its destination (one line says so).
- A set is moved in with SIGINT and SIGTERM held back, so an interrupt leaves either the old set or the new set.
- The process's temporary files live in one private folder under TMPDIR (private_temp), removed on every exit.
"""

import contextlib
import errno
import json
import os
import shutil
import signal
import stat
import sys
import tempfile

from sim.setup.settings import ConfigError

GUI_PRIVATE_CWD = False  # the CLI sets it: a window then moves the process into a temporary folder (imgui.ini)
MAGIC = {".png": b"\x89PNG", ".gif": b"GIF8", ".npz": b"PK\x03\x04"}


def _show(path):
    text = repr(path)
    return text if len(text) <= 80 else text[:77] + "…'"


def _ours(path):
    """Whether an existing regular file looks like an output of its extension's kind."""
    ext = os.path.splitext(path)[1].lower()
    try:
        with open(path, "rb") as fh:
            head = fh.read(1 << 16)
    except OSError:
        return False
    if not head:
        return True  # an empty file holds nothing to lose
    if ext in MAGIC:
        return head.startswith(MAGIC[ext])
    if ext == ".mp4":
        return head[4:8] == b"ftyp"
    if ext == ".json":
        try:
            with open(path, encoding="utf-8") as fh:
                return isinstance(json.load(fh), dict | list)
        except (OSError, ValueError):
            return False
    if ext == ".csv":
        return head.startswith((b"file,status", b"method,", b"scene,", b"impl,", b"kind,", b"student_id,"))
    if ext == ".html":
        return b"<!doctype html>" in head[:64] and b"biyon-report" in head
    return False


def check_file(path, what, exts):
    """The absolute path of a new or replaceable output file, or a ConfigError naming what is wrong."""
    if not path or not str(path).strip():
        raise ConfigError(f"{what}: an empty path; allowed: a file name ending in {' or '.join(exts)}")
    if not str(path).lower().endswith(tuple(exts)):
        raise ConfigError(f"{what}: {_show(path)} does not end in {' or '.join(exts)}; allowed: a name ending so")
    full = os.path.abspath(path)
    name = os.path.basename(full)
    _check_folder_for(full, what)
    if len(name.encode()) > _name_max(os.path.dirname(full)):
        raise ConfigError(f"{what}: the name {_show(name)} is too long; allowed: at most 255 bytes")
    if os.path.lexists(full):
        st = os.lstat(full)
        if stat.S_ISDIR(st.st_mode):
            raise ConfigError(f"{what}: {_show(path)} is a folder; allowed: a file name")
        if not stat.S_ISREG(st.st_mode):
            raise ConfigError(f"{what}: {_show(path)} is a device, link or pipe; allowed: a new name or our output")
        if not _ours(full):
            raise ConfigError(
                f"{what}: {_show(path)} exists and is not a {os.path.splitext(full)[1]} output; "
                "allowed: a new name or our output"
            )
        if not _replaceable(full):
            raise ConfigError(f"{what}: {_show(path)} is read-only or immutable; allowed: a file we may replace")
    return full


def _name_max(folder):
    try:
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def _replaceable(path):
    """Opening for writing (no truncation: nothing changes) fails on a read-only or immutable file, even for root."""
    try:
        os.close(os.open(path, os.O_WRONLY | os.O_APPEND))
    except OSError:
        return False
    return True


NOT_FOR_FILES = ("/proc", "/sys", "/dev")


def _check_folder_for(full, what):
    """The folder of `full` exists, or can be made as `mkdir -p` does: its nearest existing parent is a
    writable folder (and none of it is a file, /proc, /sys or /dev)."""
    folder = os.path.dirname(full)
    top = next((t for t in NOT_FOR_FILES if folder == t or folder.startswith(t + "/")), None)
    if top:
        raise ConfigError(f"{what}: {_show(folder)} is not a place for files; allowed: a folder outside {top}")
    probe = folder
    while not os.path.lexists(probe):
        probe = os.path.dirname(probe)
    if not os.path.isdir(probe):
        raise ConfigError(f"{what}: {_show(probe)} is a file, not a folder; allowed: a folder")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise ConfigError(f"{what}: folder {_show(probe)} is not writable; allowed: a writable folder")
    free = free_bytes(probe)
    if free is not None and free < MIN_FREE:
        raise ConfigError(
            f"{what}: the disk mounted at {_show(mount_of(probe))} is full ({free} bytes free); "
            "allowed: a folder on a disk with free space"
        )


MIN_FREE = 64 * 1024  # less than this free, and no output of ours fits: refused before any work


def free_bytes(folder):
    """Bytes free to us on the filesystem of `folder`, or None where it does not say (a pseudo filesystem)."""
    try:
        st = os.statvfs(folder)
    except (OSError, AttributeError):  # Windows has no statvfs
        return None
    return st.f_bavail * st.f_frsize if st.f_blocks else None


def mount_of(path):
    """The mount point of the filesystem that holds `path` (or would hold it)."""
    path = os.path.abspath(path)
    while not os.path.lexists(path):
        path = os.path.dirname(path)
    path = os.path.realpath(path)
    while not os.path.ismount(path):
        path = os.path.dirname(path)
    return path


def _umask():
    umask = os.umask(0)
    os.umask(umask)
    return umask


def make_folders(folder):
    """Make `folder` and its missing parents (checked already by _check_folder_for); the ones it made, deepest
    first (unmake_folders removes them again if they stayed empty)."""
    made, probe = [], os.path.abspath(folder)
    while not os.path.lexists(probe):
        made.append(probe)
        probe = os.path.dirname(probe)
    os.makedirs(folder, exist_ok=True)
    return made


def unmake_folders(made):
    for folder in made:
        try:
            os.rmdir(folder)
        except OSError:
            return  # not empty (something else is there now): it stays, and so do its parents


def check_folder(path, what):
    """The absolute path of an output folder that exists or can be made (as `mkdir -p` would)."""
    if not path or not str(path).strip():
        raise ConfigError(f"{what}: an empty path; allowed: a folder")
    full = os.path.abspath(path)
    if os.path.lexists(full) and not os.path.isdir(full):
        kind = "a file" if os.path.isfile(full) else "a device, link or pipe"
        raise ConfigError(f"{what}: {_show(path)} is {kind}, not a folder; allowed: a folder")
    _check_folder_for(os.path.join(full, "x"), what)
    return full


def check_input(path, what, allowed):
    """The absolute path of an input file that is there and is a regular file, or a ConfigError that names what
    stands there instead: nothing, a folder, or a device or pipe."""
    if not path or not str(path).strip():
        raise ConfigError(f"{what}: an empty path; allowed: {allowed}")
    full = os.path.abspath(path)
    if not os.path.lexists(full):
        raise ConfigError(f"{what}: {_show(path)} does not exist; allowed: {allowed}")
    if os.path.isdir(full):
        raise ConfigError(f"{what}: {_show(path)} is a folder, not a file; allowed: {allowed}")
    if not os.path.isfile(full):
        kind = "a link to nothing" if not os.path.exists(full) else "a device or pipe, not a file"
        raise ConfigError(f"{what}: {_show(path)} is {kind}; allowed: {allowed}")
    return full


# ---- staging: where an output is written before it is renamed into place -----------------------------------

STAGING = ".biyon-staging"  # .biyon-staging.PID.RANDOM (a set's folder) or .biyon-staging.PID.RANDOM.NAME.EXT


def _staging_prefix():
    return f"{STAGING}.{os.getpid()}."


def _lock(fd):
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


def _stale(path, pid):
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
        if not _stale(path, int(parts[2])):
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
            f"biyon: removed what a run that ended left in {_show(folder)}: {removed[0]}{more}",
            file=sys.stderr,
        )
    return removed


def _named(exc, staged, final):
    """An OSError from writing a staged output names the output (`final`), not the staging it was written in."""
    if not isinstance(exc, OSError):
        return
    name = exc.filename
    if not name:
        exc.filename = final
    elif isinstance(name, str) and (name == staged or name.startswith(staged + os.sep)):
        exc.filename = os.path.normpath(os.path.join(final, os.path.relpath(name, staged)))
    if isinstance(exc.filename2, str) and exc.filename2.startswith(staged):
        exc.filename2 = None


def _move(src, dst):
    """os.replace, and where that crosses filesystems (dst a mount point's neighbour, or a mount itself), a copy
    beside `dst` renamed onto it: either way dst is the old or the new, never half. src is gone after."""
    try:
        os.replace(src, dst)
        return
    except OSError as exc:
        if exc.errno != errno.EXDEV:
            raise
    side = os.path.join(os.path.dirname(dst), f"{_staging_prefix()}{os.urandom(4).hex()}")
    try:
        if os.path.isdir(src):
            shutil.copytree(src, side, symlinks=True)
        else:
            shutil.copy2(src, side)
        if os.path.isdir(dst) and not os.path.islink(dst):
            shutil.rmtree(dst)
        os.replace(side, dst)
    except BaseException:
        _remove(side)
        raise
    _remove(src)


def _exchange(a, b):
    """Swap two paths of one filesystem in one step (Linux renameat2 RENAME_EXCHANGE); False where it cannot."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        at_fdcwd, rename_exchange = -100, 2
        done = libc.renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0
    except (OSError, AttributeError):  # no renameat2 in this libc
        return False
    return done  # EINVAL (a filesystem without it), EXDEV, ...: the caller's slower way says why


def _replace_folder(src, dst):
    """A staged folder (a task's PNG frames) onto `dst`, whole: where dst exists, the two are swapped in one step
    and the old one, now at src, removed after, so a kill -9 at any moment leaves the old folder or the new one.
    Where no swap is possible, the old one is removed first (a kill -9 in between leaves neither there)."""
    if os.path.isdir(dst) and not os.path.islink(dst):
        if _exchange(src, dst):
            _remove(src)
            return
        shutil.rmtree(dst)
    _move(src, dst)


def _remove(path):
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path, ignore_errors=True)
    else:
        with contextlib.suppress(OSError):
            os.unlink(path)


@contextlib.contextmanager
def atomic_path(path):
    """Yields a temporary path in the target's folder; renamed onto `path` only if the block succeeds."""
    path = os.path.abspath(path)
    folder = os.path.dirname(path)
    made = make_folders(folder)
    sweep(folder)
    base, ext = os.path.splitext(os.path.basename(path))
    fd, tmp = tempfile.mkstemp(prefix=_staging_prefix(), suffix=f".{base[:40]}{ext}", dir=folder)
    try:
        if os.name == "posix":
            _lock(fd)  # held until the rename is done (Windows cannot rename a file held open)
        else:
            os.close(fd)
            fd = None
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; the result should look like any other file
        yield tmp
        with held_signals():
            _move(tmp, path)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        unmake_folders(made)
        _named(exc, tmp, path)
        raise
    finally:
        if fd is not None:
            os.close(fd)


@contextlib.contextmanager
def held_signals():
    """SIGINT and SIGTERM that arrive during the block (a few renames) are acted on right after it.

    The handlers are swapped for ones that only take note (a signal mask would not do: it holds one thread, and
    another thread may take the signal); after the block the old handlers are back and each noted signal is
    raised again."""
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    noted = []
    held = (signal.SIGINT, signal.SIGTERM)
    old = {sig: signal.signal(sig, lambda num, frame: noted.append(num)) for sig in held}
    try:
        yield
    finally:
        for sig, handler in old.items():
            signal.signal(sig, handler)
        for sig in dict.fromkeys(noted):
            os.kill(os.getpid(), sig)


class Staged:
    """A set of files written into a hidden staging folder inside `folder` (the same filesystem as their places),
    then moved in together (or not at all); the staging folder is removed after."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        self.made = make_folders(self.folder)
        sweep(self.folder)
        self.tmp = tempfile.mkdtemp(prefix=_staging_prefix(), dir=self.folder)
        self.fd = os.open(self.tmp, os.O_RDONLY) if os.name == "posix" else None
        if self.fd is not None:
            _lock(self.fd)
        self.names, self.last = [], None

    def path(self, relative):
        """Where to write `relative` (a name, or sub/name) for now."""
        full = os.path.join(self.tmp, relative)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        if relative not in self.names:
            self.names.append(relative)
        self.last = full  # a writer's OSError that names no file was about this one
        return full

    def whole(self, relative):
        """`relative` is a folder that replaces the old one whole (not file by file)."""
        self.names = [n for n in self.names if not n.startswith(relative.rstrip("/") + "/")] + [relative]

    def commit(self):
        """Move every staged file into place; SIGINT/SIGTERM are held until all are in."""
        with held_signals():
            for rel in self.names:
                src, dst = os.path.join(self.tmp, rel), os.path.join(self.folder, rel)
                if os.path.isdir(src):
                    _replace_folder(src, dst)
                elif os.path.exists(src):
                    os.makedirs(os.path.dirname(dst), exist_ok=True)
                    _move(src, dst)
            self.made = []  # the folder holds the new set: it stays
            self.discard()

    def commit_partial(self):
        """An interrupted set: the staged files, as they are, replace the folder `<folder>.partial` whole, and
        the folder itself keeps its old set. Returns that folder's path."""
        partial = self.folder + ".partial"
        with held_signals():
            if os.path.isdir(partial) and not os.path.islink(partial):
                shutil.rmtree(partial)
            elif os.path.lexists(partial):
                os.unlink(partial)
            _move(self.tmp, partial)
            self.discard()
        os.chmod(partial, 0o777 & ~_umask())  # mkdtemp makes 0700
        return partial

    def discard(self):
        """Remove the staging folder (and the folders made for it, if they stayed empty)."""
        shutil.rmtree(self.tmp, ignore_errors=True)
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None
        unmake_folders(self.made)
        self.made = []

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        self.discard()
        if isinstance(exc, OSError) and not exc.filename and self.last:
            exc.filename = self.last
        _named(exc, self.tmp, self.folder)
        return False


# ---- the process's own temporary folder ---------------------------------------------------------------------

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
            _lock(fd)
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
        if len(parts) == 3 and parts[1].isdigit() and os.path.isdir(path) and _stale(path, int(parts[1])):
            shutil.rmtree(path, ignore_errors=True)
