"""Every command fuzzed as a hostile but fair user would: bad settings, TOML files, output paths, extreme numbers.
Each case asserts the exit code, one line that names what is allowed, no traceback, and the folder unchanged.
Most run `biyon` in this process (fast); the interrupt cases run it as a child and kill it."""

import contextlib
import hashlib
import io
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest
from conftest import ROOT, leftover_checks

from app.cli import main

NUMERIC = ["k", "c", "m", "dt", "l0", "spacing", "height", "drag", "turns", "stretch_limit"]
BAD_NUMBERS = ["abc", "inf", "nan", "1e308", "-1e308", ""]

CASES = []  # (id, argv, exit code)
for name in NUMERIC:
    task = "8" if name in ("spacing", "height") else ("2" if name == "turns" else "6")
    for value in BAD_NUMBERS:
        if (name, value) == ("height", "-1e308") or (name, value) == ("turns", "-1e308"):
            continue  # covered by +1e308; both out of range
        CASES.append((f"{name}={value}", ["trace", "--task", task, "--set", f"{name}={value}", "--out", "o.npz"], 2))
for key, value, task in [
    ("g", "0,1,2", "6"),
    ("g", "1e308,0", "6"),
    ("g", "x,y", "6"),
    ("g", "0,-9.8", "8"),
    ("points", "5", "6"),
    ("points", "1,2,3", "6"),
    ("points", "1e10,0", "6"),
    ("sphere", "0,0,1", "8"),
    ("sphere", "0,0,0,-1", "8"),
    ("sphere", "0,0,0,1", "6"),
    ("size", "1", "8"),
    ("size", "5000", "8"),
    ("size", "3x3x3", "8"),
    ("size", "axb", "8"),
    ("fixed", "100", "8"),
    ("fixed", "corners", "6"),
    ("fixed", "a,b", "6"),
    ("substeps", "0", "6"),
    ("substeps", "10001", "6"),
    ("substeps", "1.5", "6"),
    ("substeps", "often", "6"),
    ("springs", "diagonal", "8"),
    ("integrator", "leapfrog", "6"),
    ("damper", "sideways", "6"),
    ("scene", "cube", "6"),
    ("scene", "net", "6"),
    ("motion", "dance", "6"),
    ("links", "9", "6"),
    ("links", "-2", "6"),
    ("precision", "f16", "6"),
    ("arch", "tpu", "6"),
    ("nosuch", "1", "6"),
]:
    CASES.append(
        (f"{key}={value} task{task}", ["trace", "--task", task, "--set", f"{key}={value}", "--out", "o.npz"], 2)
    )
