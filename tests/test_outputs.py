"""Every writer as a user meets it (`biyon` in a child process): into a mount point, onto a full disk, killed with
SIGKILL at a random moment, interrupted with SIGTERM or SIGINT (app/files/, docs/files.md).

The mount points are tmpfs, which needs root (or sudo without a password, as on CI's runners); where mounting is
refused those tests are skipped, saying so. The random moments come from one seed a test, printed on failure."""

import contextlib
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import uuid
import zipfile

import pytest
from conftest import CHECK_GROUP, ROOT, folder_flags, tier

from app.files.leftovers import STAGING

SOLUTION = os.path.join(ROOT, "exercises", "solutions", "task4.py")
TAG = "BIYON_TEST_OURS"  # every process a command here starts inherits it (the sandboxed ones carry CHECK_GROUP)


@contextlib.contextmanager
def tmpfs(path, size):
    """A tmpfs of `size` mounted on `path` for the block; skips the test where mounting is refused."""
    os.makedirs(path, exist_ok=True)
    sudo = [] if os.geteuid() == 0 else ["sudo", "-n"]
    r = subprocess.run([*sudo, "mount", "-t", "tmpfs", "-o", f"size={size},mode=1777", "tmpfs", str(path)],
                       capture_output=True, text=True)  # fmt: skip
    if r.returncode != 0:
        pytest.skip(f"mounting a tmpfs was refused ({(r.stderr or r.stdout).strip()[:120]}): needs root or sudo -n")
    try:
        yield str(path)
    finally:
        if subprocess.run([*sudo, "umount", str(path)], capture_output=True).returncode != 0:
            subprocess.run([*sudo, "umount", "-l", str(path)], capture_output=True)


def fill(mount, leave=0):
    """Fill the filesystem at `mount` until `leave` bytes are free (0: until the first ENOSPC)."""
    st = os.statvfs(mount)
    want = max(st.f_bavail * st.f_frsize - leave, 0)
    with open(os.path.join(mount, "fill"), "wb") as fh:
        block = b"\0" * 4096
        try:
            while want > 0:
                want -= fh.write(block[: min(len(block), want)] if leave else block)
                fh.flush()
        except OSError:
            pass  # the disk is full


