"""Taichi start-up: one arch and one precision per process, chosen explicitly.

`ti.gpu` on a machine without a GPU silently picks software Vulkan (many times slower than the CPU backend),
so auto means CUDA when a driver is present, else the CPU; on macOS always the CPU, whose GGUI runs over
MoltenVK (inside the wheel), since GGUI over Metal can freeze the whole machine (taichi#8775).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
import time

import taichi as ti

from .frontend import memoise_front_end
from .setup.settings import ConfigError

_state = {"arch": None, "precision": None}
OFFLINE_CACHE_BYTES = 1 << 30
# BIYON_FAST_COMPILE=1: Taichi's own optimiser off. Cold compiles take a fraction of the time (rk4's kernels most),
# the per-knot steps run as fast, and a large net's flow slower (docs/testing.md): the test suite's setting, whose
# scenes are small and many, and whose kernels change with the code. The product's default keeps it on.
FAST_COMPILE = "BIYON_FAST_COMPILE"


def cuda_present() -> bool:
    try:
        ctypes.CDLL("libcuda.so.1")
    except OSError:
        return False
    return True


def resolve_arch(name: str) -> str:
    if name == "auto":  # macOS: the CPU (GGUI over Metal can freeze the machine, taichi#8775)
        return "cuda" if sys.platform != "darwin" and cuda_present() else "cpu"
    if name == "cuda" and not cuda_present():
        raise ConfigError("setting arch: 'cuda' is not available here (no CUDA driver); allowed: auto, cpu, vulkan")
    return name


def init(arch: str = "auto", precision: str = "f32") -> str:
    """Initialise Taichi once; a second call must ask for the same precision. Returns the arch used."""
    arch = resolve_arch(arch)
    if _state["arch"] is not None:
        if precision != _state["precision"]:
            raise ConfigError(
                f"setting precision: {precision!r} differs from this process's {_state['precision']!r}; "
                "Taichi allows one precision per process"
            )
        return _state["arch"]
    fp = ti.f64 if precision == "f64" else ti.f32
    memoise_front_end()
    # fast_math off: IEEE arithmetic, and LLVM then keeps the lanes of sim/step/lanes.py alike so they vectorise.
    # The offline cache may hold OFFLINE_CACHE_BYTES: at Taichi's default (100 MB, least recently used out first)
    # every task, integrator and precision's kernels do not fit, and each cold one costs seconds to a minute again.
    with cache_lock():
        ti.init(
            arch=getattr(ti, arch),
            default_fp=fp,
            log_level=ti.WARN,
            offline_cache=True,
            offline_cache_max_size_of_files=OFFLINE_CACHE_BYTES,
            fast_math=False,
            advanced_optimization=os.environ.get(FAST_COMPILE) != "1",
            **one_thread_loops(arch),
        )
    import atexit

    atexit.register(shutdown)  # before Taichi's own teardown: the cache is written under cache_lock()
    if ti.lang.impl.current_cfg().arch != getattr(ti, arch):  # Taichi fell back to the CPU without a word
        raise ConfigError(
            f"setting arch: {arch!r} is not available here (Taichi could not start it); allowed: auto, cpu"
        )
    _state.update(arch=arch, precision=precision)
    return arch


def one_thread_loops(arch):
    """Taichi's init arguments for a CPU of one thread: its parallel loops compiled as plain loops. On one thread
    they run in the same order either way, and the thread pool's wrapper only costs compile time and a hand-over
    to the pool's thread at every launch (docs/performance.md). {} otherwise, or where the user chose."""
    if arch != "cpu" or "TI_MAKE_CPU_MULTITHREADING_LOOP" in os.environ:
        return {}
    wanted = os.environ.get("TI_CPU_MAX_NUM_THREADS", "")
    try:
        count = int(wanted) if wanted else ti.lang.impl.default_cfg().cpu_max_num_threads
    except ValueError:
        return {}  # Taichi reports its own variable
    return {"make_cpu_multithreading_loop": False} if count == 1 else {}