CASES += [
    ("no equals", ["trace", "--task", "6", "--set", "k", "--out", "o.npz"], 2),
    ("task 9", ["trace", "--task", "9", "--out", "o.npz"], 2),
    ("task superscript", ["trace", "--task", "²", "--out", "o.npz"], 2),
    ("arch cuda without cuda", ["trace", "--task", "6", "--arch", "cuda", "--out", "o.npz"], 2),
    ("trace out dir", ["trace", "--task", "6", "--out", "adir"], 2),
    ("trace out empty", ["trace", "--task", "6", "--out", ""], 2),
    ("trace out dot", ["trace", "--task", "6", "--out", "."], 2),
    ("trace out proc", ["trace", "--task", "6", "--out", "/proc/x.npz"], 2),
    ("trace out through a file", ["trace", "--task", "6", "--out", "f.txt/o.npz"], 2),
    ("trace out text file", ["trace", "--task", "6", "--out", "old.txt"], 2),
    ("trace out not ours", ["trace", "--task", "6", "--out", "notours.npz"], 2),
    ("trace out dev null", ["trace", "--task", "6", "--out", "/dev/null"], 2),
    ("trace out too long", ["trace", "--task", "6", "--out", "x" * 300 + ".npz"], 2),
    ("trace out under a file", ["trace", "--task", "6", "--out", "f.txt/new/o.npz"], 2),
    ("trace frames -1", ["trace", "--task", "6", "--frames", "-1", "--out", "o.npz"], 2),
    ("trace frames huge", ["trace", "--task", "6", "--frames", "99999999", "--out", "o.npz"], 2),
    ("render out through a file", ["render", "--task", "1", "--out", "f.txt/sub"], 2),
    ("render out empty", ["render", "--task", "1", "--out", ""], 2),
    ("render out proc", ["render", "--task", "1", "--out", "/proc/x"], 2),
    ("render png over a file", ["render", "--task", "1", "--format", "png", "--out", "out"], 2),
    ("render an unknown format", ["render", "--task", "1", "--format", "gif,avi", "--out", "out"], 2),
    ("render gif over text", ["render", "--task", "2", "--out", "out"], 2),
    ("render fps tiny", ["render", "--task", "1", "--fps", "0.001", "--out", "r"], 2),
    ("render fps nan", ["render", "--task", "1", "--fps", "nan", "--out", "r"], 2),
    ("render frames -1", ["render", "--task", "1", "--frames", "-1", "--out", "r"], 2),
    ("render size", ["render", "--task", "1", "--size", "99999x2", "--out", "r"], 2),
    ("render both", ["render", "--task", "1", "--all", "--out", "r"], 2),
    ("chart png is a folder", ["chart", "stability", "--quick", "--out", "m"], 2),
    ("chart out through a file", ["chart", "stability", "--quick", "--out", "f.txt/m"], 2),
    ("demo frames -1", ["demo", "--frames", "-1"], 2),
    ("demo stats under a file", ["demo", "--stats", "f.txt/new/s.json"], 2),
    ("demo stats over text", ["demo", "--stats", "old.txt"], 2),
    ("demo compare", ["demo", "--compare", "rk4"], 2),
    ("demo bad setting before the fallback", ["demo", "--set", "k=abc"], 2),
    ("bench sizes empty", ["bench", "--sizes", ""], 2),
    ("bench sizes word", ["bench", "--sizes", "ten"], 2),
    ("bench sizes 1", ["bench", "--sizes", "1"], 2),
    ("bench drape too large", ["bench", "--scene", "drape", "--sizes", "2000"], 2),
    ("bench json empty", ["bench", "--json", ""], 2),
    ("bench json dir", ["bench", "--json", "adir"], 2),
    ("bench json under a file", ["bench", "--json", "f.txt/new/b.json"], 2),
    ("bench json over text", ["bench", "--json", "old.txt"], 2),
    ("check task superscript", ["check", "²", "sub.py"], 2),
    ("check task 9", ["check", "9", "sub.py"], 2),
    ("check timeout 0", ["check", "4", "sub.py", "--timeout", "0"], 2),
    ("check timeout nan", ["check", "4", "sub.py", "--timeout", "nan"], 2),
    ("check timeout huge", ["check", "4", "sub.py", "--timeout", "1e9"], 2),
    ("check no file", ["check", "4", "nosuch.py"], 2),
    ("check not py", ["check", "4", "old.txt"], 2),
    ("check json over the submission", ["check", "4", "sub.py", "--json", "sub.py"], 2),
    ("check json dir", ["check", "4", "sub.py", "--json", "adir"], 2),
    ("check json under a file", ["check", "4", "sub.py", "--json", "f.txt/r.json"], 2),
    ("trace out under /dev", ["trace", "--task", "6", "--out", "/dev/shm/new/o.npz"], 2),
    ("check json over text", ["check", "4", "sub.py", "--json", "old.json"], 2),
    ("check out for one file", ["check", "4", "sub.py", "--out", "adir"], 2),
    ("check class results is a file", ["check", "4", "class", "--out", "f.txt"], 2),
    ("check class results through a file", ["check", "4", "class", "--out", "f.txt/r"], 2),
    ("check class json", ["check", "4", "class", "--json", "r.json"], 2),
    ("check class empty", ["check", "4", "adir"], 2),
    ("config not utf-8", ["trace", "--config", "latin1.toml", "--task", "6", "--out", "o.npz"], 2),
    ("config points int", ["trace", "--config", "points5.toml", "--task", "6", "--out", "o.npz"], 2),
    ("config points float", ["trace", "--config", "points55.toml", "--task", "6", "--out", "o.npz"], 2),
    ("config points bool", ["trace", "--config", "pointstrue.toml", "--task", "6", "--out", "o.npz"], 2),
    ("config k string", ["trace", "--config", "kstr.toml", "--task", "6", "--out", "o.npz"], 2),
    ("config unknown key", ["trace", "--config", "unknown.toml", "--task", "6", "--out", "o.npz"], 2),
    ("config syntax", ["trace", "--config", "syntax.toml", "--task", "6", "--out", "o.npz"], 2),
    ("config is a folder", ["trace", "--config", "adir", "--task", "6", "--out", "o.npz"], 2),
    ("config many points", ["trace", "--config", "many.toml", "--task", "6", "--out", "o.npz"], 2),
    (
        "diverges k",
        ["trace", "--task", "6", "--set", "k=1e12", "--precision", "f64", "--arch", "cpu", "--out", "o.npz"],
        3,
    ),
    (
        "diverges dt auto",
        [
            "trace",
            "--task",
            "6",
            "--dt",
            "3600",
            "--substeps",
            "auto",
            "--precision",
            "f64",
            "--arch",
            "cpu",
            "--out",
            "o.npz",
        ],
        3,
    ),  # fmt: skip
    (
        "diverges m c",
        [
            "trace",
            "--task",
            "6",
            "--set",
            "m=1e-12",
            "--set",
            "c=1e12",
            "--precision",
            "f64",
            "--arch",
            "cpu",
            "--out",
            "o.npz",
        ],
        3,
    ),  # fmt: skip
]


