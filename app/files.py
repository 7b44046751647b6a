"""Atomic output: write to a temporary name beside the target, then rename, so that an interrupted run never
leaves a partial file under the real name."""

import contextlib
import os
import tempfile


@contextlib.contextmanager
def atomic_path(path):
    """Yields a temporary path in the target's folder; renamed onto `path` only if the block succeeds."""
    folder = os.path.dirname(os.path.abspath(path))
    base, ext = os.path.splitext(os.path.basename(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{base}.", suffix=f".partial{ext}", dir=folder)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; the result should look like any other file
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def check_writable_folder(path, what="--out"):
    """One-line error text if `path`'s folder cannot take a new file, else None."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        return f"{what}: folder {folder!r} does not exist"
    if not os.access(folder, os.W_OK):
        return f"{what}: folder {folder!r} is not writable"
    return None
