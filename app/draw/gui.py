"""Opening a GGUI window, shown or headless, and reading its frame back: what the window and render share beside
the drawing itself. GGUI's quirks are worked around here: the native layer's messages kept off the terminal,
imgui.ini kept out of the user's folder, and vertex buffers made with zeros.
"""

import contextlib
import os
import sys

import numpy as np
import taichi as ti

from ..files.staging import held_signals


def open_window(title, size, show=True):
    """A GGUI window, or a RuntimeError naming the system packages when Vulkan is missing.

    The native layer's own messages (lavapipe's conformance warning, "RHI Error: ...") are kept off the
    terminal: the one line raised here says what to do. imgui writes imgui.ini into the current folder, so the
    process moves into a private temporary folder first (every path it still needs is absolute by then)."""
    _private_cwd()
    _zeroed_vertex_buffers()
    try:
        with _quiet_stderr():
            return ti.ui.Window(title, size, show_window=show, vsync=show)
    except Exception as exc:  # GGUI raises RuntimeError (sometimes others) without Vulkan
        raise RuntimeError(
            "no usable Vulkan for Taichi GGUI; on Debian/Ubuntu install: "
            "sudo apt-get install mesa-vulkan-drivers libvulkan1 (and xvfb for a window without a screen)"
        ) from exc


def _zeroed_vertex_buffers():
    """GGUI's vertex buffers made with zeros. taichi.ui's scene and canvas make each frame's buffer with np.ndarray
    (whatever the memory held) and fill only what a call gives (positions, normals, per-vertex colours): the
    texture coordinates, and a one-colour mesh's colours, are left as they were. A NaN there makes lavapipe drop
    the whole mesh, so the drape's cloth or sphere vanished for a whole task after task 8 had been drawn in the
    same window, in about half the runs (docs/testing.md)."""
    import importlib

    def zeroed(vertices):
        return np.zeros((vertices.shape[0], 12), np.float32)  # 3 position, 3 normal, 2 texture, 4 colour

    for name in ("taichi.ui.scene", "taichi.ui.canvas"):
        module = importlib.import_module(name)
        if hasattr(module, "get_vbo_field_v2"):
            module.get_vbo_field_v2 = zeroed


_GUI_DIR = []


def _private_cwd():
    from ..files import temp

    if temp.GUI_PRIVATE_CWD and not _GUI_DIR:
        import atexit
        import shutil
        import tempfile

        _GUI_DIR.append(tempfile.mkdtemp(prefix="biyon-gui-"))
        atexit.register(shutil.rmtree, _GUI_DIR[0], True)
        os.chdir(_GUI_DIR[0])


@contextlib.contextmanager
def _quiet_stderr():
    sys.stderr.flush()
    saved = os.dup(2)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def frame_rgb(window):
    """The window's current image as (H, W, 3) uint8, top row first (read each frame once).

    The read is made with SIGINT and SIGTERM held: pybind11 readies NumPy's C API on the first array it makes,
    inside a std::call_once that runs Python (NumPy's version check), and a Ctrl-C or SIGTERM handler that
    raises there throws through pthread_once, which aborts the process (SIGABRT) instead of the exit 130 / 143
    with its outputs cleaned up. Holding them costs a few signal.signal calls against a frame's read."""
    with held_signals():
        img = window.get_image_buffer_as_numpy()  # (W, H, 4) float, y up: a new array, worked on in place
    np.clip(img, 0.0, 1.0, out=img)  # on the whole contiguous array, then bytes, then flipped and cut: the one
    img *= 255.0  # strided copy moves bytes, not floats
    img += 0.5
    return np.ascontiguousarray(img.astype(np.uint8)[:, ::-1, :3].transpose(1, 0, 2))
