"""Tests run Taichi in f64 on the CPU in this process (one precision per process); f32 runs go through the
CLI in a child process."""

import contextlib
import os
import shutil
import signal
import subprocess
import sys

import pytest

os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")
# NumPy's OpenBLAS starts a thread a CPU and lets them spin-wait after every call: each worker here has its share
# of the CPUs (as Taichi's threads below), so one BLAS thread, here and in every command the tests start (set before
# NumPy loads; the checker's sandboxed child has a clean environment of its own)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# A shell's background job (how CI runners and scripts often start the suite) begins with Ctrl-C ignored, and its
# children inherit that: a Python child then installs no KeyboardInterrupt handler, and the tests of what Ctrl-C
# does would see a program that cannot be interrupted. A Python handler here becomes the default in each child.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)
# every check this test process starts (also through the CLI) carries this tag, so that leftover_checks() sees
# only this worker's checks, never a parallel worker's that are still running
CHECK_GROUP = f"pytest{os.getpid()}-"
os.environ["BIYON_CHECK_GROUP"] = CHECK_GROUP
# a message that misses a value raises, here and in every command the tests start (exercises/checker/texts.py)
os.environ["BIYON_STRICT_TEXTS"] = "1"

from sim import build, runtime  # noqa: E402
from sim.methods import REGISTRY  # noqa: E402

# the suite compiles many small scenes, cold after every change to a kernel: Taichi's optimiser off (sim/runtime.py),
# here and in every command the tests start (they inherit it), except the newcomer's (tests/test_newcomer.py)
os.environ[runtime.FAST_COMPILE] = "1"


def _threads_a_worker():
    """Taichi's CPU threads for each of pytest-xdist's workers: the CPUs shared out among them, at least one. The
    lanes' flow (sim/step/lanes.py) has threads spin-waiting on each other; with more threads than CPUs across the
    workers, a spinning thread waits on a neighbour that is not running, and a drape took several times as long
    as on one thread (docs/testing.md). Tests of the flow's sharing start a child with threads of its own."""
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, cpus // workers)


if os.environ.get("PYTEST_XDIST_WORKER"):  # here and in every command the tests start (they inherit it)
    os.environ["TI_CPU_MAX_NUM_THREADS"] = str(_threads_a_worker())
runtime.init("cpu", "f64")


def _trees():
    import taichi as ti

    return ti.lang.impl.get_runtime().prog.get_snode_tree_size()


_fresh = {"module": None}  # the module of the test before


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item):
    """Each test that builds fields meets Taichi as a new process does. Taichi's offline cache key of a kernel holds
    the ids of the fields it touches, and those count every field the process made before: a scene built after
    other tests' scenes (on a worker whose history the scheduling decides) compiles cold, one built first is found
    in the cache. So Taichi starts afresh before a test once fields were made since its last start (writing what it
    compiled to the cache, which the other workers' next starts read). A module that keeps a Taichi object across
    its tests (a GGUI window) says so with KEEPS_TAICHI, and starts afresh only when it begins."""
    module = item.module
    same = _fresh["module"] is module and getattr(module, "KEEPS_TAICHI", False)
    _fresh["module"] = module
    if runtime.current()["arch"] is None:  # a test shut it down
        runtime.init("cpu", "f64")
    elif not same and _trees():  # a fresh Taichi has no field tree
        runtime.shutdown()
        runtime.init("cpu", "f64")


# the order of accuracy each integrator must show (its formula's, not the code's): from the registry
EXPECTED_ORDER = {m.name: m.order for m in REGISTRY}


# The modules that hold the longest tests (over about 15 s), with their rough worker-seconds in a fresh clone's
# run (the junit's sums at 36140e0): the order's only input, so that each worker starts with its share of them.
LONG = {
    "test_lanes.py": 190, "test_newcomer.py": 155, "test_charts.py": 150, "test_window.py": 85, "test_meter.py": 80,
    "test_report.py": 65, "test_render.py": 60, "test_replay.py": 35, "test_contact.py": 25, "test_bench.py": 25,
    "test_teach_window.py": 20,
}  # fmt: skip