def _folder(tmp):
    """A folder as a hostile user leaves it: files of other kinds where outputs might go."""
    (tmp / "adir").mkdir()
    (tmp / "f.txt").write_text("not a folder\n")
    (tmp / "old.txt").write_text("my notes\n")
    (tmp / "old.json").write_text("my notes, not JSON\n")
    (tmp / "notours.npz").write_text("a text file that only looks like an output\n")
    (tmp / "m").mkdir()
    (tmp / "m" / "stability.png").mkdir()
    (tmp / "out").mkdir()
    (tmp / "out" / "task1").write_text("a file where the PNG frames go\n")
    (tmp / "out" / "task2.gif").write_text("not a GIF\n")
    (tmp / "class").mkdir()
    with open(os.path.join(ROOT, "exercises", "solutions", "task4.py")) as fh:
        (tmp / "class" / "a.py").write_text(fh.read())
    (tmp / "sub.py").write_text((tmp / "class" / "a.py").read_text())
    (tmp / "latin1.toml").write_bytes(b"k = 300 # caf\xe9\n")
    (tmp / "points5.toml").write_text("points = 5\n")
    (tmp / "points55.toml").write_text("points = 5.5\n")
    (tmp / "pointstrue.toml").write_text("points = true\n")
    (tmp / "kstr.toml").write_text('k = "stiff"\n')
    (tmp / "unknown.toml").write_text("colour = 3\n")
    (tmp / "syntax.toml").write_text("k = = 3\n")
    (tmp / "many.toml").write_text("points = [" + ",".join(["[0.0, 0.0]"] * 100001) + "]\n")


def _snapshot(tmp):
    out = {}
    for base, dirs, files in os.walk(tmp):
        for name in dirs + files:
            path = os.path.join(base, name)
            key = os.path.relpath(path, tmp)
            if os.path.isfile(path):
                with open(path, "rb") as fh:
                    out[key] = hashlib.sha1(fh.read()).hexdigest()
            else:
                out[key] = "dir"
    return out


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_fuzz_case(tmp_path, monkeypatch, case):
    _, argv, code = case
    _folder(tmp_path)
    before = _snapshot(tmp_path)
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.setenv("BIYON_SANDBOX", "none")  # no check runs past its arguments here
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            got = main(argv)
        except SystemExit as exc:  # argparse's own errors
            got = exc.code
    text = err.getvalue().strip()
    assert got == code, text
    assert "Traceback" not in text and len(text.splitlines()) == 1, text
    assert len(text) < 400, text
    if code == 2:
        assert "allowed" in text or "invalid choice" in text, text
    assert _snapshot(tmp_path) == before


def test_fuzz_suite_size():
    assert len(CASES) >= 100


STAGE_AND_DIE = textwrap.dedent(
    """
    import os, signal, sys
    sys.path.insert(0, {root!r})
    from app.files import staging
    out = sys.argv[1]
    stage = staging.Staged(out)
    for i in range(20):
        with open(stage.path(f"f{{i:02d}}.txt"), "w") as fh:
            fh.write("new")
    real = os.replace
    done = []
    after = int(sys.argv[2])
    def replace(a, b):  # the signal comes during the `after`-th rename
        done.append(b)
        if len(done) == after:
            os.kill(os.getpid(), signal.SIGTERM)
        real(a, b)
    staging.os.replace = replace
    stage.commit()
    """
)


