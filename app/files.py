"""Every command's output goes through here.

- Destinations are checked before any work starts: a file's folder exists or can be made (as `mkdir -p` would,
  under a writable folder), the name fits, and what stands there already is a regular file of the same kind that
  we write (a .json that is JSON, a .png that is a PNG, ...). A submission, a text file, a folder or a device
  is never replaced: that is an error naming it. Missing folders are made only when the output is written.
- A file is written under a temporary name beside the target and renamed into place.
- A set of files (a render's GIFs, a class's results) is staged in a temporary folder beside the target and
  moved in with SIGINT and SIGTERM held back, so an interrupt leaves either the old set or the new set.
"""

import contextlib
import json
import os
import shutil
import signal
import stat
import tempfile

from sim.settings import ConfigError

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


def _umask():
    umask = os.umask(0)
    os.umask(umask)
    return umask


def make_folders(folder):
    """Make `folder` and its missing parents (checked already by _check_folder_for)."""
    os.makedirs(folder, exist_ok=True)


def check_folder(path, what):
    """The absolute path of an output folder that exists or can be made (as `mkdir -p` would)."""
    if not path or not str(path).strip():
        raise ConfigError(f"{what}: an empty path; allowed: a folder")
    full = os.path.abspath(path)
    if os.path.lexists(full) and not os.path.isdir(full):
        raise ConfigError(f"{what}: {_show(path)} is a file, not a folder; allowed: a folder")
    _check_folder_for(os.path.join(full, "x"), what)
    return full


@contextlib.contextmanager
def atomic_path(path):
    """Yields a temporary path in the target's folder; renamed onto `path` only if the block succeeds."""
    folder = os.path.dirname(os.path.abspath(path))
    make_folders(folder)
    base, ext = os.path.splitext(os.path.basename(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{base[:40]}.", suffix=f".partial{ext}", dir=folder)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; the result should look like any other file
    try:
        yield tmp
        with held_signals():
            os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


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
    """A set of files written into a temporary folder beside `folder`, then moved in together (or not at all)."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        self.parent = os.path.dirname(self.folder)
        make_folders(self.parent)
        self.tmp = tempfile.mkdtemp(
            prefix=f".{os.path.basename(self.folder)[:40]}.", suffix=".partial", dir=self.parent
        )
        self.names = []

    def path(self, relative):
        """Where to write `relative` (a name, or sub/name) for now."""
        full = os.path.join(self.tmp, relative)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        if relative not in self.names:
            self.names.append(relative)
        return full

    def whole(self, relative):
        """`relative` is a folder that replaces the old one whole (not file by file)."""
        self.names = [n for n in self.names if not n.startswith(relative.rstrip("/") + "/")] + [relative]

    def commit(self):
        """Move every staged file into place; SIGINT/SIGTERM are held until all are in."""
        with held_signals():
            os.makedirs(self.folder, exist_ok=True)
            for rel in self.names:
                src, dst = os.path.join(self.tmp, rel), os.path.join(self.folder, rel)
                if os.path.isdir(src):
                    if os.path.isdir(dst):
                        shutil.rmtree(dst)
                    os.replace(src, dst)
                elif os.path.exists(src):
                    os.makedirs(os.path.dirname(dst), exist_ok=True)
                    os.replace(src, dst)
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
            os.replace(self.tmp, partial)
        os.chmod(partial, 0o777 & ~_umask())  # mkdtemp makes 0700
        return partial

    def discard(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        self.discard()
        return False