@pytest.hookimpl(trylast=True)  # after -m and -k have deselected: the runs are cut from what runs
def pytest_collection_modifyitems(config, items):
    """pytest-xdist's work stealing deals each of W workers a run of the list (the first len/W tests, the next,
    ...) and then moves tests from the end of a worker's run to an idle one. So each run starts with its share of
    the long modules (the longest first, each to the least loaded run) and goes on with its share of the others,
    in their order: no worker is left with a long test at the end, and none runs them all one after another."""
    workers = max(1, int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1")))
    modules = {}
    for item in items:
        modules.setdefault(os.path.basename(str(item.fspath)), []).append(item)
    runs, load = [[] for _ in range(workers)], [0] * workers
    for name in sorted((n for n in modules if n in LONG), key=lambda n: -LONG[n]):
        k = load.index(min(load))
        runs[k] += modules[name]
        load[k] += LONG[name]
    rest = [item for name, group in modules.items() if name not in LONG for item in group]
    left = len(items)
    for k, run in enumerate(runs):
        size = left // (workers - k)  # the length of the k-th worker's run, as the scheduler cuts them
        take = max(0, size - len(run))
        run += rest[:take]
        rest = rest[take:]
        left -= len(run)
    runs[-1] += rest
    items[:] = [item for run in runs for item in run]


# BIYON_TIMELINE=FILE: each test's worker, end time and CPU seconds so far appended there (where a run's wall
# time goes: docs/testing.md)
TIMELINE = os.environ.get("BIYON_TIMELINE")


def pytest_runtest_logfinish(nodeid, location):
    if TIMELINE:
        import time

        worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
        cpu = os.times()  # the worker's CPU seconds, its own and its finished children's
        with open(TIMELINE, "a") as fh:
            fh.write(f"{worker} {time.time():.3f} {nodeid} {cpu[0] + cpu[1]:.2f} {cpu[2] + cpu[3]:.2f}\n")


def tier(values, fast, spread=False):
    """Parametrize over `values`; those not in `fast` run only in the whole suite (marked slow), so that the
    everyday tier (-m "not slow") keeps one representative of each kind. spread: each value is a tuple of several
    arguments."""
    out = []
    for v in values:
        if v in fast:
            out.append(v)
        else:
            out.append(pytest.param(*(v if spread else (v,)), marks=pytest.mark.slow))
    return out


def per_task(tasks, fast):
    """tier() of one case on several tasks: the whole suite runs it on the last (the longest chain, or the net)
    and on those in `fast`, the everyday tier on those in `fast`; BIYON_EVERY_TASK=1 on every task."""
    from mutants import EVERY_TASK

    kept = set(tasks) if EVERY_TASK else {max(tasks)} | set(fast)
    return tier([t for t in tasks if t in kept], fast)


ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def scene(task, schedule=None, **settings):
    """A scene of `task` with settings overridden (values as strings or numbers), f64 on the CPU; with
    `schedule`, on the per-knot layout with that schedule (sim/step/plan.py) instead of the planned path."""
    from sim.facade.scene import Scene
    from sim.step import plan as plans

    raw = {k: v for k, v in settings.items()}
    raw.update(precision="f64", arch="cpu")
    cfg = build(str(task), settings=raw)
    return Scene(cfg, plans.forced(cfg, plans.KNOTS, schedule) if schedule else None)


def biyon(*args, timeout=300, env=None):
    """Run the CLI in a child process; returns CompletedProcess with text stdout/stderr."""
    env = dict(env or os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
    return subprocess.run(
        [sys.executable, "-m", "app", *args], cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout
    )


def shared_folder(tmp_path_factory, name, fill):
    """A folder that every worker of this run shares, filled once by `fill(folder)`: the first worker to ask fills
    it while any other waits on its lock, then reads what it left. A module fixture runs once a worker (pytest-xdist
    spreads a module's tests), which for a chart's minutes of work doubles them."""
    import fcntl

    root = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        root = root.parent  # the run's temp root, above each worker's own
    folder = root / name
    with open(root / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (folder / ".filled").exists():
            folder.mkdir(exist_ok=True)
            fill(folder)  # raises on failure: then the next worker tries again, and fails the same way
            (folder / ".filled").touch()
    return folder


_RUN = {}  # this run's tmp_path_factory (the session fixture below), for checked()


@pytest.fixture(scope="session", autouse=True)
def _the_runs_temp(tmp_path_factory):
    _RUN["temp"] = tmp_path_factory


def checked(task, path):
    """check(task, path) in this process, once a run for each task and text: tests that check the same text (a
    corpus mutant and a hint's, a class's file and a shrink's) share one check, read back from the run's temp
    folder. A check is a function of the task and the text (its seed follows the text, its messages name no path:
    test_shrink's ten checks of one file hold that). A test of timeouts, seeds or repeated checks calls check()."""
    import hashlib
    import json

    from exercises.checker import check

    with open(path, "rb") as fh:
        text = fh.read()
    key = hashlib.sha256(f"{task}\n".encode() + text).hexdigest()[:20]

    def fill(folder):
        with open(folder / "result.json", "w", encoding="utf-8") as fh:
            json.dump(check(task, str(path)), fh)

    with open(shared_folder(_RUN["temp"], f"check-{key}", fill) / "result.json", encoding="utf-8") as fh:
        return json.load(fh)


def folder_flags():
    """What a class check needs here: nothing with bubblewrap, --no-sandbox without it (a folder is refused)."""
    from exercises.checker.sandbox import sandbox_kind

    return [] if sandbox_kind() == "bwrap" else ["--no-sandbox"]


def start_xvfb(size="1280x800x24"):
    """A private Xvfb screen on a display number that Xvfb picks itself (safe with parallel workers); returns
    (process, ":N"), or (None, why)."""
    import select
    import shutil

    if shutil.which("Xvfb") is None:
        return None, "no Xvfb (scripts/setup.sh installs it)"
    read, write = os.pipe()
    proc = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write), "-screen", "0", size],
        pass_fds=(write,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write)
    text = b""
    while not text.endswith(b"\n") and select.select([read], [], [], 10)[0]:
        chunk = os.read(read, 16)
        if not chunk:
            break
        text += chunk
    os.close(read)
    if not text.strip().isdigit():
        proc.kill()
        return None, "Xvfb did not start"
    return proc, f":{text.strip().decode()}"


@pytest.fixture(scope="module")
def display():
    """A private Xvfb screen (so a desktop's real DISPLAY is never touched)."""
    proc, where = start_xvfb()
    if proc is None:
        pytest.skip(where)
    yield where
    proc.terminate()
    proc.wait(timeout=10)


@pytest.fixture
def make_scene():
    return scene


def leftover_checks():
    """PIDs of processes that still carry a checker run's token in their environment (nothing should)."""
    found = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                with open(f"/proc/{pid}/environ", "rb") as fh:
                    if f"BIYON_CHECK_RUN={CHECK_GROUP}".encode() in fh.read():
                        found.append(int(pid))
            except OSError:
                continue
    return found


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@contextlib.contextmanager
def browser_page(width, height):
    """A page of Debian's Chromium (Playwright drives it; no browser download) that records the page's errors and
    every URL it asks for; on leaving, asserts that it logged no error and asked for nothing but file: and data:."""
    playwright = pytest.importorskip("playwright.sync_api", reason="playwright is in the test extras")
    errors, urls = [], []
    with playwright.sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=CHROMIUM, args=["--no-sandbox", "--disable-gpu", "--disable-background-networking"]
        )
        page = browser.new_page(viewport={"width": width, "height": height})
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("request", lambda r: urls.append(r.url))
        yield page
        browser.close()
    assert errors == []
    assert all(u.startswith(("file:", "data:")) for u in urls), urls