def command(tmp, *args, temp=None, tag=None, site=None):
    """Start `biyon ARGS` in `tmp` with TMPDIR=`temp` and this test's tag (and `site`, a folder whose
    sitecustomize.py runs first); returns the Popen."""
    env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0", PYTHONPATH=os.pathsep.join(filter(None, [site, ROOT])))
    if temp:
        env["TMPDIR"] = str(temp)
    if tag:
        env[TAG] = tag
    return subprocess.Popen([sys.executable, "-m", "app", *map(str, args)], cwd=tmp, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip


def run(tmp, *args, temp=None, timeout=300):
    proc = command(tmp, *args, temp=temp)
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def a_class(tmp, stuck=False):
    """A class folder: a correct task-4 file, and with `stuck` a second that loops until it is killed."""
    folder = os.path.join(tmp, "class")
    os.makedirs(folder, exist_ok=True)
    shutil.copy(SOLUTION, os.path.join(folder, "a.py"))
    if stuck:
        with open(os.path.join(folder, "b.py"), "w") as fh:
            fh.write("while True:\n    pass\n")
    return folder


# name: (argv with OUT for the output folder, the names it writes there)
WRITERS = {
    "render --all": (["render", "--all", "--frames", "3", "--out", "OUT"], [f"task{t}.gif" for t in range(1, 9)]),
    "render --format mp4,png": (
        ["render", "--task", "3", "--frames", "10", "--format", "mp4,png", "--out", "OUT"],
        ["task3", "task3.mp4"],
    ),
    "trace": (["trace", "--task", "6", "--frames", "10", "--out", "OUT/t.npz"], ["t.npz"]),
    "check DIR --html": (
        ["check", "4", "CLASS", "--out", "OUT", "--html", "--lang", "en"],
        ["a.json", "grades.csv", "report.html", "summary.csv"],
    ),
    "bench --json": (["bench", "--scene", "net", "--sizes", "2", "--json", "OUT/b.json"], ["b.json"]),
}


def argv_for(name, tmp, out):
    args, names = WRITERS[name]
    args = [a.replace("OUT", str(out)) for a in args]
    if name.startswith("check"):
        args = [a_class(tmp) if a == "CLASS" else a for a in args] + folder_flags()
    return args, names


def visible(folder):
    return sorted(os.listdir(folder))


def stagings(folder):
    return sorted(n for n in os.listdir(folder) if n.startswith(STAGING)) if os.path.isdir(folder) else []


@pytest.mark.parametrize("name", tier(list(WRITERS), fast=["trace"]))
def test_a_writer_writes_into_a_mount_point_itself(tmp_path, name):
    """A container volume, a USB drive's root: the output folder is the mount point, its parent another disk."""
    temp = tmp_path / "tmp"
    temp.mkdir()
    with tmpfs(tmp_path / "mnt", "32m") as mnt:
        args, names = argv_for(name, tmp_path, mnt)
        code, _, err = run(tmp_path, *args, temp=temp)
        assert code == 0, err
        assert visible(mnt) == names, err  # nothing else there: no staging left
        assert os.listdir(temp) == [], "nothing of ours stays in TMPDIR"


@pytest.mark.parametrize("name", tier(list(WRITERS), fast=["trace"]))
def test_a_full_disk_is_named_and_nothing_is_written(tmp_path, name):
    temp = tmp_path / "tmp"
    temp.mkdir()
    with tmpfs(tmp_path / "mnt", "1m") as mnt:
        fill(mnt)
        args, _ = argv_for(name, tmp_path, mnt)
        code, _, err = run(tmp_path, *args, temp=temp)
        assert code == 2, err
        assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
        assert f"the disk mounted at {mnt!r} is full" in err and "allowed" in err, err
        assert visible(mnt) == ["fill"]
        assert os.listdir(temp) == []


@pytest.mark.parametrize(
    "args", tier([("render", "--task", "6", "--frames", "60", "--format", "mp4,png"), ("trace", "--task", "8",
                  "--frames", "60")], fast=[], spread=False)
)  # fmt: skip
def test_a_disk_that_fills_during_the_write_is_named_and_nothing_is_written(tmp_path, args):
    """96 KB free: past the check before the work, and too little for the output (PNG frames, a task-8 trace)."""
    temp = tmp_path / "tmp"
    temp.mkdir()
    with tmpfs(tmp_path / "mnt", "1m") as mnt:
        fill(mnt, leave=96 * 1024)
        out = ["--out", mnt] if args[0] == "render" else ["--out", os.path.join(mnt, "t.npz")]
        code, _, err = run(tmp_path, *args, *out, temp=temp)
        assert code == 2, err
        assert "No space left on device" in err and f"the disk mounted at {mnt!r} is full" in err, err
        assert "nothing written" in err and len(err.strip().splitlines()) == 1, err
        assert visible(mnt) == ["fill"]
        assert os.listdir(temp) == []


def whole(path):
    """Whether an output file is whole: it opens as its kind and ends where that kind ends."""
    ext = os.path.splitext(path)[1]
    with open(path, "rb") as fh:
        data = fh.read()
    if ext == ".gif":
        return data.startswith(b"GIF8") and data.endswith(b"\x3b")
    if ext == ".png":
        return data.startswith(b"\x89PNG") and data.endswith(b"IEND\xaeB`\x82")
    if ext == ".npz":
        with zipfile.ZipFile(path) as zf:
            return zf.testzip() is None
    if ext == ".json":
        import json

        json.loads(data)
        return True
    if ext == ".csv":
        return data.endswith(b"\n") and data.count(b"\n") >= 2
    if ext == ".html":
        return data.rstrip().endswith(b"</html>")
    raise AssertionError(path)


def snapshot(folder):
    out = {}
    for base, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(base, name)
            with open(path, "rb") as fh:
                out[os.path.relpath(path, folder)] = fh.read()
    return out


KILLED = {  # a first run; the killed runs' settings (the same names, other contents); how long the write may last
    "render": (
        ["render", "--task", "3", "--frames", "20", "--format", "gif,png", "--out", "OUT"],
        ["--size", "320x240"],
        0.5,
    ),
    "trace": (["trace", "--task", "8", "--frames", "20", "--out", "OUT/t.npz"], ["--frames", "30"], 0.05),
    "check DIR": (["check", "4", "CLASS", "--out", "OUT", "--html", "--lang", "en"], [], 3.0),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", list(KILLED))
def test_kill_9_at_a_random_moment_leaves_old_or_new_and_the_next_run_sweeps(tmp_path, name):
    """Three kill -9s, each at a random moment of the write (once its staging is there, or at a random time where it
    is not seen in time): every output the old one or a whole new one, never half; then a run that ends sweeps what
    the killed ones left, in one line."""
    seed = random.randrange(1 << 30)
    rnd = random.Random(seed)
    out, temp = tmp_path / "out", tmp_path / "tmp"
    temp.mkdir()
    first, more, span = KILLED[name]
    args = [a.replace("OUT", str(out)) for a in first]
    if name.startswith("check"):
        folder = a_class(tmp_path)
        shutil.copy(SOLUTION, os.path.join(folder, "c.py"))  # two checks: the write comes a second or two in
        args = [folder if a == "CLASS" else a for a in args] + folder_flags()
    code, _, err = run(tmp_path, *args, temp=temp)
    assert code == 0, err
    old = snapshot(out)
    left = []
    for attempt in range(8):  # three at random moments; then, until one has landed in the write, at its start
        if attempt >= 3 and (left or name == "trace"):
            break
        proc = command(tmp_path, *args, *more, temp=temp)
        start, delay = time.perf_counter(), rnd.uniform(0.0, span) if attempt < 3 else 0.0
        seen = None
        while proc.poll() is None and time.perf_counter() - start < 120:
            if seen is None and stagings(out):
                seen = time.perf_counter()
            if seen is not None and time.perf_counter() - seen >= delay:
                break
            time.sleep(0.002)
        proc.kill()
        proc.communicate()
        now = snapshot(out)
        names = {k for k in now if not k.startswith(STAGING)}
        assert names == set(old), (seed, attempt, sorted(names ^ set(old)))
        for rel in names:
            assert now[rel] == old[rel] or whole(os.path.join(out, rel)), (seed, attempt, rel)
        left += stagings(out)
    code, _, err = run(tmp_path, *args, temp=temp)
    assert code == 0, err
    assert stagings(out) == []
    assert os.listdir(temp) == [], "the killed runs' temporary folders are swept too"
    if left:
        sweeps = [line for line in err.splitlines() if "removed what a run that ended left in" in line]
        assert len(sweeps) == 1 and STAGING in sweeps[0], (seed, err)
    if name != "trace":  # its write lasts milliseconds: a kill often comes after it
        assert left, f"seed {seed}: no kill came during the write"


@pytest.mark.slow
def test_a_live_runs_staging_is_never_swept(tmp_path):
    """A class check still running keeps its staging while another command writes into the same folder."""
    out = tmp_path / "out"
    folder = a_class(tmp_path, stuck=True)
    proc = command(tmp_path, "check", "4", folder, "--out", out, "--lang", "en", *folder_flags())
    try:
        deadline = time.time() + 60
        while not stagings(out):
            assert proc.poll() is None and time.time() < deadline, proc.communicate()
            time.sleep(0.05)
        live = stagings(out)
        code, _, err = run(tmp_path, "trace", "--task", "1", "--frames", "2", "--out", out / "t.npz")
        assert code == 0 and "removed" not in err, err
        assert stagings(out) == live
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=60)
    assert proc.returncode == 143
    assert stagings(out) == [] and not (out / "summary.csv").exists()


def ours(tag):
    """PIDs of live processes that carry `tag` (or a check of this test process, sandboxed) in their environment."""
    found = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                with open(f"/proc/{pid}/environ", "rb") as fh:
                    env = fh.read()
            except OSError:
                continue
            if f"{TAG}={tag}".encode() in env or f"BIYON_CHECK_RUN={CHECK_GROUP}".encode() in env:
                found.append(int(pid))
    return found


INTERRUPTED = {  # each starts children of some kind, or a window, or both
    "render --all": ["render", "--all", "--frames", "30", "--format", "gif,png", "--out", "OUT"],
    "render --solution": ["render", "--task", "4", "--solution", SOLUTION, "--frames", "120", "--out", "OUT"],
    "trace": ["trace", "--task", "8", "--frames", "120", "--out", "OUT/t.npz"],
    "check DIR": ["check", "4", "CLASS", "--out", "OUT", "--html", "--lang", "en"],
    "bench": ["bench", "--scene", "net", "--sizes", "2,4", "--json", "OUT/b.json"],
}


def left_after(tag, seconds=1.0):
    """Our processes still alive `seconds` after the parent's exit (none, when they end with it)."""
    gone = time.perf_counter()
    while ours(tag) and time.perf_counter() - gone < seconds:
        time.sleep(0.01)
    return ours(tag)


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
@pytest.mark.parametrize("name", list(INTERRUPTED))
def test_an_interrupt_at_a_random_moment_leaves_nothing_in_tmpdir_and_no_process(tmp_path, name, sig):
    """The signal to the parent alone (not its group, as a terminal's Ctrl-C would be): within 1 s of the parent's
    exit no process of ours is alive, and TMPDIR holds nothing of ours."""
    seed = random.randrange(1 << 30)
    wait = random.Random(seed).uniform(0.2, 4.0)  # from Python's start and the imports to the work's middle
    temp, out, tag = tmp_path / "tmp", tmp_path / "out", uuid.uuid4().hex
    temp.mkdir()
    args = [a.replace("OUT", str(out)) for a in INTERRUPTED[name]]
    if name.startswith("check"):
        args = [a_class(tmp_path, stuck=True) if a == "CLASS" else a for a in args] + folder_flags()
    proc = command(tmp_path, *args, temp=temp, tag=tag)
    time.sleep(wait)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    assert left_after(tag) == [], (seed, wait, err)
    # 143 or 130 from our handler; -15 when SIGTERM came before Python had installed it (its default: the end)
    allowed = (0, 130) if sig == signal.SIGINT else (0, 143, -signal.SIGTERM)
    assert proc.returncode in allowed, (seed, wait, err)
    assert "Traceback" not in err, (seed, wait, err)
    assert os.listdir(temp) == [], (seed, wait, os.listdir(temp))
    assert stagings(out) == []


FIRST_FRAME_CHILD = """
import os, signal
import numpy.lib
from app.args import on_interrupt
from app.draw.gui import frame_rgb, open_window
from sim import runtime
runtime.init("cpu", "f64")
signal.signal(signal.SIGTERM, on_interrupt)  # biyon's own: SIGTERM raises, and the way out cleans up
try:
    window = open_window("first frame", (64, 64), show=False)
except RuntimeError as exc:
    print("no-vulkan", exc)
    os._exit(0)


class AtTheFirstArray(numpy.lib.NumpyVersion):  # pybind11 runs this inside its call_once, on its first array
    def __init__(self, version):
        os.kill(os.getpid(), signal.SIGTERM)  # handled at the next line of Python: in there
        super().__init__(version)


numpy.lib.NumpyVersion = AtTheFirstArray
try:
    frame_rgb(window)
except KeyboardInterrupt:
    print("interrupted")
    os._exit(143)
print("not interrupted")
os._exit(0)
"""


def test_a_sigterm_while_the_first_frame_is_read_exits_143_not_abort(tmp_path):
    """A render's first frame read readies pybind11's NumPy API inside a std::call_once: a SIGTERM handled there
    threw through pthread_once and aborted the process (SIGABRT, nothing on stderr; a random-moment run of
    `render --solution` met it). The moment made certain: the signal arrives inside that call_once."""
    run = subprocess.run([sys.executable, "-c", FIRST_FRAME_CHILD], cwd=tmp_path, env=dict(os.environ, PYTHONPATH=ROOT),
                         capture_output=True, text=True, timeout=120)  # fmt: skip
    if "no-vulkan" in run.stdout:
        pytest.skip(f"no Vulkan for GGUI here: {run.stdout.strip()}")
    assert run.returncode == 143 and "interrupted" in run.stdout, (run.returncode, run.stdout, run.stderr[-2000:])


# sitecustomize.py for the tests below: __WHEN__ runs as Taichi's import reaches the module __AT__
AT_AN_IMPORT = """
import os, signal, sys


class At:
    def find_spec(self, name, path=None, target=None):
        if name == __AT__:
            sys.meta_path.remove(self)
            when()


def when():
    __WHEN__


sys.meta_path.insert(0, At())
"""

# pybind11's module init (PYBIND11_CATCH_INIT_EXCEPTIONS), as taichi_python's met a SIGTERM in it: the handler's
# exception, raised in Python code that the init called, comes out as ImportError("initialization failed") from it
IN_A_NATIVE_INIT = """try:
        os.kill(os.getpid(), signal.SIGTERM)  # handled at the next line of Python: in the init
        sum(range(10))
    except BaseException as exc:
        raise ImportError("initialization failed") from exc"""

# the garbage collector runs a finalizer at any line; Python prints an exception raised in it and runs on
IN_A_FINALIZER = """class Finalized:
        def __del__(self):
            os.kill(os.getpid(), signal.SIGTERM)  # handled at the next line of Python: in __del__
            sum(range(10))

    Finalized()"""


# a weakref's callback is the same (importlib's own module locks have one: a run by hand lost its kill there)
IN_A_WEAKREF_CALLBACK = """import weakref

    class Watched:
        pass

    def callback(ref):
        os.kill(os.getpid(), signal.SIGTERM)  # handled at the next line of Python: in the callback
        sum(range(10))

    watched = Watched()
    ref = weakref.ref(watched, callback)
    del watched"""

HIDDEN = {"wrapped by a native module's init": ("taichi._lib.core.taichi_python", IN_A_NATIVE_INIT),
          "inside a finalizer": ("taichi._lib", IN_A_FINALIZER),
          "inside a weakref callback": ("taichi._lib", IN_A_WEAKREF_CALLBACK)}  # fmt: skip


@pytest.mark.parametrize("at,when", list(HIDDEN.values()), ids=list(HIDDEN))
def test_a_sigterm_that_python_would_hide_still_exits_143(tmp_path, at, when):
    """A SIGTERM handled where the exception it raises is not the one that arrives at the command: a native
    module's init wraps it (the random-moment run of `render --solution` met one: exit 1 and a traceback), a
    finalizer or a weakref callback can only print it (exit 0: the kill lost). Each way: exit 143, one line,
    nothing left behind."""
    site = tmp_path / "site"
    site.mkdir()
    (site / "sitecustomize.py").write_text(AT_AN_IMPORT.replace("__AT__", repr(at)).replace("__WHEN__", when))
    temp, out = tmp_path / "tmp", tmp_path / "out"
    temp.mkdir()
    args = ["render", "--task", "4", "--solution", SOLUTION, "--frames", "120", "--out", str(out)]
    proc = command(tmp_path, *args, temp=temp, site=str(site))
    _, err = proc.communicate(timeout=240)
    assert proc.returncode == 143, err[-3000:]
    assert "Traceback" not in err and "Exception ignored" not in err, err[-3000:]
    assert "interrupted" in err and os.listdir(temp) == [] and not out.exists(), (err, os.listdir(temp))


def test_a_signal_in_importlibs_own_code_is_acted_on_after_it():
    """Raised between importlib's acquire of the import lock and its `with`, the handler's exception leaves the
    lock held, and the next import of any other thread waits for ever (a random-moment SIGTERM left `render
    --solution` joining its live child's starter, stuck in find_spec). There the handler sends the signal again,
    to be acted on past importlib's code; in the command's own code it raises."""
    from app.args import Terminated, on_interrupt

    frames = []

    class Look:
        def find_spec(self, name, path=None, target=None):
            frames.append(sys._getframe(1))  # importlib's _find_spec, the import lock held

    sys.meta_path.insert(0, Look())
    try:
        with contextlib.suppress(ImportError):
            __import__("biyon_no_such_module")
    finally:
        sys.meta_path[:] = [f for f in sys.meta_path if not isinstance(f, Look)]
    assert frames and frames[0].f_code.co_filename.startswith("<frozen importlib"), frames
    sent = []
    old = signal.signal(signal.SIGTERM, lambda num, frame: sent.append(num))
    try:
        try:
            on_interrupt(signal.SIGTERM, frames[0])  # does not raise: sends it again
        except KeyboardInterrupt:
            pytest.fail("raised inside importlib's code")  # a failure, not the end of the whole run
        for _ in range(100):  # the re-sent signal is taken by this process's handler at a line of Python
            if sent:
                break
            time.sleep(0.01)
    finally:
        signal.signal(signal.SIGTERM, old)
    assert sent == [signal.SIGTERM]
    with pytest.raises(Terminated):
        on_interrupt(signal.SIGTERM, sys._getframe())


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_the_live_window_and_its_children_end_with_an_interrupt(tmp_path, display, sig):
    """`biyon demo --solution` on a private screen: the file's live child and its background verdict are gone
    within 1 s of the window's exit, and TMPDIR (imgui.ini's folder among them) holds nothing of ours."""
    seed = random.randrange(1 << 30)
    wait = random.Random(seed).uniform(3.0, 8.0)  # the window is up, the child loaded, the verdict running
    temp, tag = tmp_path / "tmp", uuid.uuid4().hex
    temp.mkdir()
    env = dict(os.environ, DISPLAY=display, TMPDIR=str(temp), ENABLE_TAICHI_HEADER_PRINT="0", PYTHONPATH=ROOT)
    env[TAG] = tag
    argv = [sys.executable, "-m", "app", "demo", "--task", "4", "--solution", SOLUTION]
    proc = subprocess.Popen(argv, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(wait)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    assert left_after(tag) == [], (seed, wait, err)
    assert proc.returncode == (130 if sig == signal.SIGINT else 143), (seed, wait, err)
    assert os.listdir(temp) == [] and not (tmp_path / "imgui.ini").exists(), os.listdir(temp)


@pytest.mark.parametrize(
    "args,code",
    [
        (("trace", "--task", "8", "--set", "k=1e6", "--frames", "60", "--out", "o.npz"), 3),  # a divergence
        (("trace", "--task", "8", "--set", "k=abc", "--out", "o.npz"), 2),  # bad input
    ],
)
def test_a_divergence_or_bad_input_leaves_nothing_in_tmpdir(tmp_path, args, code):
    temp = tmp_path / "tmp"
    temp.mkdir()
    got, _, err = run(tmp_path, *args, temp=temp)
    assert got == code, err
    assert os.listdir(temp) == [] and visible(tmp_path) == ["tmp"]


@pytest.mark.parametrize(
    "args,says",
    [
        (("demo", "--solution", "d"), "--solution: '{tmp}/d' is a folder, not a file; allowed: a student's .py file"),
        (("render", "--task", "4", "--solution", "no.py"), "--solution: '{tmp}/no.py' does not exist; allowed"),
        (("render", "--task", "4", "--out", "f.txt"), "--out: 'f.txt' is a file, not a folder; allowed: a folder"),
        (("trace", "--task", "4", "--out", "d.npz"), "--out: 'd.npz' is a folder; allowed: a file name"),
        (("check", "4", "/dev/null"), "file: '/dev/null' is a device or pipe, not a file; allowed: a .py file"),
    ],
)
def test_a_message_names_what_is_there(tmp_path, args, says):
    """A folder where a file was asked for, a file where a folder was, a missing file, a device: one line each."""
    (tmp_path / "d").mkdir()
    (tmp_path / "d.npz").mkdir()
    (tmp_path / "f.txt").write_text("notes\n")
    code, _, err = run(tmp_path, *args)
    assert code == 2 and says.format(tmp=tmp_path) in err and len(err.strip().splitlines()) == 1, err


def test_a_lock_that_a_killed_run_left_in_taichis_cache_is_cleared(tmp_path):
    """A run killed while Taichi read or wrote its offline cache leaves Taichi's own ticache.lock behind, and every
    later run failed that lock: it compiled cold and stored nothing (seen in the suite after the kill test above).
    The next biyon run clears such a lock (older than runtime.STALE_LOCK_S) and stores its kernels; a younger lock
    (another Taichi program's, mid-write) it leaves alone."""
    from sim import runtime

    cache = tmp_path / "cache"
    cache.mkdir()
    lock = cache / "ticache.lock"
    lock.touch()
    old = time.time() - 2 * runtime.STALE_LOCK_S
    os.utime(lock, (old, old))
    env = dict(os.environ, TI_OFFLINE_CACHE_FILE_PATH=str(cache), ENABLE_TAICHI_HEADER_PRINT="0")
    out = tmp_path / "t.npz"
    run = [sys.executable, "-m", "app", "trace", "--task", "4", "--frames", "2", "--arch", "cpu", "--out", str(out)]
    r = subprocess.run(run, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "Lock" not in r.stdout + r.stderr, (r.stdout + r.stderr)[-2000:]
    assert not lock.exists() and any(n.endswith(".tic") for n in os.listdir(cache)), os.listdir(cache)

    lock.touch()  # now: a lock another program holds
    r = subprocess.run(run, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert lock.exists()