def shutdown():
    """Free Taichi's runtime now (it writes the offline compile cache) rather than at interpreter exit."""
    if _state["arch"] is not None:
        with cache_lock():
            ti.reset()
        _state.update(arch=None, precision=None)


@contextlib.contextmanager
def cache_lock():
    """Held while Taichi reads its offline cache (ti.init) and writes it (ti.reset). Two processes that do either
    at the same moment fail Taichi's own lock, and the loser then runs with no cache at all (every kernel
    compiled cold) or drops what it compiled; so biyon's processes (a window, a check, parallel test workers)
    take turns here first, and clear the lock that a killed one left (clear_stale_lock). Without fcntl (Windows)
    there is no turn to take."""
    try:
        import fcntl
    except ImportError:
        yield
        return
    folder = os.environ.get("TI_OFFLINE_CACHE_FILE_PATH") or ti.lang.impl.default_cfg().offline_cache_file_path
    try:
        os.makedirs(folder, exist_ok=True)
        fh = open(os.path.join(folder, "biyon.lock"), "a")  # held across the yield
    except OSError:  # a read-only home: Taichi will not cache either
        yield
        return
    with fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        clear_stale_lock(folder)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


# Taichi holds its own lock file for one read or write of the cache, far less than this
STALE_LOCK_S = 10.0


def clear_stale_lock(folder):
    """Remove Taichi's own lock (ticache.lock) when a process killed while it read or wrote the cache left it:
    every later process then fails that lock, runs without the cache and stores nothing it compiled (each start
    compiles cold, for good). Called under cache_lock(), so no biyon process holds it; another Taichi program
    that shares the cache holds it for far less than STALE_LOCK_S."""
    path = os.path.join(folder, "ticache.lock")
    try:
        if time.time() - os.stat(path).st_mtime > STALE_LOCK_S:
            os.remove(path)
    except OSError:  # none there (the usual case), or not ours to remove
        pass


def real():
    """The float type of this process's fields."""
    return ti.f64 if _state["precision"] == "f64" else ti.f32


def np_real():
    import numpy as np

    return np.float64 if _state["precision"] == "f64" else np.float32


def threads():
    """The CPU threads Taichi's parallel loops use in this process, at most the CPUs it may run on (under a
    `taskset` of one CPU, threads that wait on each other would take turns)."""
    import os

    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(ti.lang.impl.current_cfg().cpu_max_num_threads, cpus))


def current():
    return dict(_state)


class FieldSet:
    """An object's fields placed in one SNode tree, which `destroy()` frees.

    Taichi gives every field created after the first kernel launch a tree of its own and allows about 512 per
    process; a window that switches scenes all lesson long, or a study that builds dozens of scenes, would run
    out. Declare with vector()/scalar(), then finalize() once."""

    def __init__(self):
        self.builder = ti.FieldsBuilder()
        self.tree = None

    def vector(self, dim, dtype, n):
        """n knots, or a shape (rows, columns)."""
        f = ti.Vector.field(dim, dtype)
        self.builder.dense(ti.ij if isinstance(n, tuple) else ti.i, n).place(f)
        return f

    def matrix(self, rows, cols, dtype):
        f = ti.Matrix.field(rows, cols, dtype)
        self.builder.place(f)
        return f

    def scalar(self, dtype, n=None):
        f = ti.field(dtype)
        if n is None:
            self.builder.place(f)
        else:
            self.builder.dense(ti.i, n).place(f)
        return f

    def finalize(self):
        self.tree = self.builder.finalize()

    def destroy(self):
        if self.tree is not None:
            # Taichi checks each field made since its last kernel at the next kernel's compile, reading the
            # field's SNodes: a freed tree's would be read after it is freed (a wrong shape error, now and then,
            # or worse). ti.sync() runs those checks now, while the tree lives, and waits for running kernels.
            ti.sync()
            self.tree.destroy()
            self.tree = None
