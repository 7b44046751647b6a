"""Every command's output is staged inside its destination's own folder, so that the last step is a rename within
one filesystem (a mount point, a container volume, a USB drive's root): a file under a temporary name beside the
target, a set of files (a render's GIFs, a class's results) in a hidden folder inside the target folder that the
final renames leave empty. Where a rename is still refused across filesystems, the file is copied beside its
target and then renamed (the same all or nothing). A set is moved in with SIGINT and SIGTERM held back, so an
interrupt leaves either the old set or the new set.
"""

import contextlib
import errno
import os
import shutil
import signal
import sys
import tempfile

from .leftovers import STAGING, lock, sweep
from .paths import make_folders, umask, unmake_folders


def _staging_prefix():
    return f"{STAGING}.{os.getpid()}."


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
            lock(fd)  # held until the rename is done (Windows cannot rename a file held open)
        else:
            os.close(fd)
            fd = None
        os.chmod(tmp, 0o666 & ~umask())  # mkstemp makes 0600; the result should look like any other file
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
            lock(self.fd)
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
        os.chmod(partial, 0o777 & ~umask())  # mkdtemp makes 0700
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