@pytest.mark.slow
@pytest.mark.parametrize("after", [1, 5, 10, 20])
def test_an_interrupt_during_the_renames_leaves_the_new_set(tmp_path, after):
    """Once the renames have begun, held signals let them all finish: the new set, whole (the signal comes from
    inside the after-th rename, so there is no timing to race; before the commit the old set stays, which
    test_interrupted_render_leaves_the_old_set checks)."""
    out = tmp_path / "set"
    out.mkdir()
    for i in range(20):
        (out / f"f{i:02d}.txt").write_text("old")
    script = tmp_path / "stage.py"
    script.write_text(STAGE_AND_DIE.format(root=ROOT))
    r = subprocess.run([sys.executable, str(script), str(out), str(after)], capture_output=True, timeout=60)
    assert r.returncode == -signal.SIGTERM, r.stderr
    contents = {(out / f"f{i:02d}.txt").read_text() for i in range(20)}
    assert contents == {"new"}, contents
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".partial")] == []


@pytest.mark.slow
def test_interrupted_render_leaves_the_old_set(tmp_path):
    out = tmp_path / "media"
    env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
    cmd = [sys.executable, "-m", "app", "render", "--all", "--frames", "40", "--out", str(out)]
    first = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, timeout=300)
    assert first.returncode == 0, first.stderr
    assert not os.path.exists(tmp_path / "imgui.ini")  # GGUI's settings file stays out of the user's folder
    old = _snapshot(out)
    for wait in (2.0, 5.0):
        proc = subprocess.Popen(cmd[:6] + ["60"] + cmd[7:], cwd=tmp_path, env=env, stderr=subprocess.PIPE)
        time.sleep(wait)
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=120)
        now = _snapshot(out)
        assert now == old or set(now) == set(old), (wait, sorted(now))
        assert not os.path.exists(tmp_path / "imgui.ini")
    assert [p.name for p in tmp_path.iterdir() if "partial" in p.name] == []


@pytest.mark.slow
def test_ctrl_c_after_the_render_is_written_exits_130_and_keeps_the_new_set(tmp_path):
    """The outcome is decided once the set is in place: a Ctrl-C while Taichi and Python shut down exits 130 with
    one line and no traceback, and the new set stays."""
    out = tmp_path / "media"
    env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
    cmd = [sys.executable, "-m", "app", "render", "--all", "--frames", "6", "--out", str(out)]
    proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stderr=subprocess.PIPE, text=True)
    first = proc.stderr.readline()
    while first and not first.startswith("biyon render:"):
        first = proc.stderr.readline()
    proc.send_signal(signal.SIGINT)
    err = proc.stderr.read()
    proc.wait(timeout=60)
    assert "Traceback" not in err, err
    # 130 when the signal came in time (it does here: Taichi's teardown takes longer than the reader's reply);
    # 0 only if the process had already ended
    assert proc.returncode in (130, 0), err
    # the signal may land before main() returns (its own one line) or during the shutdown (the other)
    assert proc.returncode == 0 or len(err.strip().splitlines()) == 1 and "interrupted" in err, err
    assert sorted(os.listdir(out)) == [f"task{t}.gif" for t in range(1, 9)]


@pytest.mark.slow
@pytest.mark.parametrize("sig,code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_interrupted_class_check_kills_the_submission_and_keeps_what_it_checked_apart(tmp_path, sig, code):
    folder = tmp_path / "class"
    folder.mkdir()
    with open(os.path.join(ROOT, "exercises", "solutions", "task4.py")) as fh:
        (folder / "a.py").write_text(fh.read())
    (folder / "b.py").write_text("while True:\n    pass\n")  # runs until the check is interrupted
    env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
    proc = subprocess.Popen(
        [sys.executable, "-m", "app", "check", "4", str(folder), "--lang", "en"],
        cwd=tmp_path,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 60
    while not leftover_checks() or not proc.stdout.readable():
        time.sleep(0.2)
        assert time.time() < deadline
    line = proc.stdout.readline()  # a.py is done
    assert line.startswith("a.py") and "PASS" in line
    time.sleep(1.0)  # b.py is running
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    assert "the 1 files checked so far, with their summary.csv, are in" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1, err
    assert not (folder / "results").exists()  # the old set (none) stays; the partial one is named so
    summary = (folder / "results.partial" / "summary.csv").read_text()
    assert "a.py,pass" in summary and "b.py" not in summary
    assert sorted(os.listdir(folder / "results.partial")) == ["a.json", "grades.csv", "summary.csv"]
    time.sleep(0.3)
    assert leftover_checks() == []
