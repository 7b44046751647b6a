"""Every output's destination, and every input, checked before any work starts: a file's folder exists or can be
made (as `mkdir -p` would, under a writable folder), its disk is not full, the name fits, and what stands there
already is a regular file of the same kind that we write (a .json that is JSON, a .png that is a PNG, ...). A
submission, a text file, a folder or a device is never replaced: that is an error naming it. Missing folders are
made only when the output is written (staging.py), and removed again when nothing was.
"""

import json
import os
import stat

from sim.setup.settings import ConfigError

MAGIC = {".png": b"\x89PNG", ".gif": b"GIF8", ".npz": b"PK\x03\x04"}


def show(path):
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
        return b"<!doctype html>" in head[:64] and (b"biyon-report" in head or b"biyon-replay" in head)
    return False


def check_file(path, what, exts):
    """The absolute path of a new or replaceable output file, or a ConfigError naming what is wrong."""
    if not path or not str(path).strip():
        raise ConfigError(f"{what}: an empty path; allowed: a file name ending in {' or '.join(exts)}")
    if not str(path).lower().endswith(tuple(exts)):
        raise ConfigError(f"{what}: {show(path)} does not end in {' or '.join(exts)}; allowed: a name ending so")
    full = os.path.abspath(path)
    name = os.path.basename(full)
    _check_folder_for(full, what)
    if len(name.encode()) > _name_max(os.path.dirname(full)):
        raise ConfigError(f"{what}: the name {show(name)} is too long; allowed: at most 255 bytes")
    if os.path.lexists(full):
        st = os.lstat(full)
        if stat.S_ISDIR(st.st_mode):
            raise ConfigError(f"{what}: {show(path)} is a folder; allowed: a file name")
        if not stat.S_ISREG(st.st_mode):
            raise ConfigError(f"{what}: {show(path)} is a device, link or pipe; allowed: a new name or our output")
        if not _ours(full):
            raise ConfigError(
                f"{what}: {show(path)} exists and is not a {os.path.splitext(full)[1]} output; "
                "allowed: a new name or our output"
            )
        if not _replaceable(full):
            raise ConfigError(f"{what}: {show(path)} is read-only or immutable; allowed: a file we may replace")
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
        raise ConfigError(f"{what}: {show(folder)} is not a place for files; allowed: a folder outside {top}")
    probe = folder
    while not os.path.lexists(probe):
        probe = os.path.dirname(probe)
    if not os.path.isdir(probe):
        raise ConfigError(f"{what}: {show(probe)} is a file, not a folder; allowed: a folder")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise ConfigError(f"{what}: folder {show(probe)} is not writable; allowed: a writable folder")
    free = free_bytes(probe)
    if free is not None and free < MIN_FREE:
        raise ConfigError(
            f"{what}: the disk mounted at {show(mount_of(probe))} is full ({free} bytes free); "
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


def umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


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
        raise ConfigError(f"{what}: {show(path)} is {kind}, not a folder; allowed: a folder")
    _check_folder_for(os.path.join(full, "x"), what)
    return full


def check_input(path, what, allowed):
    """The absolute path of an input file that is there and is a regular file, or a ConfigError that names what
    stands there instead: nothing, a folder, or a device or pipe."""
    if not path or not str(path).strip():
        raise ConfigError(f"{what}: an empty path; allowed: {allowed}")
    full = os.path.abspath(path)
    if not os.path.lexists(full):
        raise ConfigError(f"{what}: {show(path)} does not exist; allowed: {allowed}")
    if os.path.isdir(full):
        raise ConfigError(f"{what}: {show(path)} is a folder, not a file; allowed: {allowed}")
    if not os.path.isfile(full):
        kind = "a link to nothing" if not os.path.exists(full) else "a device or pipe, not a file"
        raise ConfigError(f"{what}: {show(path)} is {kind}; allowed: {allowed}")
    return full
